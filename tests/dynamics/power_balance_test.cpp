// SPDX-License-Identifier: MIT
// The power balance Σ φi q̇i + [C; F]ᵀ J_t q̇ = d(E + U)/dt on smooth motions of many random
// chains: with and without a tool wrench, with and without the motors' rotors; and the balance
// fails when a term is left out, so it can tell.
#include "dynamics/power_balance.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "dynamics/energy.hpp"
#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

// q(t) = c + A sin(ω t + ψ) per joint, with its exact derivatives.
JointMotion make_sine_motion(const Robot& robot, test::RandomStates& random) {
    const int n = robot.dof();
    const Eigen::VectorXd centre = random.configuration(robot);
    const Eigen::VectorXd amplitude = random.uniform_vector(n, 0.05, 0.4);
    const Eigen::VectorXd omega = random.uniform_vector(n, 0.5, 3.0);
    const Eigen::VectorXd phase = random.uniform_vector(n, -3.0, 3.0);
    return [=](double t) {
        JointMotionState s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
        for (int i = 0; i < n; ++i) {
            const double angle = omega[i] * t + phase[i];
            s.q[i] = centre[i] + amplitude[i] * std::sin(angle);
            s.qd[i] = amplitude[i] * omega[i] * std::cos(angle);
            s.qdd[i] = -amplitude[i] * omega[i] * omega[i] * std::sin(angle);
        }
        return s;
    };
}

constexpr double kStep = 1e-5;  // s: the central-difference step the tolerance is set for

double relative_gap(const PowerBalance& balance) {
    return balance.gap() /
           std::max(1.0, std::abs(balance.joint_power) + std::abs(balance.wrench_power));
}

}  // namespace

TEST_CASE("The power balance holds on random motions, with a wrench and with the motors",
          "[dynamics][energy][power]") {
    test::RandomStates random(6065);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        for (int k = 0; k < 4; ++k) {
            const JointMotion motion = make_sine_motion(robot, random);
            const double t = random.uniform(0.0, 2.0);
            ToolWrench wrench;
            wrench.force = random.uniform_vector(3, -50, 50);
            wrench.moment = random.uniform_vector(3, -10, 10);
            CAPTURE(robot.name, t);
            const PowerBalance links = compute_power_balance(robot, motion, t, kStep);
            CHECK(links.wrench_power == 0.0);
            CHECK(relative_gap(links) <= kFiniteDifferenceTol);
            const PowerBalance pushed = compute_power_balance(robot, motion, t, kStep, wrench);
            CHECK(relative_gap(pushed) <= kFiniteDifferenceTol);
            // The energy does not see the wrench: only how the power splits changes.
            CHECK(pushed.energy_rate == links.energy_rate);
            const PowerBalance motors =
                compute_power_balance(robot, motion, t, kStep, wrench, true);
            CHECK(relative_gap(motors) <= kFiniteDifferenceTol);
        }
    }
}

TEST_CASE("The power balance fails when a term is left out", "[dynamics][energy][power]") {
    test::RandomStates random(6066);
    const Robot robot = load_default_robot();
    const JointMotion motion = make_sine_motion(robot, random);
    ToolWrench wrench;
    wrench.force = Eigen::Vector3d(30.0, -20.0, -40.0);
    wrench.moment = Eigen::Vector3d(2.0, 1.0, -3.0);
    for (double t : {0.3, 0.9, 1.7}) {
        const PowerBalance pushed = compute_power_balance(robot, motion, t, kStep, wrench);
        CAPTURE(t, pushed.joint_power, pushed.wrench_power, pushed.energy_rate);
        // Without the wrench's power, the joints' alone do not balance the energy.
        CHECK(std::abs(pushed.joint_power - pushed.energy_rate) >
              1e3 * kFiniteDifferenceTol * std::max(1.0, std::abs(pushed.joint_power)));
        // The motors' φ against the links' energy alone: the rotors' power is missing.
        const PowerBalance motors = compute_power_balance(robot, motion, t, kStep, {}, true);
        const PowerBalance links = compute_power_balance(robot, motion, t, kStep);
        CHECK(std::abs(motors.joint_power - links.energy_rate) >
              1e3 * kFiniteDifferenceTol * std::max(1.0, std::abs(motors.joint_power)));
    }
}

TEST_CASE("The total energy is the links' energy plus the rotors'", "[dynamics][energy]") {
    test::RandomStates random(6067);
    const Robot robot = load_default_robot();
    for (int k = 0; k < 20; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::VectorXd qd = random.velocities(robot);
        const double links = compute_total_energy(robot, q, qd);
        const double with_rotors = compute_total_energy(robot, q, qd, true);
        CAPTURE(q, qd, links, with_rotors);
        CHECK(with_rotors - links ==
              Approx(compute_rotor_kinetic_energy(robot, qd))
                  .margin(kRoundingTol * std::max(1.0, std::abs(with_rotors))));
    }
}
