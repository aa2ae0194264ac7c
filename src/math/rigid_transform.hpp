// SPDX-License-Identifier: MIT
// A homogeneous matrix M = [R p; 0 1] stored as what is not constant: the rotation R and the
// translation p (12 numbers, not 16). Products and the course's M_rec multiply only those:
//   M_a M_b = [R_a R_b, R_a p_b + p_a; 0 1],   M⁻¹ = [Rᵀ, -Rᵀp; 0 1].
// to_matrix() is the 4x4 view the lessons print. Course notes Part 1. Proved against the dense
// 4x4 products by tests/math/structured_matrices_test.cpp.
#pragma once

#include "math/real.hpp"

namespace robomech {

struct RigidTransform {
    Matrix3 R = Matrix3::Identity();
    Vector3 p = Vector3::Zero();  // m

    static RigidTransform from_matrix(const Matrix4& M) {
        return {M.topLeftCorner<3, 3>(), M.topRightCorner<3, 1>()};
    }
    Matrix4 to_matrix() const {
        Matrix4 M;
        M.topLeftCorner<3, 3>() = R;
        M.topRightCorner<3, 1>() = p;
        M.row(3) << 0.0, 0.0, 0.0, 1.0;
        return M;
    }
    RigidTransform inverse() const {
        const Matrix3 Rt = R.transpose();
        return {Rt, -(Rt * p)};
    }
    // M · [x; 1]: a point given in the frame M maps from, in the frame it maps to.
    Vector3 apply(const Vector3& x) const { return R * x + p; }
};

inline RigidTransform operator*(const RigidTransform& a, const RigidTransform& b) {
    return {a.R * b.R, a.R * b.p + a.p};
}

}  // namespace robomech
