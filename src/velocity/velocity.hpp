// SPDX-License-Identifier: MIT
// Velocity matrices (course notes Part 3, "Velocity Matrix"): Ṁ0i = W0i M0i, built joint by joint
//   W(i-1,i) = L0i q̇i,    W0i = W0,i-1 + W(i-1,i)          (all expressed in frame 0)
// W = [[ω]×  v_O; 0 0]: ω is the angular velocity of link i, v_O the velocity of the point of
// link i that is passing through the origin of frame 0 (not of the link's own origin O_i, whose
// velocity is W0i · O_i). A point P of the link moves with Ṗ = W0i P (MotionMatrix::apply).
#pragma once

#include <vector>

#include "math/motion_matrix.hpp"
#include "math/real.hpp"
#include "velocity/screw.hpp"

namespace robomech {

// Indexed by frame number like ChainPoses (0..n, index 0 the fixed base: zero). All in frame 0,
// rad/s and m/s.
struct ChainVelocities {
    std::vector<MotionMatrix> W_im1_i_in_0;  // W(i-1,i) = L0i q̇i: link i relative to link i-1
    std::vector<MotionMatrix> W_0;           // W0i: link i relative to the base
};

// qd: joint velocities, rad/s (revolute) or m/s (prismatic), one per joint. Throws
// std::invalid_argument on a wrong size. The second form reuses `velocities`' storage.
// Tests: tests/velocity/velocity_test.cpp.
ChainVelocities compute_velocities(const ChainScrews& screws, const VectorX& qd);
void compute_velocities(const ChainScrews& screws, const VectorX& qd, ChainVelocities& velocities);

// W from the angular velocity ω and the velocity v_P of one point P of the link (frame 0):
// (ω, v_P - ω × P). How a body velocity from another engine becomes a W.
MotionMatrix make_velocity_matrix(const Vector3& omega, const Vector3& v_P, const Vector3& P);

}  // namespace robomech
