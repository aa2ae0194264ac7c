// SPDX-License-Identifier: MIT
// The pseudo-inertia matrix of a link (course notes Part 5, "Inertial matrix of a Rigid Body"):
//   J = ∫ [x y z 1]ᵀ [x y z 1] dm = [Jxx Jxy Jxz m·xG; Jxy Jyy Jyz m·yG; Jxz Jyz Jzz m·zG;
//                                     m·xG m·yG m·zG m]      (about the origin of the link frame)
// related to the inertia tensor about the same origin by Ixx = Jyy + Jzz (and cyclic),
// Ixy = -Jxy, so Jxx = (-Ixx + Iyy + Izz)/2. The inverse is exact, so the two round-trip.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/rigid_transform.hpp"
#include "model/robot.hpp"

namespace robomech {

// J in the link's own frame from mass, centre of mass and the inertia tensor about the centre
// of mass (parallel-axis shift to the frame origin included): the 4x4 view and the structured
// form (math/pseudo_inertia_matrix.hpp) the recursions use.
Eigen::Matrix4d to_pseudo_inertia(const LinkInertia& inertia);
PseudoInertiaMatrix to_pseudo_inertia_matrix(const LinkInertia& inertia);

// Mass, centre of mass and inertia tensor about the centre of mass from J. J(3,3) must be > 0.
LinkInertia from_pseudo_inertia(const Eigen::Matrix4d& J);

// A pseudo-inertia J given in frame b, expressed in frame a: J_a = M_a_b · J_b · M_a_bᵀ.
Eigen::Matrix4d to_frame_pseudo_inertia(const Eigen::Matrix4d& M_a_b, const Eigen::Matrix4d& J_in_b);

// J0i = M0i J(i) M0iᵀ for every link i = 1..n (index 0, the fixed base, is zero); the last link
// carries the payload at the robot's ratio (make_link_inertia). kg, kg m, kg m².
std::vector<Eigen::Matrix4d> compute_pseudo_inertias_in_0(const Robot& robot, const ChainPoses& poses);
// The recursion's form: J_0[i] = J0i (i = 1..n) from the frames M_0 of compute_frames.
void compute_pseudo_inertias_in_0(const Robot& robot, const std::vector<RigidTransform>& M_0,
                                  std::vector<PseudoInertiaMatrix>& J_0);

}  // namespace robomech
