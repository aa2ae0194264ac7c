// SPDX-License-Identifier: MIT
// The pseudo-inertia matrix of a link (course notes Part 5, "Inertial matrix of a Rigid Body"):
//   J = ∫ [x y z 1]ᵀ [x y z 1] dm = [Jxx Jxy Jxz m·xG; Jxy Jyy Jyz m·yG; Jxz Jyz Jzz m·zG;
//                                     m·xG m·yG m·zG m]      (about the origin of the link frame)
// related to the inertia tensor about the same origin by Ixx = Jyy + Jzz (and cyclic),
// Ixy = -Jxy, so Jxx = (-Ixx + Iyy + Izz)/2. The inverse is exact, so the two round-trip.
#pragma once

#include <Eigen/Core>

#include "model/robot.hpp"

namespace robomech {

// J in the link's own frame from mass, centre of mass and the inertia tensor about the centre
// of mass (parallel-axis shift to the frame origin included).
Eigen::Matrix4d to_pseudo_inertia(const LinkInertia& inertia);

// Mass, centre of mass and inertia tensor about the centre of mass from J. J(3,3) must be > 0.
LinkInertia from_pseudo_inertia(const Eigen::Matrix4d& J);

}  // namespace robomech
