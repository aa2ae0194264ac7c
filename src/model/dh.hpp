// SPDX-License-Identifier: MIT
// The Denavit-Hartenberg matrix of one joint, M(i-1,i)(q_i): the pose of frame i in frame i-1.
// Course notes Part 1. Standard (distal, the course's):
//   M(i-1,i) = Rz(θi) Tz(di) Tx(ai) Rx(αi) = [cθ -sθcα sθsα a·cθ; sθ cθcα -cθsα a·sθ; 0 sα cα d; 0
//   0 0 1]
// Modified (Craig's, proximal):
//   M(i-1,i) = Rx(αi-1) Tx(ai-1) Rz(θi) Tz(di) = [cθ -sθ 0 a; sθcα cθcα -sα -d·sα; sθsα cθsα cα
//   d·cα; 0 0 0 1]
// with θi = q_i + θ (revolute) or di = q_i + d (prismatic). The one place the closed form is
// written: forward kinematics composes it (kinematics/forward_kinematics.cpp), the tests check it
// against the product of the elementary matrices (tests/model/dh_test.cpp).
#pragma once

#include <Eigen/Core>
#include <string>

#include "math/rigid_transform.hpp"
#include "model/robot.hpp"

namespace robomech {

// θi and di of a row at joint value q: the variable one is q plus the constant part.
double joint_theta(const DhRow& row, double q);
double joint_d(const DhRow& row, double q);

// M(i-1,i) from cos θi, sin θi and di (rad, m): the closed form, used where θi's cosine and
// sine are already known.
RigidTransform make_dh_transform(DhConvention convention, const DhRow& row, double cos_theta,
                                 double sin_theta, double d);
// M(i-1,i) for the row at joint value q (rad or m).
RigidTransform make_dh_transform(DhConvention convention, const DhRow& row, double q);

// M0,i-1 · M(i-1,i), the same matrix multiplied on the left by a frame, written as the product
// by its elementary rotations (standard: R0,i-1 Rz(θ) Rx(α), p + a x' + d z; modified:
// R0,i-1 Rx(α) Rz(θ), p + a x + d z''), which takes half the products of a general one.
// The forward-kinematics recursion's step; tests/model/dh_test.cpp checks it against the product.
RigidTransform compose_with_dh_transform(const RigidTransform& M_0_im1, DhConvention convention,
                                         const DhRow& row, double cos_theta, double sin_theta,
                                         double d);

std::string to_string(JointType type);
std::string to_string(DhConvention convention);

}  // namespace robomech
