// SPDX-License-Identifier: MIT
// Simbody decorations tessellated: a brick's triangles and bounds, placement and scale, shading
// normals with creases, the representations, colours and greying.
#include "render/decoration_tessellator.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "math/tolerances.hpp"

using namespace robomech;
using namespace robomech::render;

namespace {

Placement at(const SimTK::Transform& X_GD) {
    Placement p;
    p.X_GD = X_GD;
    return p;
}

// A cube of edge 2 centred at the origin, every corner shared by three faces (quads).
SimTK::PolygonalMesh make_welded_cube() {
    SimTK::PolygonalMesh mesh;
    for (int k = 0; k < 8; ++k)
        mesh.addVertex(SimTK::Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        SimTK::Array_<int> face(f, f + 4);
        mesh.addFace(face);
    }
    return mesh;
}

}  // namespace

TEST_CASE("A brick: 12 outward triangles, its bounds placed and scaled", "[tessellator]") {
    DrawList list;
    DecorationTessellator tessellator(list);
    const SimTK::Transform X_GD(SimTK::Rotation(SimTK::Pi / 2, SimTK::ZAxis), SimTK::Vec3(1, 2, 3));
    tessellator.add(SimTK::DecorativeBrick(SimTK::Vec3(0.1, 0.2, 0.3))
                        .setScaleFactors(SimTK::Vec3(2, 1, 1))
                        .setColor(SimTK::Vec3(0.2, 0.4, 0.6)),
                    at(X_GD));
    REQUIRE(list.triangles.size() == 36);
    // Half lengths (0.2, 0.2, 0.3) after scaling, turned 90° about z: x and y swap.
    CHECK(list.fit_bounds.lo.isApprox(Eigen::Vector3d(0.8, 1.8, 2.7), 1e-6));
    CHECK(list.fit_bounds.hi.isApprox(Eigen::Vector3d(1.2, 2.2, 3.3), 1e-6));
    for (std::size_t k = 0; k < list.triangles.size(); k += 3) {
        const Eigen::Vector3f a = list.triangles[k].position, b = list.triangles[k + 1].position,
                              c = list.triangles[k + 2].position;
        const Eigen::Vector3f centre(1, 2, 3);
        // Counter-clockwise seen from outside: the winding's normal points away from the centre,
        // and agrees with the shading normal.
        const Eigen::Vector3f winding = (b - a).cross(c - a);
        CHECK(winding.dot((a + b + c) / 3 - centre) > 0);
        CHECK(winding.normalized().dot(list.triangles[k].normal) == Approx(1.0f).margin(1e-5));
    }
    CHECK(list.triangles[0].colour.isApprox(Eigen::Vector4f(0.2f, 0.4f, 0.6f, 1.0f)));
}

TEST_CASE("Shaded meshes: a welded cube keeps its edges, a sphere is smooth", "[tessellator]") {
    const ShadedMesh cube = make_shaded_mesh(make_welded_cube());
    REQUIRE(cube.positions.size() == 36);
    for (std::size_t k = 0; k < cube.positions.size(); k += 3) {
        const Eigen::Vector3f face = (cube.positions[k + 1] - cube.positions[k])
                                         .cross(cube.positions[k + 2] - cube.positions[k])
                                         .normalized();
        for (int c = 0; c < 3; ++c)
            CHECK(cube.normals[k + c].dot(face) == Approx(1.0f).epsilon(kFloatRoundingTol));
    }
    const ShadedMesh sphere = make_shaded_mesh(SimTK::PolygonalMesh::createSphereMesh(1.0, 2));
    double worst = 1.0;
    for (std::size_t k = 0; k < sphere.positions.size(); ++k)
        worst = std::min(
            worst, static_cast<double>(sphere.normals[k].dot(sphere.positions[k].normalized())));
    CHECK(worst > 0.99);  // the normals are close to radial
}

TEST_CASE("Normals follow non-uniform scaling, representations, greyed colours", "[tessellator]") {
    DrawList list;
    DecorationTessellator tessellator(list);
    // An ellipsoid as a sphere scaled (1, 1, 4): normals tilt towards the flat sides.
    tessellator.add(SimTK::DecorativeSphere(1.0).setScaleFactors(SimTK::Vec3(1, 1, 4)),
                    at(SimTK::Transform()));
    for (const DrawVertex& v : list.triangles) {
        const Eigen::Vector3f p = v.position;
        const Eigen::Vector3f expected =
            Eigen::Vector3f(p.x(), p.y(), p.z() / 16.0f).normalized();  // gradient of x²+y²+z²/16
        CHECK(v.normal.dot(expected) == Approx(1.0f).margin(2e-3));
    }
    DrawList wire;
    DecorationTessellator wireframe(wire);
    wireframe.add(
        SimTK::DecorativeBrick().setRepresentation(SimTK::DecorativeGeometry::DrawWireframe),
        at(SimTK::Transform()));
    CHECK(wire.triangles.empty());
    REQUIRE(wire.lines.size() == 1);
    CHECK(wire.lines.front().vertices.size() == 12 * 3 * 2);
    DrawList hidden;
    DecorationTessellator hide(hidden);
    hide.add(SimTK::DecorativeBrick().setRepresentation(SimTK::DecorativeGeometry::Hide),
             at(SimTK::Transform()));
    CHECK(hidden.triangles.empty());
    CHECK(hidden.fit_bounds.empty());

    const Eigen::Vector3f grey = make_greyed_colour(Eigen::Vector3f(0.9f, 0.1f, 0.1f));
    CHECK(grey.x() == grey.y());
    CHECK(grey.y() == grey.z());
    DrawList pale;
    DecorationTessellator greyed(pale);
    Placement p = at(SimTK::Transform());
    p.greyed = true;
    greyed.add(SimTK::DecorativeBrick().setColor(SimTK::Vec3(0.9, 0.1, 0.1)), p);
    REQUIRE(pale.triangles.empty());  // greyed surfaces are drawn behind coincident coloured ones
    CHECK(pale.greyed_triangles.front().colour.head<3>().isApprox(grey));
}

TEST_CASE("Frames, arrows, lines and labels", "[tessellator]") {
    DrawList list;
    DecorationTessellator tessellator(list);
    tessellator.add(SimTK::DecorativeFrame(0.5), at(SimTK::Transform(SimTK::Vec3(1, 0, 0))));
    // Three arrows reaching 0.5 along x, y and z from (1, 0, 0).
    CHECK(list.fit_bounds.hi.x() == Approx(1.5).epsilon(1e-6));
    CHECK(list.fit_bounds.hi.y() == Approx(0.5).epsilon(1e-3));
    CHECK(list.fit_bounds.hi.z() == Approx(0.5).epsilon(1e-3));
    const std::size_t frame_triangles = list.triangles.size();
    CHECK(frame_triangles > 0);

    tessellator.add(SimTK::DecorativeArrow(SimTK::Vec3(0, 0, 1), SimTK::Vec3(0, 0, 3), 0.5),
                    at(SimTK::Transform()));
    CHECK(list.fit_bounds.hi.z() == Approx(3.0).epsilon(1e-6));
    tessellator.add(
        SimTK::DecorativeLine(SimTK::Vec3(0), SimTK::Vec3(0, -2, 0)).setLineThickness(3),
        at(SimTK::Transform()));
    REQUIRE(list.lines.size() == 1);
    CHECK(list.lines.front().width_px == 3.0f);
    CHECK(list.fit_bounds.lo.y() == Approx(-2.0).epsilon(kRoundingTol));
    Placement floor = at(SimTK::Transform());
    floor.fit = false;
    tessellator.add(SimTK::DecorativeBrick(SimTK::Vec3(10, 10, 0.01)), floor);
    CHECK(list.fit_bounds.lo.y() ==
          Approx(-2.0).epsilon(kRoundingTol));  // the floor does not count for the fit
    CHECK(list.other_bounds.lo.x() == Approx(-10.0).epsilon(kRoundingTol));

    tessellator.add(SimTK::DecorativeText("z3").setScale(2),
                    at(SimTK::Transform(SimTK::Vec3(0, 0, 4))));
    REQUIRE(list.texts.size() == 1);
    CHECK(list.texts.front().text == "z3");
    CHECK(list.texts.front().height_px == Approx(36.0).epsilon(kRoundingTol));
    CHECK(list.texts.front().anchor_in_0.isApprox(Eigen::Vector3d(0, 0, 4)));
}
