// SPDX-License-Identifier: MIT
// Homogeneous 4x4 matrices M = [R p; 0 1] and the elementary ones the course builds every frame
// from: Rx, Ry, Rz (rotations) and Tx, Ty, Tz (translations). Course notes Part 1.
// M⁻¹ = [Rᵀ -Rᵀp; 0 1] is the course's M_rec: cheaper and exactly rigid, unlike a general inverse.
#pragma once

#include "math/real.hpp"

namespace robomech {

Matrix4 make_Rx(Real angle);  // rad
Matrix4 make_Ry(Real angle);
Matrix4 make_Rz(Real angle);
Matrix4 make_Tx(Real distance);  // m
Matrix4 make_Ty(Real distance);
Matrix4 make_Tz(Real distance);

// [R p; 0 1] from a rotation and a translation.
Matrix4 make_homogeneous(const Matrix3& R, const Vector3& p);

// The course's M_rec: the inverse of a rigid transform, [Rᵀ -Rᵀp; 0 1], for a matrix met as a
// 4x4 (a goal pose, a printed matrix of the notes): RigidTransform::inverse on its blocks.
Matrix4 invert_homogeneous(const Matrix4& M);

// Largest deviation from rigidity: max(|RᵀR - I|max, |det R - 1|, |bottom row - [0 0 0 1]|max).
Real measure_rigidity_error(const Matrix4& M);

}  // namespace robomech
