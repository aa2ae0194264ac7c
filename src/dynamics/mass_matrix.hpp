// SPDX-License-Identifier: MIT
// The joint-space mass matrix of the matrix method (course notes Part 5, "Forward Dynamics"):
//   m_ij = trace{L0i Ĵh L0jᵀ},  h = max(i, j),  Ĵh = Σ_(k ≥ h) J0k
// — the links beyond the later of the two joints are what both joints move. Symmetric and
// positive definite for any chain with positive masses; with armature, armature_i is added to m_ii.
// The trace is evaluated as the course's inverse dynamics would give it for q̈ = e_j (no velocity,
// no gravity): H0k = L0j for k ≥ j, Φ*i = -skew{L0j Ĵh}, so for i ≤ j
//   m_ij = trace{L0i Ĵj L0jᵀ} = skew{L0j Ĵj} • L0i
// — one action matrix per column, then one pseudo-scalar product (6 products) per entry.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "math/motion_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "model/robot.hpp"
#include "velocity/screw.hpp"

namespace robomech {

// Ĵh = Σ_(k ≥ h) J0k for h = 1..n (index 0 unused): the pseudo-inertia of links h..n together.
std::vector<Eigen::Matrix4d> compute_composite_pseudo_inertias(const std::vector<Eigen::Matrix4d>& J_in_0);

// M(q), n x n: kg m² (revolute-revolute), kg m (mixed), kg (prismatic-prismatic).
Eigen::MatrixXd compute_mass_matrix(const Robot& robot, const ChainScrews& screws,
                                    const std::vector<Eigen::Matrix4d>& J_in_0,
                                    bool with_armature = false);

// M(q) from the joint values alone (rad or m, size n): frames, screws, pseudo-inertias and the
// matrix in one pass on structured matrices, in this thread's workspace.
Eigen::MatrixXd compute_mass_matrix(const Robot& robot, const Eigen::VectorXd& q,
                                    bool with_armature = false);

// The recursion's form: M (n x n, already sized) from the structured L_0 and J_0 (indices
// 1..n); J_hat (n + 2 entries) receives the composite pseudo-inertias. No armature.
void compute_mass_matrix(const std::vector<MotionMatrix>& L_0,
                         const std::vector<PseudoInertiaMatrix>& J_0,
                         std::vector<PseudoInertiaMatrix>& J_hat, Eigen::MatrixXd& M);

}  // namespace robomech
