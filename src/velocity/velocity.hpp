// SPDX-License-Identifier: MIT
// Velocity matrices (course notes Part 3, "Velocity Matrix"): Ṁ0i = W0i M0i, built joint by joint
//   W(i-1,i) = L0i q̇i,    W0i = W0,i-1 + W(i-1,i)          (all expressed in frame 0)
// W = [[ω]×  v_O; 0 0]: ω is the angular velocity of link i, v_O the velocity of the point of
// link i that is passing through the origin of frame 0 (not of the link's own origin O_i, whose
// velocity is W0i · O_i). A point P of the link moves with Ṗ = W0i P.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "velocity/screw.hpp"

namespace robomech {

// Indexed by frame number like ChainPoses (0..n, index 0 the fixed base: zero). All in frame 0,
// rad/s in the rotation block, m/s in the last column.
struct ChainVelocities {
    std::vector<Eigen::Matrix4d> W_rel_in_0;  // W(i-1,i) = L0i q̇i: link i relative to link i-1
    std::vector<Eigen::Matrix4d> W_0;         // W0i: link i relative to the base
};

// qd: joint velocities, rad/s (revolute) or m/s (prismatic), one per joint. Throws
// std::invalid_argument on a wrong size. Tests: tests/velocity/velocity_test.cpp.
ChainVelocities compute_velocities(const ChainScrews& screws, const Eigen::VectorXd& qd);

// ω of a velocity matrix (rad/s, in the frame W is expressed in).
Eigen::Vector3d make_angular_velocity(const Eigen::Matrix4d& W);
// Ṗ = W P of a point P of the moving link (P and Ṗ in the frame W is expressed in; m, m/s).
Eigen::Vector3d make_point_velocity(const Eigen::Matrix4d& W, const Eigen::Vector3d& P);
// The velocity of the origin O_i of frame i: W0i applied to the last column of M0i (m/s, frame 0).
Eigen::Vector3d make_origin_velocity(const Eigen::Matrix4d& W_0_i, const Eigen::Matrix4d& M_0_i);
// W from the angular velocity ω and the velocity v_P of one point P of the link (frame 0):
// [[ω]×, v_P - ω × P; 0 0]. How a body velocity from another engine becomes a W.
Eigen::Matrix4d make_velocity_matrix(const Eigen::Vector3d& omega, const Eigen::Vector3d& v_P,
                                     const Eigen::Vector3d& P);

}  // namespace robomech
