// SPDX-License-Identifier: MIT
// What lessons 5 and 7 compute along a motion (lesson/lesson_motion.hpp): the total energy, the
// tracking error of an integrated motion, its energy drift, and the gaps to the Simbody twin.
#include "lesson/lesson_motion.hpp"

#include <catch2/catch.hpp>

#include "dynamics/joint_space_dynamics.hpp"
#include "io/robot_file.hpp"
#include "lesson/course_notes.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

LessonMotion plan_worked_example(const Robot& robot) {
    return plan_lesson_motion(robot, ProfileKind::Quintic, default_lesson_configuration(robot),
                              std::nullopt, std::nullopt);
}

// The plan itself at `frames` instants, as an integrator would have returned it.
IntegratedMotion sample_plan_as_integrated(const SynchronisedPlan& plan, int frames) {
    IntegratedMotion motion;
    const int n = static_cast<int>(plan.joints.size());
    motion.t = Eigen::VectorXd::LinSpaced(frames, 0.0, plan.T);
    motion.Q.resize(n, frames);
    motion.Qd.resize(n, frames);
    for (int k = 0; k < frames; ++k) {
        const PlannedState state = evaluate_plan(plan, motion.t[k]);
        motion.Q.col(k) = state.q;
        motion.Qd.col(k) = state.qd;
    }
    motion.completed = true;
    return motion;
}

}  // namespace

TEST_CASE("Lesson motion: the kinetic part of the total energy is ½ q̇ᵀ M(q) q̇, rotors included",
          "[lesson_motion]") {
    const Robot course = load_default_robot();
    test::RandomStates random(20261219);
    for (const Robot& robot : random.robots_under_test(course)) {
        for (int trial = 0; trial < 5; ++trial) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
            for (const bool rotors : {false, true}) {
                CAPTURE(robot.name, trial, rotors, q.transpose(), qd.transpose());
                const double kinetic =
                    compute_total_energy(robot, q, qd, rotors) -
                    compute_total_energy(robot, q, Eigen::VectorXd::Zero(robot.dof()), rotors);
                const Eigen::MatrixXd M = compute_mass_matrix(robot, q, rotors);
                const double expected = 0.5 * qd.dot(M * qd);
                CHECK(kinetic ==
                      Approx(expected).margin(kDynamicsTol * (1.0 + std::abs(expected))));
            }
        }
    }
}

TEST_CASE("Lesson motion: the tracking error is each joint's largest distance to the plan",
          "[lesson_motion]") {
    const Robot robot = load_default_robot();
    const LessonMotion motion = plan_worked_example(robot);
    IntegratedMotion integrated = sample_plan_as_integrated(motion.plan, 51);
    CHECK(compute_tracking_error(motion.plan, integrated).cwiseAbs().maxCoeff() <= kRoundingTol);
    // One joint off by 1e-3 at one frame, another by -2e-4 at another: exactly those errors.
    integrated.Q(1, 17) += 1e-3;
    integrated.Q(4, 40) -= 2e-4;
    const Eigen::VectorXd error = compute_tracking_error(motion.plan, integrated);
    CHECK(error[1] == Approx(1e-3).margin(kRoundingTol));
    CHECK(error[4] == Approx(2e-4).margin(kRoundingTol));
    CHECK(error[0] <= kRoundingTol);
}

TEST_CASE("Lesson motion: the energy drift is relative to the first frame's energy",
          "[lesson_motion]") {
    const Robot robot = load_default_robot();
    const LessonMotion motion = plan_worked_example(robot);
    const IntegratedMotion integrated = sample_plan_as_integrated(motion.plan, 41);
    for (const bool rotors : {false, true}) {
        CAPTURE(rotors);
        const EnergyDrift drift = compute_energy_drift(robot, integrated, rotors);
        double expected = 0.0;
        const double E0 =
            compute_total_energy(robot, integrated.Q.col(0), integrated.Qd.col(0), rotors);
        for (int k = 0; k < integrated.t.size(); ++k)
            expected =
                std::max(expected, std::abs(compute_total_energy(robot, integrated.Q.col(k),
                                                                 integrated.Qd.col(k), rotors) -
                                            E0));
        CHECK(drift.E0 == E0);
        CHECK(drift.relative_drift == Approx(expected / E0).margin(kRoundingTol));
        // The planned motion is driven, not free: its energy changes.
        CHECK(drift.relative_drift > 1e-3);
    }
    // A motion that stands still keeps its energy exactly.
    IntegratedMotion still = integrated;
    for (int k = 0; k < still.t.size(); ++k) {
        still.Q.col(k) = integrated.Q.col(0);
        still.Qd.col(k) = integrated.Qd.col(0);
    }
    CHECK(compute_energy_drift(robot, still, true).relative_drift == 0.0);
}

TEST_CASE("Lesson motion: the twin driven along a motion agrees, a different robot does not",
          "[lesson_motion]") {
    const Robot robot = load_default_robot();
    const LessonMotion motion = plan_worked_example(robot);
    const SampledTrajectory samples = sample_trajectory(motion.plan, 31);
    const TwinMotionGaps same = compare_motion_with_twin(robot, SimbodyTwin(robot), samples);
    CHECK(same.position <= kKinematicsTol);
    CHECK(same.frame <= kKinematicsTol);
    CHECK(same.velocity <= kKinematicsTol);
    CHECK(same.angular_velocity <= kKinematicsTol);
    // The twin of a robot whose tool is 1 cm longer: a gap of up to 1 cm in some component.
    Robot longer = robot;
    longer.M_n_t.p += longer.M_n_t.R.col(2) * 0.01;
    const TwinMotionGaps other = compare_motion_with_twin(robot, SimbodyTwin(longer), samples);
    CHECK(other.position > 1e-3);
    CHECK(other.position <= 0.01 + kPoseTol);
    CHECK(other.frame > 1e-3);
    CHECK(other.velocity > 1e-4);
}
