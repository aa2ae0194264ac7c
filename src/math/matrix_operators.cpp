// SPDX-License-Identifier: MIT
#include "math/matrix_operators.hpp"

namespace robomech {

Eigen::Matrix4d skew(const Eigen::Matrix4d& A) { return A - A.transpose(); }

double trace(const Eigen::Matrix4d& A) { return A.trace(); }

double pseudo_scalar_product(const Eigen::Matrix4d& A, const Eigen::Matrix4d& B) {
    // Course indices are 1-based: a14 is A(0, 3).
    return A(0, 3) * B(0, 3) + A(1, 3) * B(1, 3) + A(2, 3) * B(2, 3) + A(2, 1) * B(2, 1) +
           A(0, 2) * B(0, 2) + A(1, 0) * B(1, 0);
}

}  // namespace robomech
