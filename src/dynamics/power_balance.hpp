// SPDX-License-Identifier: MIT
// The power balance (course notes Part 5, kinetic energy): along any motion, what the joints'
// actions and the environment's wrench on the tool put in is what the chain's energy gains,
//   Σ φi q̇i + [C; F]ᵀ J_t q̇ = d(E + U)/dt
// with E = Σ ½ trace{W0i J0i W0iᵀ} the links' kinetic energy (plus ½ Σ armature_i q̇i² when the
// motors' rotors are in φ) and U = -Σ trace{Hg J0i} their potential energy. The rate is taken
// by central differences along the motion,
//   d(E + U)/dt ≈ ((E + U)(t + h) - (E + U)(t - h)) / 2h
// so the balance checks the action-matrix recursion (φ) against the energy (W, J0i), two routes
// that share only the chain's poses.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "dynamics/tool_wrench.hpp"
#include "model/robot.hpp"

namespace robomech {

// A joint motion given as a function of time: q, q̇, q̈ at t (SI).
struct JointMotionState {
    Eigen::VectorXd q, qd, qdd;
};
using JointMotion = std::function<JointMotionState(double t)>;

// E + U (J) at (q, q̇): the links' kinetic and potential energy (U zero at frame 0's origin),
// plus the rotors' ½ Σ armature_i q̇i² when `with_armature`.
double compute_total_energy(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            bool with_armature = false);

struct PowerBalance {
    double joint_power = 0.0;   // Σ φi q̇i (W), φ from the inverse dynamics with the wrench
    double wrench_power = 0.0;  // [C; F]ᵀ J_t q̇ (W)
    double energy_rate = 0.0;   // d(E + U)/dt by central differences (W)
    double power_in() const { return joint_power + wrench_power; }
    double gap() const;  // |power_in - energy_rate|
};

// Both sides of the balance at time t of `motion`, central-difference step h (s; t ± h must lie
// on the motion). With `with_armature`, φ carries armature_i · q̈i and E the rotors' energy.
// Tests: tests/dynamics/power_balance_test.cpp.
PowerBalance compute_power_balance(const Robot& robot, const JointMotion& motion, double t,
                                   double h, const ToolWrench& wrench = {},
                                   bool with_armature = false);

}  // namespace robomech
