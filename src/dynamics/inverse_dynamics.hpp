// SPDX-License-Identifier: MIT
// Inverse dynamics with action matrices (course notes Part 5, "Inverse Dynamics"). Each link's
// dynamic equilibrium -Φ*i + Φ*i+1 + Φi = 0 gives, from the last link down (Φ*n+1 = 0),
//   Φ*i = -skew{H0i J0i} + skew{Hg J0i} + Φ*i+1 + Φ̃i
// (inertia, weight, the link beyond, external actions), and the joint action is the
// pseudo-scalar product φi = -Φ*i • L0i: a torque (N m) for a revolute joint, a force (N) for a
// prismatic one. Hg = [0 g; 0 0] is gravity's acceleration matrix. All matrices in frame 0.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/action_matrix.hpp"
#include "math/motion_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "model/robot.hpp"
#include "velocity/screw.hpp"

namespace robomech {

// Hg = [0 0 0 gx; 0 0 0 gy; 0 0 0 gz; 0 0 0 0], g in frame 0 (m/s²).
Eigen::Matrix4d make_gravity_acceleration_matrix(const Eigen::Vector3d& gravity_in_0);

// The action matrix of a force F applied at point P with a moment C (N, m, N m; frame 0):
// Φ = [[C]× F; -Fᵀ 0] with the moment about the origin C + P × F.
Eigen::Matrix4d make_action_matrix(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                                   const Eigen::Vector3d& point);

// The action matrix of a wrench the environment applies on the tool (a contact, a push): the
// force F (N) at the TCP, P = the origin of M0t(q), and the moment C (N m), both in frame 0.
// In the joints it costs φ_F = -J_tᵀ [C; F] (J_t the tool Jacobian, angular rows first).
Eigen::Matrix4d make_tcp_action_matrix(const Robot& robot, const Eigen::VectorXd& q,
                                       const Eigen::Vector3d& force, const Eigen::Vector3d& moment);

struct InverseDynamicsOptions {
    bool gravity = true;
    bool armature = false;  // add armature_i · q̈_i (the motors' reflected rotor inertia)
    // An external action on the last link, as an action matrix in frame 0 (e.g. a wrench at the
    // TCP from make_action_matrix). Zero by default.
    Eigen::Matrix4d external_on_last_link = Eigen::Matrix4d::Zero();
};

struct JointActions {
    Eigen::VectorXd phi;                  // φ1..φn (N m or N)
    std::vector<Eigen::Matrix4d> Phi_star;  // Φ*i for i = 1..n (index 0 unused)
};

// H_in_0[i] = H0i, the acceleration matrix of link i in frame 0 (i = 0..n, H00 = 0), from the
// acceleration analysis; J_in_0 from compute_pseudo_inertias_in_0; qdd is used only for the
// armature term.
JointActions compute_inverse_dynamics(const Robot& robot, const ChainScrews& screws,
                                      const std::vector<Eigen::Matrix4d>& J_in_0,
                                      const std::vector<Eigen::Matrix4d>& H_in_0,
                                      const Eigen::VectorXd& qdd,
                                      const InverseDynamicsOptions& options = {});

// One step of the backward recursion on structured matrices: gravity's term joins the inertia's,
// skew{Hg J} - skew{H J} = -skew{(H - Hg) J}, so
//   Φ*i = Φ*i+1 - skew{(H0i - Hg) J0i}     (g in frame 0, m/s²; zero without gravity)
ActionMatrix make_action_step(const ActionMatrix& Phi_star_next, const AccelerationMatrix& H_0_i,
                              const Eigen::Vector3d& g, const PseudoInertiaMatrix& J_0_i);

// The recursion's form, from the structured L_0, J_0, H_0 (indices 1..n) into phi (size n),
// without armature (add armature_i q̈_i for it).
void compute_joint_actions(const std::vector<MotionMatrix>& L_0,
                           const std::vector<PseudoInertiaMatrix>& J_0,
                           const std::vector<AccelerationMatrix>& H_0, const Eigen::Vector3d& g,
                           const ActionMatrix& external_on_last_link, Eigen::VectorXd& phi);

}  // namespace robomech
