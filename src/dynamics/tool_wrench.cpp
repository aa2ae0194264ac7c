// SPDX-License-Identifier: MIT
#include "dynamics/tool_wrench.hpp"

#include <algorithm>

#include "dynamics/joint_space_dynamics.hpp"
#include "velocity/jacobian.hpp"

namespace robomech {

Eigen::Matrix<double, 6, 1> ToolWrench::as_twist_dual() const {
    Eigen::Matrix<double, 6, 1> w;
    w << moment, force;
    return w;
}

InverseDynamicsOptions make_tool_wrench_options(const ChainPoses& poses, const ToolWrench& wrench,
                                                bool with_armature) {
    InverseDynamicsOptions options;
    options.armature = with_armature;
    options.external_on_last_link = make_tcp_action_matrix(poses, wrench.force, wrench.moment);
    return options;
}

Eigen::VectorXd compute_tool_wrench_joint_actions(const Robot& robot, const Eigen::VectorXd& q,
                                                  const ToolWrench& wrench) {
    return -compute_tool_jacobian(robot, q).transpose() * wrench.as_twist_dual();
}

double compute_tool_wrench_power(const Robot& robot, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const ToolWrench& wrench) {
    return wrench.as_twist_dual().dot(compute_tool_jacobian(robot, q) * qd);
}

double ToolWrenchShare::max_abs_difference() const {
    return (through_inverse_dynamics - by_virtual_work).cwiseAbs().maxCoeff();
}

double ToolWrenchShare::scale() const {
    return std::max(1.0, by_virtual_work.cwiseAbs().maxCoeff());
}

ToolWrenchShare compute_tool_wrench_share(const Robot& robot, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                          const ToolWrench& wrench) {
    const InverseDynamicsOptions with_wrench =
        make_tool_wrench_options(compute_forward_kinematics(robot, q), wrench);
    ToolWrenchShare share;
    share.through_inverse_dynamics =
        compute_joint_actions(robot, q, qd, qdd, with_wrench) -
        compute_joint_actions(robot, q, qd, qdd, InverseDynamicsOptions{});
    share.by_virtual_work = compute_tool_wrench_joint_actions(robot, q, wrench);
    return share;
}

}  // namespace robomech
