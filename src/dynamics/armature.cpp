// SPDX-License-Identifier: MIT
#include "dynamics/armature.hpp"

namespace robomech {

Eigen::VectorXd compute_armature_diagonal(const Robot& robot) {
    Eigen::VectorXd armature(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) armature[i] = robot.joints[i].armature;
    return armature;
}

Eigen::MatrixXd compute_armature_matrix(const Robot& robot) {
    return compute_armature_diagonal(robot).asDiagonal();
}

Eigen::VectorXd compute_armature_actions(const Robot& robot, const Eigen::VectorXd& qdd) {
    return compute_armature_diagonal(robot).cwiseProduct(qdd);
}

}  // namespace robomech
