// SPDX-License-Identifier: MIT
// Inverse dynamics with action matrices (course notes Part 5, "Inverse Dynamics"). Each link's
// dynamic equilibrium -Φ*i + Φ*i+1 + Φi = 0 gives, from the last link down (Φ*n+1 = 0),
//   Φ*i = -skew{H0i J0i} + skew{Hg J0i} + Φ*i+1 + Φ̃i
// (inertia, weight, the link beyond, external actions), and the joint action is the
// pseudo-scalar product φi = -Φ*i • L0i: a torque (N m) for a revolute joint, a force (N) for a
// prismatic one. Hg = [0 g; 0 0] is gravity's acceleration matrix. All matrices in frame 0.
#pragma once

#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/action_matrix.hpp"
#include "math/motion_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/real.hpp"
#include "model/robot.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"

namespace robomech {

// Hg = [0 0 0 gx; 0 0 0 gy; 0 0 0 gz; 0 0 0 0], g in frame 0 (m/s²).
AccelerationMatrix make_gravity_acceleration_matrix(const Vector3& gravity_in_0);

// The action matrix of a wrench the environment applies on the tool (a contact, a push): the
// force F (N) at the TCP, P = the origin of M0t, and the moment C (N m), both in frame 0.
// In the joints it costs φ_F = -J_tᵀ [C; F] (J_t the tool Jacobian, angular rows first).
ActionMatrix make_tcp_action_matrix(const ChainPoses& poses, const Vector3& force,
                                    const Vector3& moment);

// Link i's own action matrix, what its inertia and weight ask of the chain at its base:
// Φi = -skew{H0i J0i} + skew{Hg J0i} = -skew{(H0i - Hg) J0i}; Φ*i = Φi + Φ*i+1.
// Inline: the recursions call it once per link, and its result is six numbers.
inline ActionMatrix compute_link_action(const AccelerationMatrix& H_0_i,
                                        const AccelerationMatrix& H_g,
                                        const PseudoInertiaMatrix& J_0_i) {
    // Gravity's term joins the inertia's: skew{Hg J} - skew{H J} = -skew{(H - Hg) J}.
    return -skew_product(H_0_i - H_g, J_0_i);
}

struct InverseDynamicsOptions {
    bool gravity = true;
    bool armature = false;  // add armature_i · q̈_i (the motors' reflected rotor inertia)
    // An external action on the last link, in frame 0 (e.g. a wrench at the TCP from
    // make_tcp_action_matrix). Zero by default.
    ActionMatrix external_on_last_link;
};

struct JointActions {
    VectorX phi;                           // φ1..φn (N m or N)
    std::vector<ActionMatrix> Phi_star_0;  // Φ*i for i = 1..n in frame 0 (index 0 unused)
};

// From the chain's screws, pseudo-inertias in frame 0 (compute_pseudo_inertias_in_0) and
// accelerations (compute_accelerations); qdd is used only for the armature term. The one inverse
// dynamics loop of the library. Tests: tests/dynamics/inverse_dynamics_gravity_test.cpp and the
// Simbody cross-checks in tests/dynamics/joint_space_dynamics_test.cpp.
JointActions compute_inverse_dynamics(const Robot& robot, const ChainScrews& screws,
                                      const std::vector<PseudoInertiaMatrix>& J_0,
                                      const ChainAccelerations& accelerations, const VectorX& qdd,
                                      const InverseDynamicsOptions& options = {});
void compute_inverse_dynamics(const Robot& robot, const ChainScrews& screws,
                              const std::vector<PseudoInertiaMatrix>& J_0,
                              const ChainAccelerations& accelerations, const VectorX& qdd,
                              const InverseDynamicsOptions& options, JointActions& actions);

}  // namespace robomech
