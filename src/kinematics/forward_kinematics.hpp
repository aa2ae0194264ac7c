// SPDX-License-Identifier: MIT
// Position forward kinematics (course notes Part 2): M0n = M01(q1) M12(q2) ... M(n-1,n)(qn),
// and the tool frame M0t = M0n M(n,t). Every frame of the chain is returned, because the
// velocity, acceleration and dynamics recursions all start from them. The frames are
// RigidTransforms (math/rigid_transform.hpp: only R and p are stored and multiplied); a lesson
// prints their 4x4 view with to_matrix(). The one forward-kinematics recursion of the library:
// the lessons print and the benchmark times this function.
#pragma once

#include <vector>

#include "math/real.hpp"
#include "math/rigid_transform.hpp"
#include "model/dh.hpp"
#include "model/robot.hpp"

namespace robomech {

// Indices are frame numbers: M_im1_i[i] = M(i-1,i) and M_0[i] = M0i for i = 1..n; index 0 holds
// the identity (frame 0 in itself), so M_0[i-1] is always the frame before joint i.
struct ChainPoses {
    std::vector<RigidTransform> M_im1_i;
    std::vector<RigidTransform> M_0;
    RigidTransform M_0_t;  // the tool frame in frame 0
    // dh_values[i]: cos θi, sin θi and di, what M(i-1,i) was built from (index 0 unused).
    std::vector<DhJointValues> dh_values;
};

// q: joint values, rad (revolute) or m (prismatic), size n. Throws std::invalid_argument on a
// wrong size. Tests: tests/kinematics/forward_kinematics_test.cpp.
ChainPoses compute_forward_kinematics(const Robot& robot, const VectorX& q);
// The same into `poses`, reusing its storage (no allocation once it has held this chain).
void compute_forward_kinematics(const Robot& robot, const VectorX& q, ChainPoses& poses);

// M_ij = M0i⁻¹ M0j: frame j seen from frame i (0 <= i, j <= n).
RigidTransform compute_relative_pose(const ChainPoses& poses, int i, int j);

}  // namespace robomech
