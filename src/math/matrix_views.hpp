// SPDX-License-Identifier: MIT
// The 4x4 views of a chain of structured matrices (RigidTransform, MotionMatrix,
// AccelerationMatrix, PseudoInertiaMatrix, ActionMatrix: each has to_matrix()), for printing a
// chain and for evaluating the notes' formulas, which are written as 4x4 products.
#pragma once

#include <vector>

#include "math/real.hpp"

namespace robomech {

template <typename Structured>
std::vector<Matrix4> to_matrices(const std::vector<Structured>& chain) {
    std::vector<Matrix4> matrices;
    matrices.reserve(chain.size());
    for (const Structured& X : chain) matrices.push_back(X.to_matrix());
    return matrices;
}

// M X M⁻¹ on 4x4 matrices: a velocity- or acceleration-type matrix X given in frame b, expressed
// in frame a (M = M_a_b), as the notes write the change of frame.
inline Matrix4 change_frame(const Matrix4& M_a_b, const Matrix4& X_in_b) {
    Matrix4 M_b_a = Matrix4::Identity();
    M_b_a.topLeftCorner<3, 3>() = M_a_b.topLeftCorner<3, 3>().transpose();
    M_b_a.topRightCorner<3, 1>() = -(M_b_a.topLeftCorner<3, 3>() * M_a_b.topRightCorner<3, 1>());
    return M_a_b * X_in_b * M_b_a;
}

}  // namespace robomech
