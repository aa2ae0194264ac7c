// SPDX-License-Identifier: MIT
// The bad-input catalogue, runtime (docs/bad-input.md): inputs that parse but cannot be done. A
// goal outside the workspace, a motion of zero length: exit code 2 with a message naming the
// argument and why. Forward dynamics that blows up stops with the time and the state where it
// happened, never a hang (the integrator's own cases are in tests/simulation).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hardening_support.hpp"
#include "io/robot_file.hpp"
#include "simulation/forward_dynamics_integration.hpp"

namespace robomech::test {
namespace {
using Catch::Matchers::Contains;
const std::vector<std::string> kQin = {"-90", "0.1", "0.4", "60", "50", "20"};
}  // namespace

TEST_CASE("runtime: inverse kinematics with no admissible solution", "[hardening][runtime]") {
    // 2.5 m up needs q2 = 1.8 m; the carriage travels [0, 1] m.
    expect_bad_input(2, {"--pose", "0.5", "0.5", "2.5", "180", "0", "0"},
                     {"the goal pose cannot be reached inside the joint ranges:",
                      "joint 2 (prismatic) would need q2 = 1.8000 m, 0.8000 m beyond its range "
                      "[0.0000 m, 1.0000 m]"});
    // The motions to a goal pose take the same solutions.
    for (const int number : {5, 6}) {
        CAPTURE(number);
        expect_bad_input(number, {"--pose", "0.5", "0.5", "2.5", "180", "0", "0"},
                         {"cannot be reached", "joint 2 (prismatic) would need q2 = 1.8000 m"});
    }
}

TEST_CASE("runtime: a trajectory of zero length", "[hardening][runtime]") {
    for (const int number : {5, 6}) {
        CAPTURE(number);
        std::vector<std::string> arguments = {"--q"};
        arguments.insert(arguments.end(), kQin.begin(), kQin.end());
        arguments.push_back("--q-final");
        arguments.insert(arguments.end(), kQin.begin(), kQin.end());
        expect_refused_argument(
            number, arguments,
            {"--q-final: the goal equals the start (q1 = -90.0000°, q2 = 0.1000 m",
             "a motion of zero length has no trajectory; give a goal that moves at "
             "least one joint"});
    }
}

TEST_CASE("runtime: forward dynamics that blows up stops with the time and the state",
          "[hardening][runtime]") {
    const Robot robot = load_default_robot();
    const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(6, 0.3), qd0 = Eigen::VectorXd::Zero(6);
    // Non-finite: an action that becomes NaN half-way.
    const ActionLaw poisoned = [](double t, const Eigen::VectorXd&, const Eigen::VectorXd&) {
        return Eigen::VectorXd::Constant(6,
                                         t < 0.5 ? 0.0 : std::numeric_limits<double>::quiet_NaN());
    };
    for (const OdeSolver solver : {OdeSolver::DormandPrince45, OdeSolver::AdamsBashforthMoulton,
                                   OdeSolver::RungeKutta4, OdeSolver::Euler}) {
        CAPTURE(to_string(solver));
        IntegrationOptions options;
        options.solver = solver;
        const IntegratedMotion motion =
            integrate_forward_dynamics(robot, q0, qd0, poisoned, 1.0, options);
        CAPTURE(motion.failure);
        CHECK_FALSE(motion.completed);
        CHECK_THAT(motion.failure, Contains("the state became non-finite at t = 0.5"));
        CHECK_THAT(motion.failure, Contains("q = [") && Contains("q̇ = ["));
        CHECK(motion.Q.allFinite());
        CHECK(motion.t.size() <= 51);  // only the samples up to t = 0.5
        if (motion.t.size() > 0) CHECK(motion.t[motion.t.size() - 1] <= 0.5);
    }
    // Growing without bound: 1e300 N m doubles the speed every step until it overflows.
    const ActionLaw runaway = [](double, const Eigen::VectorXd&, const Eigen::VectorXd& qd) {
        return Eigen::VectorXd(1e300 * (qd.array() + 1.0));
    };
    IntegrationOptions options;
    options.solver = OdeSolver::RungeKutta4;
    const IntegratedMotion motion =
        integrate_forward_dynamics(robot, q0, qd0, runaway, 1.0, options);
    CAPTURE(motion.failure);
    CHECK_FALSE(motion.completed);
    CHECK_THAT(motion.failure, Contains("non-finite at t = ") && Contains("q = ["));
}

}  // namespace robomech::test
