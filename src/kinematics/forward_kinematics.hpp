// SPDX-License-Identifier: MIT
// Position forward kinematics (course notes Part 2): M0n = M01(q1) M12(q2) ... M(n-1,n)(qn),
// and the tool frame M0t = M0n M(n,t). Every frame of the chain is returned, because the
// velocity, acceleration and dynamics recursions all start from them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/robot.hpp"

namespace robomech {

// Indices are frame numbers: M_prev[i] = M(i-1,i) and M_0[i] = M0i for i = 1..n; index 0 holds
// the identity (frame 0 in itself), so M_0[i-1] is always the frame before joint i.
struct ChainPoses {
    std::vector<Eigen::Matrix4d> M_prev;
    std::vector<Eigen::Matrix4d> M_0;
    Eigen::Matrix4d M_0_t = Eigen::Matrix4d::Identity();
};

// q: joint values, rad (revolute) or m (prismatic), size n. Throws std::invalid_argument on a
// wrong size.
ChainPoses compute_forward_kinematics(const Robot& robot, const Eigen::VectorXd& q);

// M_ij = M0i⁻¹ M0j: frame j seen from frame i (0 <= i, j <= n).
Eigen::Matrix4d compute_relative_pose(const ChainPoses& poses, int i, int j);

}  // namespace robomech
