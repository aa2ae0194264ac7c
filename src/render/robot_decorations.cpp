// SPDX-License-Identifier: MIT
#include "render/robot_decorations.hpp"

#include <algorithm>
#include <cmath>

#include "simbody/conversions.hpp"
#include "simbody/twin_internals.hpp"

namespace robomech::render {

namespace {

using bridge::to_simtk;

// Colours for links drawn as sticks, in chain order.
const SimTK::Vec3 kStickColours[] = {{0.85, 0.45, 0.10}, {0.20, 0.45, 0.80}, {0.20, 0.65, 0.35},
                                     {0.80, 0.20, 0.25}, {0.55, 0.35, 0.75}, {0.95, 0.75, 0.15}};

// Link 0 (the base) is grey.
SimTK::Vec3 stick_colour(int link) {
    return link == 0 ? SimTK::Vec3(0.30, 0.30, 0.32) : kStickColours[(link - 1) % 6];
}

// A cylinder of radius r from a to b (Simbody's cylinder lies along its y axis).
SimTK::DecorativeGeometry make_rod(const SimTK::Vec3& a, const SimTK::Vec3& b, double r,
                                   const SimTK::Vec3& colour) {
    const SimTK::Vec3 d = b - a;
    const double length = d.norm();
    const SimTK::Rotation R(SimTK::UnitVec3(d), SimTK::YAxis);
    return SimTK::DecorativeCylinder(r, 0.5 * length)
        .setTransform(SimTK::Transform(R, 0.5 * (a + b)))
        .setColor(colour);
}

}  // namespace

SimTK::PolygonalMesh to_polygonal_mesh(const TriangleMesh& mesh) {
    SimTK::PolygonalMesh out;
    for (const Eigen::Vector3d& p : mesh.vertices) out.addVertex(to_simtk(p));
    SimTK::Array_<int> face(3);
    for (const auto& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) face[k] = t[k];
        out.addFace(face);
    }
    return out;
}

std::map<const void*, ShadedMesh> add_visual_meshes(SimbodyTwin& twin, const Robot& robot) {
    std::map<std::string, SimTK::PolygonalMesh> loaded;
    std::map<const void*, ShadedMesh> shaded;
    std::vector<bridge::BodyDecoration> decorations;
    const auto add = [&](int body, const VisualMesh& visual) {
        auto found = loaded.find(visual.file);
        if (found == loaded.end()) {
            found = loaded.emplace(visual.file, to_polygonal_mesh(load_visual_mesh(visual))).first;
            shaded.emplace(&found->second.getImpl(), make_shaded_mesh(found->second));
        }
        SimTK::DecorativeMesh mesh(found->second);
        mesh.setScaleFactors(to_simtk(visual.scale));
        mesh.setColor(to_simtk(Eigen::Vector3d(visual.colour.head<3>())));
        mesh.setOpacity(visual.colour[3]);
        decorations.push_back({body, bridge::to_simtk_transform(visual.placement_in_link), mesh});
    };
    for (const VisualMesh& visual : robot.base_visuals) add(0, visual);
    for (int i = 1; i <= robot.dof(); ++i)
        for (const VisualMesh& visual : robot.links[i - 1].visuals) add(i, visual);
    // Even with no mesh: this also turns Simbody's default geometry (frames, spheres) off.
    bridge::TwinAccess::add_body_decorations(twin, decorations);
    return shaded;
}

std::vector<SimTK::DecorativeGeometry> make_link_sticks(const Robot& robot, const SimbodyTwin& twin,
                                                        const SimTK::State& state, double radius) {
    std::vector<SimTK::DecorativeGeometry> out;
    const auto X_G = [&](int body) {
        return bridge::TwinAccess::body(twin, body).getBodyTransform(state);
    };
    bool any_stick = false;
    const int n = robot.dof();
    for (int i = 1; i <= n; ++i) {
        if (!robot.links[i - 1].visuals.empty()) continue;
        any_stick = true;
        const SimTK::Transform before = X_G(i - 1), after = X_G(i);
        const double a = robot.joints[i - 1].dh.a;
        const bool standard = robot.convention == DhConvention::Standard;
        const bool revolute = robot.joints[i - 1].dh.type == JointType::Revolute;
        const SimTK::Vec3 corner =
            standard ? after.p() - a * after.x().asVec3() : before.p() + a * before.x().asVec3();
        // Standard: both segments are fixed in link i. Modified: O(i-1) -> P is fixed in link
        // i-1, and so is P -> O(i) along a revolute axis; along a prismatic one it slides with i.
        const SimTK::Vec3 first = standard ? stick_colour(i) : stick_colour(i - 1);
        const SimTK::Vec3 second = standard || !revolute ? stick_colour(i) : stick_colour(i - 1);
        if ((corner - before.p()).norm() > 1e-9)
            out.push_back(make_rod(before.p(), corner, radius, first));
        if ((after.p() - corner).norm() > 1e-9)
            out.push_back(make_rod(corner, after.p(), radius, second));
        // The joint: standard DH moves joint i about/along z(i-1) at O(i-1), modified about z(i).
        const SimTK::Transform& joint_frame = standard ? before : after;
        const SimTK::Vec3 axis = joint_frame.z().asVec3();
        const SimTK::Vec3 grey(0.35, 0.35, 0.38);
        if (revolute) {
            out.push_back(make_rod(joint_frame.p() - 2.5 * radius * axis,
                                   joint_frame.p() + 2.5 * radius * axis, 1.8 * radius, grey));
        } else {
            out.push_back(
                SimTK::DecorativeBrick(SimTK::Vec3(1.6 * radius, 1.6 * radius, 2.5 * radius))
                    .setTransform(joint_frame)
                    .setColor(grey));
        }
    }
    // The tool: from O(n) to the tool frame's origin, thinner, in the last link's colour.
    if (n > 0 && robot.links[n - 1].visuals.empty()) {
        const SimTK::Transform X_GT = X_G(n) * bridge::TwinAccess::X_BT(twin);
        if ((X_GT.p() - X_G(n).p()).norm() > 1e-9)
            out.push_back(make_rod(X_G(n).p(), X_GT.p(), 0.6 * radius, stick_colour(n)));
    }
    if (any_stick && robot.base_visuals.empty())
        out.push_back(
            SimTK::DecorativeCylinder(5 * radius, radius)
                .setTransform(SimTK::Transform(SimTK::Rotation(SimTK::Pi / 2, SimTK::XAxis),
                                               SimTK::Vec3(0, 0, -radius)))
                .setColor(SimTK::Vec3(0.30, 0.30, 0.32)));
    return out;
}

SimTK::DecorativeFrame make_frame_triad(int body, const SimTK::Transform& X_BD, double L) {
    return SimTK::DecorativeFrame(L).setBodyId(body).setTransform(X_BD);
}

SimTK::DecorativeText make_axis_label(int body, const SimTK::Transform& X_BD, double L, int axis,
                                      const std::string& text) {
    const SimTK::Vec3 colours[3] = {{0.70, 0.05, 0.05}, {0.05, 0.45, 0.08}, {0.05, 0.15, 0.75}};
    SimTK::Vec3 tip(0);
    tip[axis] = 1.22 * L;
    return SimTK::DecorativeText(text)
        .setBodyId(body)
        .setTransform(X_BD * SimTK::Transform(tip))
        .setColor(colours[axis]);
}

std::vector<SimTK::DecorativeGeometry> make_floor_grid(const Bounds& scene) {
    std::vector<SimTK::DecorativeGeometry> out;
    if (scene.empty()) return out;
    const Eigen::Vector3d size = scene.hi - scene.lo;
    const double extent = std::max({size.x(), size.y(), 0.5});
    // A spacing of 1, 2 or 5 times a power of ten giving about 10 cells across.
    const double raw = extent / 10.0, decade = std::pow(10.0, std::floor(std::log10(raw)));
    const double spacing = raw / decade < 2 ? decade : raw / decade < 5 ? 2 * decade : 5 * decade;
    const double margin = 0.25 * extent;
    const double x0 = std::floor((scene.lo.x() - margin) / spacing) * spacing;
    const double x1 = std::ceil((scene.hi.x() + margin) / spacing) * spacing;
    const double y0 = std::floor((scene.lo.y() - margin) / spacing) * spacing;
    const double y1 = std::ceil((scene.hi.y() + margin) / spacing) * spacing;
    constexpr double kSlab = 0.01;  // m thick, its top 2 mm below the grid
    out.push_back(SimTK::DecorativeBrick(SimTK::Vec3(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * kSlab))
                      .setTransform(SimTK::Transform(
                          SimTK::Vec3(0.5 * (x0 + x1), 0.5 * (y0 + y1), -0.002 - 0.5 * kSlab)))
                      .setColor(SimTK::Vec3(0.90, 0.90, 0.89)));
    const SimTK::Vec3 grid(0.66, 0.66, 0.68);
    for (double x = x0; x <= x1 + 1e-9; x += spacing)
        out.push_back(
            SimTK::DecorativeLine(SimTK::Vec3(x, y0, 0), SimTK::Vec3(x, y1, 0)).setColor(grid));
    for (double y = y0; y <= y1 + 1e-9; y += spacing)
        out.push_back(
            SimTK::DecorativeLine(SimTK::Vec3(x0, y, 0), SimTK::Vec3(x1, y, 0)).setColor(grid));
    return out;
}

}  // namespace robomech::render
