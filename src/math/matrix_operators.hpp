// SPDX-License-Identifier: MIT
// The three operators of Legnani's matrix method (course notes Part 5, "Other related important
// matrix operations"), used by every dynamics formula:
//   skew{A} = A - Aᵀ
//   trace{A} = Σ a_ii
//   A•B = a14 b14 + a24 b24 + a34 b34 + a32 b32 + a13 b13 + a21 b21   (the pseudo-scalar product)
// The pseudo-scalar product of an action matrix Φ with a screw matrix L is the power-conjugate
// joint action: the torque (revolute) or force (prismatic) that Φ exerts along L.
#pragma once

#include <Eigen/Core>

namespace robomech {

Eigen::Matrix4d skew(const Eigen::Matrix4d& A);

double trace(const Eigen::Matrix4d& A);

double pseudo_scalar_product(const Eigen::Matrix4d& A, const Eigen::Matrix4d& B);

}  // namespace robomech
