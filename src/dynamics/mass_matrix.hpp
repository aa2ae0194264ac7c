// SPDX-License-Identifier: MIT
// The joint-space mass matrix of the matrix method (course notes Part 5, "Forward Dynamics"):
//   m_ij = trace{L0i Ĵh L0jᵀ},  h = max(i, j),  Ĵh = Σ_(k ≥ h) J0k
// — the links beyond the later of the two joints are what both joints move. Symmetric and
// positive definite for any chain with positive masses; with armature, armature_i is added to m_ii.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/robot.hpp"
#include "velocity/screw.hpp"

namespace robomech {

// Ĵh = Σ_(k ≥ h) J0k for h = 1..n (index 0 unused): the pseudo-inertia of links h..n together.
std::vector<Eigen::Matrix4d> compute_composite_pseudo_inertias(const std::vector<Eigen::Matrix4d>& J_in_0);

// M(q), n x n: kg m² (revolute-revolute), kg m (mixed), kg (prismatic-prismatic).
Eigen::MatrixXd compute_mass_matrix(const Robot& robot, const ChainScrews& screws,
                                    const std::vector<Eigen::Matrix4d>& J_in_0,
                                    bool with_armature = false);

}  // namespace robomech
