// SPDX-License-Identifier: MIT
// Screw matrices (course notes Part 3, "Screw Matrix"). A joint's screw matrix L turns its joint
// rate into the velocity matrix of the link it moves: W = L q̇. In the joint's own frame
//   revolute:  L = [0 -1 0 0; 1 0 0 0; 0 0 0 0; 0 0 0 0]   (turning about z)
//   prismatic: L = [0 0 0 0; 0 0 0 0; 0 0 0 1; 0 0 0 0]    (sliding along z)
// and in the base frame L0i = M0,i-1 · L(i) · M(i-1,0) (standard DH: joint i turns about Z(i-1)).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/motion_matrix.hpp"
#include "math/rigid_transform.hpp"
#include "model/robot.hpp"

namespace robomech {

// [u]×: the matrix with [u]× x = u × x.
Eigen::Matrix3d make_cross_product_matrix(const Eigen::Vector3d& u);
// The vector u of a skew-symmetric 3x3 matrix [u]× (its antisymmetric part, so round-off in
// the symmetric part is ignored).
Eigen::Vector3d make_axial_vector(const Eigen::Matrix3d& A);

// L(i) of a joint in the frame whose z axis is the joint axis, through that frame's origin.
// Tests: tests/velocity/screw_test.cpp ("by hand").
Eigen::Matrix4d make_screw_matrix_in_own_frame(JointType type);

// L of a joint whose axis has unit direction u and passes through the point P, both in the
// frame L is expressed in (m): revolute [[u]×, P × u; 0 0], prismatic [0, u; 0 0].
Eigen::Matrix4d make_screw_matrix(JointType type, const Eigen::Vector3d& u,
                                  const Eigen::Vector3d& P);

// A Legnani matrix (L, W or H) given in frame b, expressed in frame a: M_a_b · X_b · M_b_a.
// The course's check "L(2) = M21 L(1) M12" is to_frame(M_2_1, L_in_1).
Eigen::Matrix4d to_frame(const Eigen::Matrix4d& M_a_b, const Eigen::Matrix4d& X_in_b);

// The joint axis of a screw matrix, in the frame it is expressed in: the unit direction u and,
// for a revolute joint, the point of the axis nearest to the origin (m; zero for prismatic).
struct ScrewAxis {
    JointType type = JointType::Revolute;
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
};
ScrewAxis to_screw_axis(const Eigen::Matrix4d& L);

// The number of the frame whose z axis is joint i's axis: i-1 in the standard (distal)
// convention, i in the modified (proximal) one.
int joint_axis_frame(DhConvention convention, int i);

// Indexed by joint number like ChainPoses: L_in_0[i] = L0i for i = 1..n (frame 0, 1/s for a
// revolute joint, m-free for a prismatic one: W = L q̇ has rad/s and m/s). L_in_0[0] is zero.
struct ChainScrews {
    std::vector<JointType> types;         // types[i] = type of joint i; types[0] unused
    std::vector<Eigen::Matrix4d> L_in_0;  // L0i
};

// L0i = M0k L(i) M0k⁻¹ with k = joint_axis_frame(convention, i), from the chain's poses.
ChainScrews compute_screw_matrices(const Robot& robot, const ChainPoses& poses);

// L0i of joint i from the frame k whose z axis is its axis, M0k: M0k L(i) M0k⁻¹ written out,
// revolute (ω, v) = (z_k, p_k × z_k), prismatic (0, z_k) — z_k the third column of R0k.
MotionMatrix make_joint_screw(JointType type, const RigidTransform& M_0_k);

// The recursion's form: L_0[i] = L0i (i = 1..n) from the frames M_0 of compute_frames.
void compute_screws(const Robot& robot, const std::vector<RigidTransform>& M_0,
                    std::vector<MotionMatrix>& L_0);

}  // namespace robomech
