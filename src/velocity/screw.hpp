// SPDX-License-Identifier: MIT
// Screw matrices (course notes Part 3, "Screw Matrix"): the motion of a joint per unit joint rate.
// In the joint's own frame (z along the axis) L(i) = [[z]× 0; 0 0] (revolute) or [0 z; 0 0]
// (prismatic); seen from frame 0, L0i = M0k L(i) M0k⁻¹ with k the frame whose z axis is the joint
// axis (k = i-1 in the standard convention, i in the modified one):
//   revolute (ω, v) = (z_k, p_k × z_k),   prismatic (0, z_k),   z_k the third column of R0k.
#pragma once

#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/motion_matrix.hpp"
#include "math/real.hpp"
#include "math/rigid_transform.hpp"
#include "model/robot.hpp"

namespace robomech {

// L of a joint whose axis has unit direction u and passes through the point P, both in the
// frame L is expressed in (m): revolute (u, P × u), prismatic (0, u).
// Tests: tests/velocity/screw_test.cpp ("by hand").
MotionMatrix make_screw_matrix(JointType type, const Vector3& u, const Vector3& P);

// L(i) of a joint in the frame whose z axis is the joint axis, through that frame's origin.
MotionMatrix make_screw_matrix_in_own_frame(JointType type);

// The joint axis of a screw matrix, in the frame it is expressed in: the unit direction u and,
// for a revolute joint, the point of the axis nearest to the origin (m; zero for prismatic).
struct ScrewAxis {
    JointType type = JointType::Revolute;
    Vector3 direction = Vector3::UnitZ();
    Vector3 point = Vector3::Zero();
};
ScrewAxis to_screw_axis(const MotionMatrix& L);

// The number of the frame whose z axis is joint i's axis: i-1 in the standard (distal)
// convention, i in the modified (proximal) one.
int joint_axis_frame(DhConvention convention, int i);

// Indexed by joint number like ChainPoses: L_0[i] = L0i for i = 1..n (frame 0, 1/s for a
// revolute joint, m-free for a prismatic one: W = L q̇ has rad/s and m/s). L_0[0] is zero.
struct ChainScrews {
    std::vector<JointType> types;  // types[i] = type of joint i; types[0] unused
    std::vector<MotionMatrix> L_0;
};

// L0i of every joint from the chain's poses; the second form reuses `screws`' storage.
ChainScrews compute_screws(const Robot& robot, const ChainPoses& poses);
void compute_screws(const Robot& robot, const ChainPoses& poses, ChainScrews& screws);

}  // namespace robomech
