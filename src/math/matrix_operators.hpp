// SPDX-License-Identifier: MIT
// The three operators of Legnani's matrix method (course notes Part 5, "Other related important
// matrix operations"), used by every dynamics formula:
//   skew{A} = A - Aᵀ
//   trace{A} = Σ a_ii
//   A•B = a14 b14 + a24 b24 + a34 b34 + a32 b32 + a13 b13 + a21 b21   (the pseudo-scalar product)
// The pseudo-scalar product of an action matrix Φ with a screw matrix L is the power-conjugate
// joint action: the torque (revolute) or force (prismatic) that Φ exerts along L.
#pragma once

#include "math/real.hpp"

namespace robomech {

Matrix4 skew(const Matrix4& A);

Real trace(const Matrix4& A);

Real pseudo_scalar_product(const Matrix4& A, const Matrix4& B);

}  // namespace robomech
