// SPDX-License-Identifier: MIT
// The cross-product matrix and its inverse, used by every velocity-type matrix of the course:
//   [u]× = [0 -uz uy; uz 0 -ux; -uy ux 0],   [u]× x = u × x,
// and the axial vector of a 3x3 matrix A, the u of its antisymmetric part (A - Aᵀ)/2 = [u]×
// (so round-off in a symmetric part is ignored). Course notes Part 3. The one place each is
// written; tests/math/cross_product_test.cpp checks both against the cross product.
#pragma once

#include "math/real.hpp"

namespace robomech {

inline Matrix3 make_cross_product_matrix(const Vector3& u) {
    Matrix3 A;
    A << 0.0, -u.z(), u.y(),  //
        u.z(), 0.0, -u.x(),   //
        -u.y(), u.x(), 0.0;
    return A;
}

template <typename Derived>
Vector3 make_axial_vector(const Eigen::MatrixBase<Derived>& A) {
    return 0.5 * Vector3(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
}

}  // namespace robomech
