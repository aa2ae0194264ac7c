// SPDX-License-Identifier: MIT
// A wrench the environment applies on the tool (a contact, a push): the force F (N) at the TCP
// and the moment C (N m), both in frame 0. The action-matrix recursion carries it as the external
// action Φ̃ on the last link (make_tcp_action_matrix in dynamics/inverse_dynamics.hpp); by virtual
// work its share of the joint actions is the tool Jacobian's transpose,
//   φ(with the wrench) - φ(without) = -J_tᵀ [C; F]
// since the power it puts in, C·ω + F·v = [C; F]ᵀ J_t q̇, is the power the joints no longer give
// (J_t has its angular rows first, so [C; F] is the wrench in the same order).
#pragma once

#include <Eigen/Core>

#include "dynamics/inverse_dynamics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "model/robot.hpp"

namespace robomech {

struct ToolWrench {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();   // F, N, at the TCP, frame 0
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // C, N m, frame 0
    bool given() const { return !force.isZero(0.0) || !moment.isZero(0.0); }
    // [C; F], paired with the tool Jacobian's rows.
    Eigen::Matrix<double, 6, 1> as_twist_dual() const;
};

// The inverse-dynamics options that put the wrench on the last link as Φ̃ (gravity on, no
// armature unless `with_armature`).
InverseDynamicsOptions make_tool_wrench_options(const ChainPoses& poses, const ToolWrench& wrench,
                                                bool with_armature = false);

// -J_tᵀ [C; F] (N m or N per joint) at the joint values q: the wrench's share of φ by virtual work.
Eigen::VectorXd compute_tool_wrench_joint_actions(const Robot& robot, const Eigen::VectorXd& q,
                                                  const ToolWrench& wrench);

// [C; F]ᵀ J_t q̇ (W): the power the wrench puts into the robot.
double compute_tool_wrench_power(const Robot& robot, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const ToolWrench& wrench);

// The wrench's share of φ by the two routes, at one state (q, q̇, q̈).
struct ToolWrenchShare {
    Eigen::VectorXd through_inverse_dynamics;  // φ with the wrench - φ without (action matrices)
    Eigen::VectorXd by_virtual_work;           // -J_tᵀ [C; F]
    double max_abs_difference() const;
    double scale() const;  // max(1, max |by_virtual_work|): what the difference is relative to
};
// Tests: tests/dynamics/tool_wrench_test.cpp.
ToolWrenchShare compute_tool_wrench_share(const Robot& robot, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                          const ToolWrench& wrench);

}  // namespace robomech
