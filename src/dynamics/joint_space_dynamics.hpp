// SPDX-License-Identifier: MIT
// The equation of motion in joint space (course notes Part 5, "Forward Dynamics"):
//   M(q) q̈ = F(q, q̇) + φ,     F = -φ(q, q̇, q̈ = 0)
// where F gathers everything that does not multiply q̈ (gravity, centrifugal and Coriolis terms,
// external actions) and φ are the motors' actions. Forward dynamics solves it for q̈ with a
// Cholesky factorisation of M (symmetric positive definite). Each function runs the whole chain
// (poses, screws, velocities, accelerations, pseudo-inertias) from the joint state it is given,
// in one pass on the structured matrices (math/) in this thread's workspace: the same steps as
// the 4x4 functions the lessons call, without building the 4x4 views.
#pragma once

#include <Eigen/Core>

#include "dynamics/inverse_dynamics.hpp"
#include "model/robot.hpp"

namespace robomech {

// φ for a motion (q, q̇, q̈): rad, rad/s, rad/s² or m, m/s, m/s²; N m or N.
Eigen::VectorXd compute_joint_actions(const Robot& robot, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                      const InverseDynamicsOptions& options = {});

struct JointSpaceDynamics {
    Eigen::MatrixXd M;  // mass matrix (with armature when options.armature)
    Eigen::VectorXd F;  // the course's F: -φ(q, q̇, 0)
};

JointSpaceDynamics compute_joint_space_dynamics(const Robot& robot, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& qd,
                                                const InverseDynamicsOptions& options = {});

// q̈ = M⁻¹ (F + φ). Throws std::runtime_error if M is not positive definite.
Eigen::VectorXd compute_forward_dynamics(const Robot& robot, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, const Eigen::VectorXd& phi,
                                         const InverseDynamicsOptions& options = {});

}  // namespace robomech
