// SPDX-License-Identifier: MIT
// The mass properties of a solid bounded by a closed triangle mesh, of uniform density, by the
// divergence theorem: the solid is the signed sum of the tetrahedra (0, a, b, c) over its
// triangles (a, b, c counter-clockwise seen from outside), each with
//   V = det[a b c] / 6,   ∫ p dV = V (a + b + c) / 4,
//   ∫ p pᵀ dV = det[a b c] / 120 · (a aᵀ + b bᵀ + c cᵀ + s sᵀ),  s = a + b + c,
// and the inertia about the centre of mass I = ρ (tr(S) 1 - S) - m (|c|² 1 - c cᵀ) with S = ∫ p pᵀ.
// Behind lesson 7's --mass-from-meshes (render/mass_from_meshes.hpp); Eigen only. Tested in
// tests/model/mesh_mass_properties_test.cpp on a box and a finely tessellated cylinder.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace robomech {

struct MeshMassProperties {
    double volume = 0.0;                                          // m³
    double mass = 0.0;                                            // kg
    Eigen::Vector3d com = Eigen::Vector3d::Zero();                // m, in the mesh's frame
    Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();  // kg m², the mesh's axes
};

// `vertices` in m, `triangles` as vertex indices, outward (counter-clockwise seen from outside),
// the surface closed (not checked: an open surface gives a wrong volume). Throws InputError for a
// density that is not a finite number > 0, an index outside the vertices, or a volume that is not
// positive (the triangles turned inside out, or no surface at all).
MeshMassProperties compute_mesh_mass_properties(const std::vector<Eigen::Vector3d>& vertices,
                                                const std::vector<std::array<int, 3>>& triangles,
                                                double density);

}  // namespace robomech
