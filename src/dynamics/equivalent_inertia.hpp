// SPDX-License-Identifier: MIT
// The equivalent inertia each motor sees with the other joints held still (course notes Part 5,
// "Calculation of equivalent inertia"): express every link k the joint moves in the frame of
// the joint's axis, I_ak = M_ak J(k) M_akᵀ, and add up
//   revolute joint:  Σ_k (I_ak(1,1) + I_ak(2,2)) = Σ_k ∫(x² + y²) dm   (moment about the axis)
//   prismatic joint: Σ_k I_ak(4,4) = Σ_k m_k                          (the mass it carries)
// (the notes swap the two labels). It equals the mass matrix's diagonal m_ii; armature adds.
#pragma once

#include <Eigen/Core>

#include "kinematics/forward_kinematics.hpp"
#include "model/robot.hpp"

namespace robomech {

// kg m² (revolute) or kg (prismatic), one per joint.
Eigen::VectorXd compute_equivalent_inertias(const Robot& robot, const ChainPoses& poses,
                                            bool with_armature = false);

}  // namespace robomech
