// SPDX-License-Identifier: MIT
// Position forward kinematics (course notes Part 2): M0n = M01(q1) M12(q2) ... M(n-1,n)(qn),
// and the tool frame M0t = M0n M(n,t). Every frame of the chain is returned, because the
// velocity, acceleration and dynamics recursions all start from them. The products run on
// RigidTransform (math/rigid_transform.hpp: only R and p are multiplied); ChainPoses holds their
// 4x4 views, which is what the lessons print.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "math/rigid_transform.hpp"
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
// The same into `poses`, reusing its storage (no allocation once it has held this chain).
void compute_forward_kinematics(const Robot& robot, const Eigen::VectorXd& q, ChainPoses& poses);

// M(i-1,i)(q) of one DH row as a RigidTransform: the closed form of make_dh_transform
// (model/dh.hpp). cos αi and sin αi are passed in: they are constants of the robot.
RigidTransform make_dh_rigid_transform(DhConvention convention, const DhRow& row, double q,
                                       double cos_alpha, double sin_alpha);

// The recursion itself: M_0[i] = M0i for i = 0..n (M_0 must hold n + 1 entries), and the tool
// frame M0t. Checks the size of q.
RigidTransform compute_frames(const Robot& robot, const Eigen::VectorXd& q,
                              std::vector<RigidTransform>& M_0);

// M_ij = M0i⁻¹ M0j: frame j seen from frame i (0 <= i, j <= n).
Eigen::Matrix4d compute_relative_pose(const ChainPoses& poses, int i, int j);

}  // namespace robomech
