// SPDX-License-Identifier: MIT
// Acceleration matrices (course notes Part 3, "Acceleration Matrix"): M̈0i = H0i M0i, H = Ẇ + W².
// Legnani's recursion from the screw matrices (all in frame 0):
//   H(i-1,i) = L0i q̈i + (L0i q̇i)²,    H0i = H0,i-1 + H(i-1,i) + 2 W0,i-1 W(i-1,i)
// and the course's own route through the derivatives of the DH matrices (dh_derivatives.hpp):
//   H0i = H0,i-1 + M0,i-1 M̈(i-1,i) M(i,0) + 2 W0,i-1 W(i-1,i),   M(i,0) = M0i⁻¹
// H = [[α]× + [ω]×²  a_O; 0 0]: α = axial(H - W²), and a point P of the link has P̈ = H P.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/motion_matrix.hpp"
#include "model/robot.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// Indexed by frame number (0..n, index 0 the fixed base: zero). All in frame 0, rad/s² in the
// rotation block (Ω̇ + Ω²), m/s² in the last column.
struct ChainAccelerations {
    std::vector<Eigen::Matrix4d> H_rel_in_0;  // H(i-1,i): link i relative to link i-1
    std::vector<Eigen::Matrix4d> H_0;         // H0i: link i relative to the base
};

// qdd: joint accelerations, rad/s² or m/s², one per joint; `velocities` from compute_velocities
// with the same screws. Throws std::invalid_argument on a wrong size.
// Tests: tests/velocity/acceleration_test.cpp.
ChainAccelerations compute_accelerations(const ChainScrews& screws,
                                         const ChainVelocities& velocities,
                                         const Eigen::VectorXd& qdd);

// One step of Legnani's recursion on structured matrices (math/motion_matrix.hpp), with
// W(i-1,i) = L0i q̇i:  H0i = H0,i-1 + L0i q̈i + (W(i-1,i) + 2 W0,i-1) W(i-1,i)
// — the same sum as H0,i-1 + H(i-1,i) + 2 W0,i-1 W(i-1,i), with one product instead of two.
AccelerationMatrix make_acceleration_step(const AccelerationMatrix& H_0_prev,
                                          const MotionMatrix& W_0_prev, const MotionMatrix& L_0_i,
                                          double qd_i, double qdd_i);

// The forward pass for links 1..n from the screws L_0 (compute_screws): W_0[i] = W0i and
// H_0[i] = H0i (index 0, the base, set to zero). qdd == nullptr stands for q̈ = 0.
void compute_motion(const std::vector<MotionMatrix>& L_0, const Eigen::VectorXd& qd,
                    const Eigen::VectorXd* qdd, std::vector<MotionMatrix>& W_0,
                    std::vector<AccelerationMatrix>& H_0);

// The course's route, from the joint values and rates alone (no screw matrix):
//   W(i-1,i) = M0,i-1 Ṁ(i-1,i) M(i,0),  W0i = W0,i-1 + W(i-1,i),
//   H0i = H0,i-1 + M0,i-1 M̈(i-1,i) M(i,0) + 2 W0,i-1 W(i-1,i).
struct DhDerivativeRoute {
    std::vector<Eigen::Matrix4d> M_dot_prev;   // Ṁ(i-1,i), in frame i-1 (m/s, rad/s)
    std::vector<Eigen::Matrix4d> M_ddot_prev;  // M̈(i-1,i), in frame i-1
    ChainVelocities velocities;
    ChainAccelerations accelerations;
};
// poses = compute_forward_kinematics(robot, q). SI joint vectors of size n.
DhDerivativeRoute compute_motion_by_dh_derivatives(const Robot& robot, const ChainPoses& poses,
                                                   const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& qd,
                                                   const Eigen::VectorXd& qdd);

// α = axial(H - W²) of a link (rad/s², in the frame H and W are expressed in). [ω]×² is
// symmetric, so the antisymmetric part of H alone holds α; taking W² off makes the block exactly
// [α]×, the course's "H0i - W0i²".
Eigen::Vector3d make_angular_acceleration(const Eigen::Matrix4d& H, const Eigen::Matrix4d& W);
// P̈ = H P of a point P of the link (m, m/s², the frame H is expressed in).
Eigen::Vector3d make_point_acceleration(const Eigen::Matrix4d& H, const Eigen::Vector3d& P);
// The acceleration of the origin O_i of frame i: H0i applied to the last column of M0i.
Eigen::Vector3d make_origin_acceleration(const Eigen::Matrix4d& H_0_i,
                                         const Eigen::Matrix4d& M_0_i);
// H from α, ω and the acceleration a_P of one point P of the link (frame 0):
// [[α]× + [ω]×², a_P - ([α]× + [ω]×²) P; 0 0].
Eigen::Matrix4d make_acceleration_matrix(const Eigen::Vector3d& alpha, const Eigen::Vector3d& omega,
                                         const Eigen::Vector3d& a_P, const Eigen::Vector3d& P);

}  // namespace robomech
