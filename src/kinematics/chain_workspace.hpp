// SPDX-License-Identifier: MIT
// Scratch storage for the recursions that run from a joint state alone (compute_joint_actions,
// compute_mass_matrix(robot, q), ...): one per thread, grown to the largest chain seen and then
// reused, so a call allocates nothing but its result. It holds no result between calls: every
// function that uses it writes each entry before reading it, and none calls another that uses it.
#pragma once

#include <vector>

#include "math/action_matrix.hpp"
#include "math/motion_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/rigid_transform.hpp"

namespace robomech {

struct ChainWorkspace {
    std::vector<RigidTransform> M_0;        // M0i, i = 0..n
    std::vector<MotionMatrix> L_0;          // L0i (index 0 unused)
    std::vector<MotionMatrix> W_0;          // W0i
    std::vector<AccelerationMatrix> H_0;    // H0i
    std::vector<PseudoInertiaMatrix> J_0;   // J0i
    std::vector<PseudoInertiaMatrix> J_hat; // Ĵh = Σ_(k ≥ h) J0k
};

// This thread's workspace with room for n joints (n + 1 frames).
ChainWorkspace& chain_workspace(int n);

}  // namespace robomech
