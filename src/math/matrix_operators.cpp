// SPDX-License-Identifier: MIT
#include "math/matrix_operators.hpp"

namespace robomech {

Matrix4 skew(const Matrix4& A) { return A - A.transpose(); }

Real trace(const Matrix4& A) { return A.trace(); }

Real pseudo_scalar_product(const Matrix4& A, const Matrix4& B) {
    // Course indices are 1-based: a14 is A(0, 3).
    return A(0, 3) * B(0, 3) + A(1, 3) * B(1, 3) + A(2, 3) * B(2, 3) + A(2, 1) * B(2, 1) +
           A(0, 2) * B(0, 2) + A(1, 0) * B(1, 0);
}

}  // namespace robomech
