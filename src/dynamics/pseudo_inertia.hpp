// SPDX-License-Identifier: MIT
// The pseudo-inertia matrix of a link (course notes Part 5, "Inertial matrix of a Rigid Body"):
//   J = ∫ [x y z 1]ᵀ [x y z 1] dm = [Jxx Jxy Jxz m·xG; Jxy Jyy Jyz m·yG; Jxz Jyz Jzz m·zG;
//                                     m·xG m·yG m·zG m]      (about the origin of the link frame)
// related to the inertia tensor about the same origin by Ixx = Jyy + Jzz (and cyclic),
// Ixy = -Jxy, so Jxx = (-Ixx + Iyy + Izz)/2. The inverse is exact, so the two round-trip.
// J is held as a PseudoInertiaMatrix (math/pseudo_inertia_matrix.hpp); to_matrix() prints it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "model/robot.hpp"

namespace robomech {

// J in the link's own frame from mass, centre of mass and the inertia tensor about the centre
// of mass (parallel-axis shift to the frame origin included). Tests: pseudo_inertia_test.cpp.
PseudoInertiaMatrix to_pseudo_inertia(const LinkInertia& inertia);

// Mass, centre of mass and inertia tensor about the centre of mass from J. J.m must be > 0.
LinkInertia from_pseudo_inertia(const PseudoInertiaMatrix& J);

// J0i = M0i J(i) M0iᵀ for every link i = 1..n (index 0, the fixed base, is zero); the last link
// carries the payload at the robot's ratio (make_link_inertia). kg, kg m, kg m². The second form
// reuses `J_0`'s storage.
std::vector<PseudoInertiaMatrix> compute_pseudo_inertias_in_0(const Robot& robot,
                                                              const ChainPoses& poses);
void compute_pseudo_inertias_in_0(const Robot& robot, const ChainPoses& poses,
                                  std::vector<PseudoInertiaMatrix>& J_0);

}  // namespace robomech
