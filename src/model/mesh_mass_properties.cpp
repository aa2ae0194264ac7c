// SPDX-License-Identifier: MIT
#include "model/mesh_mass_properties.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "math/input_error.hpp"

namespace robomech {

MeshMassProperties compute_mesh_mass_properties(const std::vector<Eigen::Vector3d>& vertices,
                                                const std::vector<std::array<int, 3>>& triangles,
                                                double density) {
    if (!(std::isfinite(density) && density > 0.0))
        throw InputError("mesh mass properties: the density must be a number > 0 kg/m³, got " +
                         std::to_string(density));
    // Sums about the mesh's own origin; a mesh far from it loses a few digits to cancellation,
    // so every vertex is taken relative to the first one (the result does not depend on it).
    const Eigen::Vector3d origin = vertices.empty() ? Eigen::Vector3d::Zero() : vertices.front();
    double six_volume = 0.0;                                 // Σ det
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // Σ det · s   (= 24 ∫ p dV)
    Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();  // Σ det (Σ v vᵀ + s sᵀ) (= 120 S)
    const int count = static_cast<int>(vertices.size());
    for (const std::array<int, 3>& t : triangles) {
        for (const int index : t)
            if (index < 0 || index >= count)
                throw InputError("mesh mass properties: vertex index " + std::to_string(index) +
                                 " outside 0.." + std::to_string(count - 1));
        const Eigen::Vector3d a = vertices[t[0]] - origin, b = vertices[t[1]] - origin,
                              c = vertices[t[2]] - origin;
        const double det = a.dot(b.cross(c));
        const Eigen::Vector3d s = a + b + c;
        six_volume += det;
        first_moment += det * s;
        second_moment +=
            det * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    MeshMassProperties out;
    out.volume = six_volume / 6.0;
    if (!(out.volume > 0.0))
        throw InputError(
            "mesh mass properties: the mesh encloses no positive volume (is it "
            "closed, with its triangles counter-clockwise seen from outside?)");
    out.mass = density * out.volume;
    const Eigen::Vector3d com_from_origin = first_moment / (24.0 * out.volume);
    const Eigen::Matrix3d S = density * second_moment / 120.0;  // ∫ ρ p pᵀ dV about `origin`
    const Eigen::Matrix3d about_origin = S.trace() * Eigen::Matrix3d::Identity() - S;
    out.inertia_about_com =
        about_origin - out.mass * (com_from_origin.squaredNorm() * Eigen::Matrix3d::Identity() -
                                   com_from_origin * com_from_origin.transpose());
    out.com = origin + com_from_origin;
    return out;
}

}  // namespace robomech
