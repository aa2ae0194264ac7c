// SPDX-License-Identifier: MIT
// The Denavit-Hartenberg matrix of one joint, M(i-1,i)(q_i): the pose of frame i in frame i-1.
// Course notes Part 1. Standard (distal, the course's):
//   M(i-1,i) = Rz(θi) Tz(di) Tx(ai) Rx(αi) = [cθ -sθcα sθsα a·cθ; sθ cθcα -cθsα a·sθ; 0 sα cα d; 0 0 0 1]
// Modified (Craig's, proximal):
//   M(i-1,i) = Rx(αi-1) Tx(ai-1) Rz(θi) Tz(di) = [cθ -sθ 0 a; sθcα cθcα -sα -d·sα; sθsα cθsα cα d·cα; 0 0 0 1]
// with θi = q_i + θ (revolute) or di = q_i + d (prismatic).
#pragma once

#include <Eigen/Core>
#include <string>

#include "model/robot.hpp"

namespace robomech {

// M(i-1,i) for the row at joint value q (rad or m), written out in closed form.
Eigen::Matrix4d make_dh_transform(DhConvention convention, const DhRow& row, double q);

// θi and di of a row at joint value q: the variable one is q plus the constant part.
double joint_theta(const DhRow& row, double q);
double joint_d(const DhRow& row, double q);

std::string to_string(JointType type);
std::string to_string(DhConvention convention);

}  // namespace robomech
