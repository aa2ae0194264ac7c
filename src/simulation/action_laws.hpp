// SPDX-License-Identifier: MIT
// The driving actions a forward-dynamics run can use (course notes Part 5: the motors' actions
// as a function of time and state): zero (free motion), a constant, the inverse dynamics of a
// planned motion fed open loop, or that plan closed with a computed-torque PD loop
//   φ = ID(q, q̇, q̈_d + Kd (q̇_d - q̇) + Kp (q_d - q))
// which cancels the robot's own dynamics and leaves ë + Kd ė + Kp e = 0 for the error.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "dynamics/inverse_dynamics.hpp"
#include "model/robot.hpp"
#include "simulation/forward_dynamics_integration.hpp"

namespace robomech {

// The planned motion at time t: q, q̇, q̈ (SI).
struct PlannedState {
    Eigen::VectorXd q, qd, qdd;
};
using PlannedMotion = std::function<PlannedState(double t)>;

ActionLaw make_zero_actions(int dof);
ActionLaw make_constant_actions(const Eigen::VectorXd& phi);

// φ(t) = ID(q_d(t), q̇_d(t), q̈_d(t)): ignores the state, as the course's open-loop example does.
ActionLaw make_open_loop_actions(const Robot& robot, PlannedMotion plan,
                                 const InverseDynamicsOptions& dynamics = {});

// Computed torque with natural frequency ω (rad/s) and damping ratio ζ for every joint:
// Kp = ω², Kd = 2 ζ ω.
ActionLaw make_computed_torque_actions(const Robot& robot, PlannedMotion plan, double omega,
                                       double zeta = 1.0,
                                       const InverseDynamicsOptions& dynamics = {});

}  // namespace robomech
