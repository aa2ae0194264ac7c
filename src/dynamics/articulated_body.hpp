// SPDX-License-Identifier: MIT
// Forward dynamics in O(n) by the articulated-body recursion (course notes Part 5, "Forward
// Dynamics", solved link by link, not through M), in frame 0: H0i = H̄0i + Ai, H̄0i at q̈ = 0,
// Ai = Σ_(k≤i) L0k q̈k; links i..n ask Φ*i = Φ^A_i - I^A_i Ai of joint i. From n down U_i = I^A_i
// L0i, D_i = L0i•U_i, u_i = φi + Φ^A_i•L0i, I^A_i-1 = I(J0,i-1) + I^A_i - U_i U_iᵀ/D_i, Φ^A_i-1 =
// Φ̄i-1 + Φ^A_i - U_i u_i/D_i; from 1 up q̈i = (u_i - U_i•Ai-1)/D_i, Ai = Ai-1 + L0i q̈i. I^A: a 6x6
// symmetric operator (ω, v) -> (C, F), not a pseudo-inertia (math/articulated_inertia.hpp).
#pragma once

#include <vector>

#include "dynamics/inverse_dynamics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/action_matrix.hpp"
#include "math/articulated_inertia.hpp"
#include "math/motion_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/real.hpp"
#include "model/robot.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// From this many joints on, robomech_bench measured the recursion faster than building M and
// factoring it (docs/performance.md, "The articulated-body recursion"): O(n) against O(n³), and
// since 2026-12-24 faster at every size measured, n = 2 to 16 (0.73-0.85 of the M route's time).
constexpr int kArticulatedBodyCrossoverJoints = 2;

// Every intermediate result of the last call, in the storage the caller owns; reusing it across
// calls allocates nothing. Indexed by joint number (1..n, index 0 unused), all in frame 0.
struct ArticulatedBodyData {
    ChainPoses poses;
    ChainScrews screws;
    ChainVelocities velocities;
    ChainAccelerations accelerations;      // H̄0i: the accelerations at q̈ = 0
    std::vector<PseudoInertiaMatrix> J_0;  // J0i
    std::vector<ActionMatrix> Phi_A;       // Φ^A_i: Φ*i when Ai = 0 (N m, N)
    std::vector<ActionMatrix> U;           // I^A_i L0i
    std::vector<Real> D;                   // L0i•U_i (+ armature_i): kg m² or kg
    // 1/D_i, divided once in the pass down: the pass up is a chain of dependent steps, and a
    // division there would hold up each joint's q̈ by its latency.
    std::vector<Real> D_inverse;
    std::vector<Real> u;          // φi + Φ^A_i•L0i: N m or N
    std::vector<MotionMatrix> A;  // Ai = Σ_(k≤i) L0k q̈k (rad/s², m/s²)
    VectorX zero;                 // q̈ = 0, for H̄0i
    VectorX qdd;                  // the result
};

// q̈ (rad/s² or m/s²) from q, q̇ (rad, m; rad/s, m/s) and the motors' actions φ (N m or N), with
// gravity, armature and the external action on the last link as options ask — the q̈ of
// compute_forward_dynamics (joint_space_dynamics.hpp) without building M. Returns data.qdd.
// Throws std::invalid_argument on a wrong size and std::runtime_error if a D_i is not positive.
// Tests: tests/dynamics/articulated_body_test.cpp.
const VectorX& compute_forward_dynamics_articulated(const Robot& robot, const VectorX& q,
                                                    const VectorX& qd, const VectorX& phi,
                                                    const InverseDynamicsOptions& options,
                                                    ArticulatedBodyData& data);
VectorX compute_forward_dynamics_articulated(const Robot& robot, const VectorX& q,
                                             const VectorX& qd, const VectorX& phi,
                                             const InverseDynamicsOptions& options = {});

}  // namespace robomech
