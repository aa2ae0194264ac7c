// SPDX-License-Identifier: MIT
// The pseudo-inertia J = [S h; hᵀ m] (course notes Part 5) in the numbers it holds: the
// symmetric second moments S = ∫ r rᵀ dm, the first moment h = m·c and the mass m (10 distinct
// numbers, not 16). Its change of frame multiplies only those blocks:
//   M J Mᵀ = [R S Rᵀ + (R h) pᵀ + p (R h)ᵀ + m p pᵀ,  R h + m p;  (.)ᵀ,  m].
// to_matrix() is the 4x4 view. Tests: tests/math/structured_matrices_test.cpp.
#pragma once

#include <Eigen/Core>

#include "math/rigid_transform.hpp"

namespace robomech {

struct PseudoInertiaMatrix {
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();  // kg m², symmetric
    Eigen::Vector3d h = Eigen::Vector3d::Zero();  // kg m
    double m = 0.0;                               // kg

    // S is taken as the symmetric part of the top-left block.
    static PseudoInertiaMatrix from_matrix(const Eigen::Matrix4d& J) {
        const Eigen::Matrix3d S = J.topLeftCorner<3, 3>();
        return {0.5 * (S + S.transpose()), J.topRightCorner<3, 1>(), J(3, 3)};
    }
    Eigen::Matrix4d to_matrix() const {
        Eigen::Matrix4d J;
        J.topLeftCorner<3, 3>() = S;
        J.topRightCorner<3, 1>() = h;
        J.bottomLeftCorner<1, 3>() = h.transpose();
        J(3, 3) = m;
        return J;
    }
};

inline PseudoInertiaMatrix operator+(const PseudoInertiaMatrix& a, const PseudoInertiaMatrix& b) {
    return {a.S + b.S, a.h + b.h, a.m + b.m};
}

// J_a = M_a_b J_b M_a_bᵀ, exactly symmetric. With g = R h + ½ m p the four terms of S' above
// fold into three, R S Rᵀ + g pᵀ + p gᵀ, and h' = g + ½ m p.
inline PseudoInertiaMatrix to_frame(const RigidTransform& M_a_b, const PseudoInertiaMatrix& J_b) {
    const Eigen::Matrix3d& R = M_a_b.R;
    const Eigen::Vector3d half_m_p = (0.5 * J_b.m) * M_a_b.p;
    const Eigen::Vector3d& p = M_a_b.p;
    const Eigen::Vector3d g = R * J_b.h + half_m_p;
    const Eigen::Matrix3d RS = R * J_b.S;
    Eigen::Matrix3d S;
    for (int r = 0; r < 3; ++r)
        for (int c = r; c < 3; ++c) {
            S(r, c) = RS.row(r).dot(R.row(c)) + g[r] * p[c] + p[r] * g[c];
            S(c, r) = S(r, c);
        }
    return {S, g + half_m_p, J_b.m};
}

}  // namespace robomech
