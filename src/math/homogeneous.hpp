// SPDX-License-Identifier: MIT
// Homogeneous 4x4 matrices M = [R p; 0 1] and the elementary ones the course builds every frame
// from: Rx, Ry, Rz (rotations) and Tx, Ty, Tz (translations). Course notes Part 1.
// M⁻¹ = [Rᵀ -Rᵀp; 0 1] is the course's M_rec: cheaper and exactly rigid, unlike a general inverse.
#pragma once

#include <Eigen/Core>

namespace robomech {

Eigen::Matrix4d make_Rx(double angle);  // rad
Eigen::Matrix4d make_Ry(double angle);
Eigen::Matrix4d make_Rz(double angle);
Eigen::Matrix4d make_Tx(double distance);  // m
Eigen::Matrix4d make_Ty(double distance);
Eigen::Matrix4d make_Tz(double distance);

// [R p; 0 1] from a rotation and a translation.
Eigen::Matrix4d make_homogeneous(const Eigen::Matrix3d& R, const Eigen::Vector3d& p);

// The course's M_rec: the inverse of a rigid transform, [Rᵀ -Rᵀp; 0 1], for a matrix met as a
// 4x4 (a goal pose, a printed matrix of the notes): RigidTransform::inverse on its blocks.
Eigen::Matrix4d invert_homogeneous(const Eigen::Matrix4d& M);

// Largest deviation from rigidity: max(|RᵀR - I|max, |det R - 1|, |bottom row - [0 0 0 1]|max).
double measure_rigidity_error(const Eigen::Matrix4d& M);

}  // namespace robomech
