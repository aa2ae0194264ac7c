// SPDX-License-Identifier: MIT
// The equation of motion in joint space (course notes Part 5, "Forward Dynamics"):
//   M(q) q̈ = F(q, q̇) + φ,     F = -φ(q, q̇, q̈ = 0)
// where F gathers everything that does not multiply q̈ (gravity, centrifugal and Coriolis terms,
// external actions) and φ are the motors' actions (the notes put φ inside F; here it stands on
// its own so that F is what the robot does by itself). Forward dynamics solves it for q̈ with a
// Cholesky factorisation of M (symmetric positive definite).
//
// Every function here starts from a joint state and runs the chain through the library's one
// implementation of each step — compute_forward_kinematics, compute_screws, compute_velocities,
// compute_accelerations, compute_pseudo_inertias_in_0, compute_inverse_dynamics,
// compute_mass_matrix, compute_energy — keeping every
// intermediate result in a ChainDynamicsData the caller owns (Pinocchio's Data): after a call it
// holds that state's poses, screws, ..., and reusing it across calls allocates nothing. The forms
// without a ChainDynamicsData make a fresh one.
#pragma once

#include <functional>
#include <vector>

#include "dynamics/energy.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/real.hpp"
#include "model/robot.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// The motors' actions as a function of time and state (N m or N per joint): what a forward
// dynamics simulation is driven by.
using ActionLaw = std::function<VectorX(Real t, const VectorX& q, const VectorX& qd)>;

// Every intermediate result of the last computation, in the storage the caller owns.
struct ChainDynamicsData {
    ChainPoses poses;
    ChainScrews screws;
    ChainVelocities velocities;
    ChainAccelerations accelerations;
    std::vector<PseudoInertiaMatrix> J_0;  // J0i
    JointActions actions;
    MatrixX M;
    VectorX F;
    VectorX zero;  // q̈ = 0, for F
};

// φ for a motion (q, q̇, q̈): rad, rad/s, rad/s² or m, m/s, m/s²; N m or N.
const VectorX& compute_joint_actions(const Robot& robot, const VectorX& q, const VectorX& qd,
                                     const VectorX& qdd, const InverseDynamicsOptions& options,
                                     ChainDynamicsData& data);
VectorX compute_joint_actions(const Robot& robot, const VectorX& q, const VectorX& qd,
                              const VectorX& qdd, const InverseDynamicsOptions& options = {});

// M(q) (with armature when asked), from the joint values alone.
const MatrixX& compute_mass_matrix(const Robot& robot, const VectorX& q, bool with_armature,
                                   ChainDynamicsData& data);
MatrixX compute_mass_matrix(const Robot& robot, const VectorX& q, bool with_armature = false);

// Σ Ei of the links (J) from the joint values and rates; no rotor energy.
Real compute_kinetic_energy(const Robot& robot, const VectorX& q, const VectorX& qd,
                            ChainDynamicsData& data);
Real compute_kinetic_energy(const Robot& robot, const VectorX& q, const VectorX& qd);

struct JointSpaceDynamics {
    MatrixX M;  // mass matrix (with armature when options.armature)
    VectorX F;  // the course's F: -φ(q, q̇, 0)
};

// M and F into data.M and data.F.
void compute_joint_space_dynamics(const Robot& robot, const VectorX& q, const VectorX& qd,
                                  const InverseDynamicsOptions& options, ChainDynamicsData& data);
JointSpaceDynamics compute_joint_space_dynamics(const Robot& robot, const VectorX& q,
                                                const VectorX& qd,
                                                const InverseDynamicsOptions& options = {});

// The course's F split by its causes, each the -φ of that cause alone at q̈ = 0 (φ is linear in
// the weight and the external action and holds the velocities only in its velocity products):
//   F = weight + velocity_products + external.
// weight: -φ(q, 0, 0) with gravity only (-g, the weight's share; zero when options.gravity is
// off); velocity_products: -φ(q, q̇, 0) without gravity or external action, the centrifugal and
// Coriolis terms the H0i* carry (-c); external: the share of options.external_on_last_link.
struct ForceParts {
    VectorX weight, velocity_products, external;
    VectorX total() const { return weight + velocity_products + external; }
};
ForceParts compute_force_parts(const Robot& robot, const VectorX& q, const VectorX& qd,
                               const InverseDynamicsOptions& options = {});

// q̈ = M⁻¹ (F + φ). Throws std::runtime_error if M is not positive definite. The factorisation
// runs in place on data.M.
VectorX compute_forward_dynamics(const Robot& robot, const VectorX& q, const VectorX& qd,
                                 const VectorX& phi, const InverseDynamicsOptions& options,
                                 ChainDynamicsData& data);
VectorX compute_forward_dynamics(const Robot& robot, const VectorX& q, const VectorX& qd,
                                 const VectorX& phi, const InverseDynamicsOptions& options = {});

}  // namespace robomech
