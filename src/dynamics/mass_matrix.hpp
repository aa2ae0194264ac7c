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

#include "math/pseudo_inertia_matrix.hpp"
#include "model/robot.hpp"
#include "velocity/screw.hpp"

namespace robomech {

// Ĵh = Σ_(k ≥ h) J0k for h = 1..n (index 0 unused, index n + 1 zero): the pseudo-inertia of
// links h..n together, in frame 0. A type of its own, so that the pseudo-inertias of the single
// links (the J0i the other functions take) cannot be passed where the composites are meant.
struct CompositePseudoInertias {
    std::vector<PseudoInertiaMatrix> J_hat;
};
// The second form reuses `composites`' storage.
CompositePseudoInertias compute_composite_pseudo_inertias(
    const std::vector<PseudoInertiaMatrix>& J_0);
void compute_composite_pseudo_inertias(const std::vector<PseudoInertiaMatrix>& J_0,
                                       CompositePseudoInertias& composites);

// M(q), n x n: kg m² (revolute-revolute), kg m (mixed), kg (prismatic-prismatic), from the
// chain's screws and the composite pseudo-inertias. The one mass-matrix loop of the library.
// Tests: tests/dynamics/mass_matrix_test.cpp.
Eigen::MatrixXd compute_mass_matrix(const Robot& robot, const ChainScrews& screws,
                                    const CompositePseudoInertias& composites,
                                    bool with_armature = false);
// The same into M (resized to n x n; no allocation once it has that size).
void compute_mass_matrix(const Robot& robot, const ChainScrews& screws,
                         const CompositePseudoInertias& composites, bool with_armature,
                         Eigen::MatrixXd& M);

}  // namespace robomech
