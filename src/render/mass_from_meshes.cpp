// SPDX-License-Identifier: MIT
#include "render/mass_from_meshes.hpp"

#include <cmath>
#include <string>

#include "math/input_error.hpp"
#include "model/mesh_mass_properties.hpp"
#include "render/mesh_file.hpp"

namespace robomech {

Robot with_mass_from_meshes(const Robot& robot, double density) {
    if (!(std::isfinite(density) && density > 0.0))
        throw InputError("--mass-from-meshes: the density must be a number > 0 kg/m³, got " +
                         std::to_string(density));
    Robot out = robot;
    for (Link& link : out.links) {
        if (link.visuals.empty()) continue;
        double mass = 0.0;
        Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
        std::vector<MeshMassProperties> parts;
        for (const VisualMesh& visual : link.visuals) {
            TriangleMesh mesh = load_visual_mesh(visual);
            const Eigen::Matrix3d R = visual.placement_in_link.topLeftCorner<3, 3>();
            const Eigen::Vector3d p = visual.placement_in_link.topRightCorner<3, 1>();
            for (Eigen::Vector3d& v : mesh.vertices) v = R * visual.scale.cwiseProduct(v) + p;
            try {
                parts.push_back(
                    compute_mesh_mass_properties(mesh.vertices, mesh.triangles, density));
            } catch (const InputError& e) {
                throw InputError("--mass-from-meshes: " +
                                 (visual.declared_at.empty() ? "" : visual.declared_at + ": ") +
                                 "mesh file '" + visual.file + "': " + e.what());
            }
            mass += parts.back().mass;
            first_moment += parts.back().mass * parts.back().com;
        }
        LinkInertia inertia;
        inertia.mass = mass;
        inertia.com_in_link = first_moment / mass;
        for (const MeshMassProperties& part : parts) {
            const Eigen::Vector3d d = part.com - inertia.com_in_link;
            inertia.inertia_about_com +=
                part.inertia_about_com +
                part.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
        }
        link.inertia = inertia;
    }
    return out;
}

}  // namespace robomech
