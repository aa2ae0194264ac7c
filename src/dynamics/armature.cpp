// SPDX-License-Identifier: MIT
#include "dynamics/armature.hpp"

namespace robomech {

VectorX compute_armature_diagonal(const Robot& robot) {
    VectorX armature(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) armature[i] = robot.joints[i].armature;
    return armature;
}

MatrixX compute_armature_matrix(const Robot& robot) {
    return compute_armature_diagonal(robot).asDiagonal();
}

VectorX compute_armature_actions(const Robot& robot, const VectorX& qdd) {
    return compute_armature_diagonal(robot).cwiseProduct(qdd);
}

}  // namespace robomech
