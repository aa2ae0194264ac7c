// SPDX-License-Identifier: MIT
// The joint-space mass matrix of the matrix method (course notes Part 5, "Forward Dynamics"):
//   m_ij = trace{L_i Ĵh L_jᵀ},  h = max(i, j),  Ĵh = Σ_(k ≥ h) J_k
// — the links beyond the later of the two joints are what both joints move. Symmetric and
// positive definite for any chain with positive masses; with armature, armature_i is added to m_ii.
// A trace is a number: it is the same in every frame the three matrices are taken in together.
// So each composite is accumulated from the tip down in the frame of its joint's axis (standard
// DH: frame i-1; modified: frame i), one DH step at a time by its elementary matrices; there
// L_j = [[z]× 0; 0 0] (revolute) or [0 z; 0 0] (prismatic), so the column's action
// Φ_j = skew{L_j Ĵj} and m_jj read off Ĵj's entries. Φ_j is then taken to frame 0 once, and
// m_ij = Φ_j • L0i (i < j) is six products. Each entry once, symmetric by construction, no
// pseudo-inertia ever taken to frame 0: the composite-rigid-body algorithm in the course's
// notation.
#pragma once

#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/action_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/real.hpp"
#include "model/robot.hpp"
#include "velocity/screw.hpp"

namespace robomech {

// Ĵh = Σ_(k ≥ h) J0k for h = 1..n (index 0 unused, index n + 1 zero): the pseudo-inertia of
// links h..n together, in frame 0 — what lesson 6 prints beside M. A type of its own, so that the
// pseudo-inertias of the single links (the J0i the other functions take) cannot be passed where
// the composites are meant.
struct CompositePseudoInertias {
    std::vector<PseudoInertiaMatrix> J_hat;
};
CompositePseudoInertias compute_composite_pseudo_inertias(
    const std::vector<PseudoInertiaMatrix>& J_0);

// M(q), n x n: kg m² (revolute-revolute), kg m (mixed), kg (prismatic-prismatic), from the
// chain's frames and DH values (compute_forward_kinematics), its screws L0i (compute_screws)
// and the robot's links. The one mass-matrix loop of the library.
// Tests: tests/dynamics/mass_matrix_test.cpp.
MatrixX compute_mass_matrix(const Robot& robot, const ChainPoses& poses, const ChainScrews& screws,
                            bool with_armature = false);
// The same into M (resized to n x n; no allocation once it has that size).
void compute_mass_matrix(const Robot& robot, const ChainPoses& poses, const ChainScrews& screws,
                         bool with_armature, MatrixX& M);

}  // namespace robomech
