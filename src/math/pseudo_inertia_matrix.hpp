// SPDX-License-Identifier: MIT
// The pseudo-inertia J = [S h; hᵀ m] (course notes Part 5) in the numbers it holds: the
// symmetric second moments S = ∫ r rᵀ dm, the first moment h = m·c and the mass m (10 distinct
// numbers, not 16). Its change of frame multiplies only those blocks:
//   M J Mᵀ = [R S Rᵀ + (R h) pᵀ + p (R h)ᵀ + m p pᵀ,  R h + m p;  (.)ᵀ,  m].
// to_matrix() is the 4x4 view. Tests: tests/math/structured_matrices_test.cpp.
#pragma once

#include "math/real.hpp"
#include "math/rigid_transform.hpp"

namespace robomech {

struct PseudoInertiaMatrix {
    Matrix3 S = Matrix3::Zero();  // kg m², symmetric
    Vector3 h = Vector3::Zero();  // kg m
    Real m = 0.0;                 // kg

    // S is taken as the symmetric part of the top-left block.
    static PseudoInertiaMatrix from_matrix(const Matrix4& J) {
        const Matrix3 S = J.topLeftCorner<3, 3>();
        return {0.5 * (S + S.transpose()), J.topRightCorner<3, 1>(), J(3, 3)};
    }
    Matrix4 to_matrix() const {
        Matrix4 J;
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
    const Matrix3& R = M_a_b.R;
    const Vector3 half_m_p = (0.5 * J_b.m) * M_a_b.p;
    const Vector3& p = M_a_b.p;
    const Vector3 g = R * J_b.h + half_m_p;
    const Matrix3 RS = R * J_b.S;
    Matrix3 S;
    for (int r = 0; r < 3; ++r)
        for (int c = r; c < 3; ++c) {
            S(r, c) = RS.row(r).dot(R.row(c)) + g[r] * p[c] + p[r] * g[c];
            S(c, r) = S(r, c);
        }
    return {S, g + half_m_p, J_b.m};
}

}  // namespace robomech
