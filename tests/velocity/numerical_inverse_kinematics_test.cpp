// SPDX-License-Identifier: MIT
#include "velocity/numerical_inverse_kinematics.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "math/homogeneous.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

// Random revolute-only chains of 6 joints, so every goal drawn from FK is reachable.
Robot random_six_joint_chain(test::RandomStates& random) {
    Robot robot = random.chain(6);
    for (auto& joint : robot.joints) {
        joint.dh.type = JointType::Revolute;
        joint.limits.q_min = -kPi;
        joint.limits.q_max = kPi;
    }
    return robot;
}
}  // namespace

TEST_CASE("Numerical IK converges on the course robot and agrees with one of Paul's solutions",
          "[ik][numerical]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(151);
    int converged = 0, attempts = 0;
    for (int k = 0; k < 200; ++k, ++attempts) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
        // Start near the answer, as a motion does from its previous sample.
        const Eigen::VectorXd start = q + random.uniform_vector(6, -0.2, 0.2);
        const NumericalIkResult result = solve_numerical_inverse_kinematics(robot, goal, start);
        CAPTURE(k, q, start, result.reason, result.solution.pose_error);
        if (!result.converged) continue;
        ++converged;
        CHECK(result.solution.pose_error <= kPoseTol);
        const PaulIkResult closed = solve_paul_inverse_kinematics(robot, goal, q);
        double best = 1e9;
        for (const auto& s : closed.solutions) {
            Eigen::VectorXd gap = s.q - result.solution.q;
            for (int i : {0, 3, 4, 5}) gap[i] = std::remainder(gap[i], 2 * kPi);
            best = std::min(best, gap.cwiseAbs().maxCoeff());
        }
        CHECK(best < 1e-6);
    }
    CHECK(converged >= attempts * 95 / 100);
}

TEST_CASE("Numerical IK converges on random 6-joint chains from random starts or says it did not",
          "[ik][numerical]") {
    test::RandomStates random(152);
    int converged = 0, attempts = 0;
    for (int chain = 0; chain < 20; ++chain) {
        const Robot robot = random_six_joint_chain(random);
        for (int k = 0; k < 10; ++k, ++attempts) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
            const NumericalIkResult result =
                solve_numerical_inverse_kinematics(robot, goal, random.configuration(robot));
            CAPTURE(chain, k, result.reason, result.solution.pose_error);
            // Honest: converged exactly when the pose error is below the tolerance.
            CHECK(result.converged == (result.solution.pose_error <= 1e-12));
            if (result.converged) ++converged;
        }
    }
    // A single descent from an arbitrary start can end in a local minimum; the restarts find
    // the goal (every goal here comes from a configuration, so it is reachable).
    CHECK(converged >= attempts * 98 / 100);
}

TEST_CASE("Without restarts a descent may stall, and says so", "[ik][numerical]") {
    test::RandomStates random(153);
    NumericalIkOptions single;
    single.restarts = 0;
    int stalled = 0;
    for (int k = 0; k < 50; ++k) {
        const Robot robot = random_six_joint_chain(random);
        const Eigen::Matrix4d goal =
            compute_forward_kinematics(robot, random.configuration(robot)).M_0_t.to_matrix();
        const NumericalIkResult result =
            solve_numerical_inverse_kinematics(robot, goal, random.configuration(robot), single);
        CHECK(result.restarts_used == 0);
        CHECK(result.converged == (result.solution.pose_error <= single.tolerance));
        if (!result.converged) {
            ++stalled;
            CHECK(result.reason != "converged");
        }
    }
    CHECK(stalled > 0);  // the case the restarts exist for does occur
}

TEST_CASE("Numerical IK reports an unreachable goal as not converged", "[ik][numerical]") {
    const Robot robot = load_default_robot();
    Eigen::Matrix4d goal = Eigen::Matrix4d::Identity();
    goal(2, 3) = 5.0;  // far above the carriage's reach
    const NumericalIkResult result =
        solve_numerical_inverse_kinematics(robot, goal, Eigen::VectorXd::Constant(6, 0.1));
    CHECK_FALSE(result.converged);
    CHECK(result.solution.pose_error > 1.0);
    CHECK_FALSE(result.reason.empty());
    for (int i = 0; i < 6; ++i) {
        CHECK(result.solution.q[i] >= robot.joints[i].limits.q_min);
        CHECK(result.solution.q[i] <= robot.joints[i].limits.q_max);
    }
    Eigen::Matrix4d skewed = goal;
    skewed(0, 1) = 0.3;
    CHECK_THROWS_AS(solve_numerical_inverse_kinematics(robot, skewed, Eigen::VectorXd::Zero(6)),
                    InputError);
}
