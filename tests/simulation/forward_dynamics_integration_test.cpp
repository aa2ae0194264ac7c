// SPDX-License-Identifier: MIT
#include "simulation/forward_dynamics_integration.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "dynamics/energy.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/input_error.hpp"
#include "simulation/action_laws.hpp"
#include "support/random_states.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {
double total_energy(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const auto velocities = compute_velocities(compute_screws(robot, poses), qd);
    const ChainEnergy e =
        compute_energy(robot, velocities, compute_pseudo_inertias_in_0(robot, poses));
    return e.kinetic_total + e.potential_total;
}

ActionLaw no_actions(int n) {
    return [n](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {
        return Eigen::VectorXd::Zero(n);
    };
}
}  // namespace

TEST_CASE("A free slider under gravity falls as q0 + v0 t + ½ g t²", "[simulation]") {
    const Robot robot = test::make_single_joint_robot(JointType::Prismatic, 2.0);
    for (const OdeSolver solver :
         {OdeSolver::DormandPrince45, OdeSolver::CashKarp54, OdeSolver::Fehlberg78,
          OdeSolver::AdamsBashforthMoulton, OdeSolver::RungeKutta4}) {
        IntegrationOptions options;
        options.solver = solver;
        options.frames = 11;
        const IntegratedMotion motion = integrate_forward_dynamics(
            robot, Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 1.0),
            no_actions(1), 1.0, options);
        CAPTURE(to_string(solver));
        REQUIRE(motion.completed);
        for (int k = 0; k < 11; ++k) {
            const double t = motion.t[k];
            CHECK(motion.Q(0, k) == Approx(0.5 + t - 0.5 * 9.81 * t * t).margin(1e-9));
            CHECK(motion.Qd(0, k) == Approx(1.0 - 9.81 * t).margin(1e-9));
        }
    }
}

TEST_CASE("Free motion without gravity conserves energy to 1e-8 over 2 s (dopri5)",
          "[simulation][energy]") {
    test::RandomStates random(161);
    std::vector<Robot> robots = {load_default_robot(), random.chain(4),
                                 random.chain(7, DhConvention::Modified)};
    for (Robot robot : robots) {
        robot.gravity_in_0.setZero();
        const Eigen::VectorXd q0 = random.configuration(robot),
                              qd0 = 0.5 * random.velocities(robot);
        IntegrationOptions options;
        options.absolute_tolerance = options.relative_tolerance = 1e-12;
        options.frames = 21;
        const IntegratedMotion motion =
            integrate_forward_dynamics(robot, q0, qd0, no_actions(robot.dof()), 2.0, options);
        REQUIRE(motion.completed);
        const double E0 = total_energy(robot, q0, qd0);
        double drift = 0.0;
        for (int k = 0; k < motion.t.size(); ++k)
            drift = std::max(
                drift, std::abs(total_energy(robot, motion.Q.col(k), motion.Qd.col(k)) - E0) / E0);
        CAPTURE(robot.name, drift, E0, motion.steps);
        CHECK(drift <= 1e-8);
        CHECK(drift > 0.0);  // the motion really ran: round-off alone moves E by ~1e-15
    }
}

TEST_CASE("Open loop: the inverse dynamics of a motion, integrated, gives the motion back",
          "[simulation]") {
    const Robot robot = load_default_robot();
    // q(t) = q_mid + A sin(ω t): smooth, inside the ranges.
    Eigen::VectorXd q_mid(6), A(6);
    q_mid << 0.2, 0.5, 0.45, 0.3, 0.4, -0.2;
    A << 0.3, 0.2, 0.2, 0.4, 0.3, 0.5;
    const double w = 2.0;
    const auto q_of = [&](double t) { return Eigen::VectorXd(q_mid + A * std::sin(w * t)); };
    const auto qd_of = [&](double t) { return Eigen::VectorXd(A * w * std::cos(w * t)); };
    const auto qdd_of = [&](double t) { return Eigen::VectorXd(-A * w * w * std::sin(w * t)); };
    const ActionLaw planned = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&) {
        return compute_joint_actions(robot, q_of(t), qd_of(t), qdd_of(t));
    };
    IntegrationOptions options;
    options.frames = 51;
    const IntegratedMotion motion =
        integrate_forward_dynamics(robot, q_of(0), qd_of(0), planned, 1.0, options);
    REQUIRE(motion.completed);
    double error = 0.0;
    for (int k = 0; k < motion.t.size(); ++k)
        error = std::max(error, (motion.Q.col(k) - q_of(motion.t[k])).cwiseAbs().maxCoeff());
    CHECK(error <= 1e-6);
    // Explicit Euler with the same step ratio is far worse: the course calls it not reliable.
    options.solver = OdeSolver::Euler;
    const IntegratedMotion euler =
        integrate_forward_dynamics(robot, q_of(0), qd_of(0), planned, 1.0, options);
    double euler_error = 0.0;
    for (int k = 0; k < euler.t.size(); ++k)
        euler_error =
            std::max(euler_error, (euler.Q.col(k) - q_of(euler.t[k])).cwiseAbs().maxCoeff());
    CHECK(euler_error > 100 * error);
}

TEST_CASE("A blow-up stops with the time and the state, never a hang", "[simulation][errors]") {
    const Robot robot = load_default_robot();
    const ActionLaw explosive = [](double t, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
        Eigen::VectorXd phi = Eigen::VectorXd::Zero(6);
        phi[0] = t > 0.5 ? std::numeric_limits<double>::infinity() : 0.0;
        (void)q;
        return phi;
    };
    IntegrationOptions options;
    const IntegratedMotion motion =
        integrate_forward_dynamics(robot, Eigen::VectorXd::Constant(6, 0.3),
                                   Eigen::VectorXd::Zero(6), explosive, 1.0, options);
    CHECK_FALSE(motion.completed);
    CHECK_THAT(motion.failure, Contains("non-finite at t = 0.5"));
    CHECK(motion.t.size() < 101);
    CHECK(motion.Q.allFinite());
}

TEST_CASE("Solver names and bad options", "[simulation][errors]") {
    CHECK(parse_ode_solver("ode45") == OdeSolver::DormandPrince45);
    CHECK(parse_ode_solver("ode113") == OdeSolver::AdamsBashforthMoulton);
    CHECK(parse_ode_solver("rkf78") == OdeSolver::Fehlberg78);
    CHECK_THROWS_WITH(parse_ode_solver("ode15s"), Contains("dopri5"));
    const Robot robot = load_default_robot();
    IntegrationOptions options;
    options.step_ratio = 0.0;
    CHECK_THROWS_AS(
        integrate_forward_dynamics(robot, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6),
                                   no_actions(6), 1.0, options),
        InputError);
    options.step_ratio = 0.01;
    options.frames = 1;
    CHECK_THROWS_WITH(
        integrate_forward_dynamics(robot, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6),
                                   no_actions(6), 1.0, options),
        Contains("at least 2 frames"));
}

TEST_CASE("Computed torque pulls a perturbed start back onto the plan", "[simulation][feedback]") {
    const Robot robot = load_default_robot();
    Eigen::VectorXd q_mid(6), A(6);
    q_mid << 0.2, 0.5, 0.45, 0.3, 0.4, -0.2;
    A << 0.3, 0.2, 0.2, 0.4, 0.3, 0.5;
    const PlannedMotion plan = [&](double t) {
        return PlannedState{q_mid + A * std::sin(2 * t), A * 2 * std::cos(2 * t),
                            -A * 4 * std::sin(2 * t)};
    };
    IntegrationOptions options;
    options.frames = 41;
    const Eigen::VectorXd q0 = plan(0).q + Eigen::VectorXd::Constant(6, 0.01);
    const IntegratedMotion open = integrate_forward_dynamics(
        robot, q0, plan(0).qd, make_open_loop_actions(robot, plan), 2.0, options);
    const IntegratedMotion closed = integrate_forward_dynamics(
        robot, q0, plan(0).qd, make_computed_torque_actions(robot, plan, 20.0), 2.0, options);
    REQUIRE(open.completed);
    REQUIRE(closed.completed);
    const int last = 40;
    const double open_error = (open.Q.col(last) - plan(2.0).q).cwiseAbs().maxCoeff();
    const double closed_error = (closed.Q.col(last) - plan(2.0).q).cwiseAbs().maxCoeff();
    CAPTURE(open_error, closed_error);
    // ë + 40 ė + 400 e = 0 from e(0) = 0.01: e(2) = 0.01 (1 + 40) e^-40 ≈ 2e-17, so only the
    // integrator's error remains.
    CHECK(closed_error <= 1e-6);
    CHECK(open_error > 1e-3);
}

TEST_CASE("A step-size collapse stops with the time and the state, within the budget",
          "[simulation][errors]") {
    // A bang-bang action of ±1e7 N switching on the sign of the velocity chatters about q̇ = 0:
    // no step size meets the tolerance there, so an adaptive solver shrinks its step forever.
    // (Fehlberg 7(8)'s error estimate happens to vanish for a piecewise-constant force, so it
    // strides over the chatter and is not a case of collapse.)
    const Robot robot = test::make_single_joint_robot(JointType::Prismatic, 1.0);
    const ActionLaw chatter = [](double, const Eigen::VectorXd&, const Eigen::VectorXd& qd) {
        return Eigen::VectorXd::Constant(1, qd[0] < 0.0 ? 1e7 : -1e7);
    };
    for (const OdeSolver solver : {OdeSolver::DormandPrince45, OdeSolver::CashKarp54}) {
        IntegrationOptions options;
        options.solver = solver;
        options.max_evaluations = 20000;
        const IntegratedMotion motion =
            integrate_forward_dynamics(robot, Eigen::VectorXd::Constant(1, 0.2),
                                       Eigen::VectorXd::Constant(1, 0.1), chatter, 1.0, options);
        CAPTURE(to_string(solver), motion.failure);
        CHECK_FALSE(motion.completed);
        CHECK_THAT(motion.failure,
                   Contains("the step size collapsed: 20000 evaluations of M(q) q̈ = "
                            "F + φ did not reach the end, stopped at t = "));
        CHECK_THAT(motion.failure, Contains("q = [") && Contains("q̇ = ["));
        CHECK(motion.t.size() < options.frames);
        CHECK(motion.Q.cols() == motion.t.size());
        CHECK(motion.Q.allFinite());
    }
}

TEST_CASE("The evaluation budget bounds a run whose step is far too small",
          "[simulation][errors]") {
    const Robot robot = test::make_single_joint_robot(JointType::Prismatic, 2.0);
    IntegrationOptions options;
    options.solver = OdeSolver::Euler;
    options.step_ratio = kMinStepRatio;  // 10⁴ steps, one evaluation each
    options.frames = 11;
    options.max_evaluations = 1000;
    const IntegratedMotion motion =
        integrate_forward_dynamics(robot, Eigen::VectorXd::Constant(1, 0.5),
                                   Eigen::VectorXd::Zero(1), no_actions(1), 1.0, options);
    CAPTURE(motion.failure);
    CHECK_FALSE(motion.completed);
    CHECK_THAT(motion.failure,
               Contains("1000 evaluations of M(q) q̈ = F + φ did not reach the end"));
    CHECK_THAT(motion.failure, Contains("at t = 0.1 s: q = ["));  // 1000 steps of 1e-4 s
    CHECK(motion.t.size() == 2);                                  // t = 0 and t = 0.1 were reached
    options.max_evaluations = 20000;
    CHECK(integrate_forward_dynamics(robot, Eigen::VectorXd::Constant(1, 0.5),
                                     Eigen::VectorXd::Zero(1), no_actions(1), 1.0, options)
              .completed);
    options.step_ratio = kMinStepRatio / 2;
    CHECK_THROWS_WITH(
        integrate_forward_dynamics(robot, Eigen::VectorXd::Constant(1, 0.5),
                                   Eigen::VectorXd::Zero(1), no_actions(1), 1.0, options),
        Contains("the step ratio (max step / time span) must lie in [1e-4, 1]"));
}
