// SPDX-License-Identifier: MIT
// The 4x4 views of a chain of structured matrices (RigidTransform, MotionMatrix,
// AccelerationMatrix, PseudoInertiaMatrix, ActionMatrix: each has to_matrix()), for printing a
// chain and for evaluating the notes' formulas, which are written as 4x4 products.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace robomech {

template <typename Structured>
std::vector<Eigen::Matrix4d> to_matrices(const std::vector<Structured>& chain) {
    std::vector<Eigen::Matrix4d> matrices;
    matrices.reserve(chain.size());
    for (const Structured& X : chain) matrices.push_back(X.to_matrix());
    return matrices;
}

// M X M⁻¹ on 4x4 matrices: a velocity- or acceleration-type matrix X given in frame b, expressed
// in frame a (M = M_a_b), as the notes write the change of frame.
inline Eigen::Matrix4d change_frame(const Eigen::Matrix4d& M_a_b, const Eigen::Matrix4d& X_in_b) {
    Eigen::Matrix4d M_b_a = Eigen::Matrix4d::Identity();
    M_b_a.topLeftCorner<3, 3>() = M_a_b.topLeftCorner<3, 3>().transpose();
    M_b_a.topRightCorner<3, 1>() = -(M_b_a.topLeftCorner<3, 3>() * M_a_b.topRightCorner<3, 1>());
    return M_a_b * X_in_b * M_b_a;
}

}  // namespace robomech
