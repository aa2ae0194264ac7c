// SPDX-License-Identifier: MIT
// Mass properties of closed meshes by the divergence theorem, against the closed forms: a box
// (exact), a finely tessellated cylinder (to the tessellation's error), moved and turned, and
// the meshes refused.
#include "model/mesh_mass_properties.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
};

// A box of sides (x, y, z) centred on the origin, 12 outward triangles.
TriangleMesh make_box(const Eigen::Vector3d& sides) {
    TriangleMesh box;
    for (int k = 0; k < 8; ++k)
        box.vertices.emplace_back((k & 1 ? 0.5 : -0.5) * sides.x(),
                                  (k & 2 ? 0.5 : -0.5) * sides.y(),
                                  (k & 4 ? 0.5 : -0.5) * sides.z());
    // Each face as a quad, counter-clockwise seen from outside.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        box.triangles.push_back({f[0], f[1], f[2]});
        box.triangles.push_back({f[0], f[2], f[3]});
    }
    return box;
}

// A cylinder of radius r and height h about z, from z = 0, with `segments` sides.
TriangleMesh make_cylinder(double r, double h, int segments) {
    TriangleMesh cylinder;
    for (int k = 0; k < segments; ++k) {
        const double angle = 2 * kPi * k / segments;
        cylinder.vertices.emplace_back(r * std::cos(angle), r * std::sin(angle), 0.0);
        cylinder.vertices.emplace_back(r * std::cos(angle), r * std::sin(angle), h);
    }
    const int bottom = static_cast<int>(cylinder.vertices.size());
    cylinder.vertices.emplace_back(0, 0, 0);
    cylinder.vertices.emplace_back(0, 0, h);
    for (int k = 0; k < segments; ++k) {
        const int a = 2 * k, b = 2 * ((k + 1) % segments);
        cylinder.triangles.push_back({a, b, b + 1});  // side
        cylinder.triangles.push_back({a, b + 1, a + 1});
        cylinder.triangles.push_back({bottom, b, a});              // bottom, seen from below
        cylinder.triangles.push_back({bottom + 1, a + 1, b + 1});  // top
    }
    return cylinder;
}

TriangleMesh moved(TriangleMesh mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    for (Eigen::Vector3d& v : mesh.vertices) v = R * v + p;
    return mesh;
}

}  // namespace

TEST_CASE("A box: volume, centre and inertia as the closed forms, moved and turned",
          "[mesh_mass]") {
    const Eigen::Vector3d sides(0.3, 0.5, 1.9);
    const double density = 2700.0;  // aluminium, kg/m³
    const double m = density * sides.prod();
    const Eigen::Matrix3d I_box = m / 12.0 *
                                  Eigen::Vector3d(sides.y() * sides.y() + sides.z() * sides.z(),
                                                  sides.x() * sides.x() + sides.z() * sides.z(),
                                                  sides.x() * sides.x() + sides.y() * sides.y())
                                      .asDiagonal();
    test::RandomStates random(771);
    for (int k = 0; k < 5; ++k) {
        const Eigen::Matrix3d R = k == 0 ? Eigen::Matrix3d::Identity() : random.rotation();
        const Eigen::Vector3d p =
            k == 0 ? Eigen::Vector3d::Zero() : random.uniform_vector(3, -2, 2);
        const TriangleMesh box = moved(make_box(sides), R, p);
        const MeshMassProperties props =
            compute_mesh_mass_properties(box.vertices, box.triangles, density);
        CAPTURE(k, R, p);
        CHECK(props.volume == Approx(sides.prod()).epsilon(1e-13));
        CHECK(props.mass == Approx(m).epsilon(1e-13));
        CHECK((props.com - p).norm() <= 1e-13);
        CHECK((props.inertia_about_com - R * I_box * R.transpose()).cwiseAbs().maxCoeff() <=
              1e-12 * I_box.maxCoeff());
    }
}

TEST_CASE("A finely tessellated cylinder: the cylinder's formulas to the tessellation's error",
          "[mesh_mass]") {
    const double r = 0.08, h = 1.9, density = 7850.0;  // a steel column
    const int segments = 720;
    const TriangleMesh cylinder = make_cylinder(r, h, segments);
    const MeshMassProperties props =
        compute_mesh_mass_properties(cylinder.vertices, cylinder.triangles, density);
    // The inscribed 720-gon's area falls short of the circle's by (2π/N)²/6 ≈ 1.3e-5, relative.
    const double shortfall = std::pow(2 * kPi / segments, 2) / 6.0;
    const double m = density * kPi * r * r * h;
    CHECK(props.volume == Approx(kPi * r * r * h).epsilon(1.2 * shortfall));
    CHECK(props.volume < kPi * r * r * h);
    CHECK(props.mass == Approx(m).epsilon(1.2 * shortfall));
    CHECK((props.com - Eigen::Vector3d(0, 0, h / 2)).norm() <= 1e-13);
    const double Izz = m * r * r / 2, Ixx = m * (3 * r * r + h * h) / 12;
    CHECK(props.inertia_about_com(2, 2) == Approx(Izz).epsilon(2.5 * shortfall));
    CHECK(props.inertia_about_com(0, 0) == Approx(Ixx).epsilon(2.5 * shortfall));
    CHECK(props.inertia_about_com(1, 1) == Approx(Ixx).epsilon(2.5 * shortfall));
    CHECK(std::abs(props.inertia_about_com(0, 1)) <= 1e-12 * Ixx);
    CHECK(std::abs(props.inertia_about_com(0, 2)) <= 1e-12 * Ixx);
    // A coarse one is measurably off: the test sees the tessellation.
    const TriangleMesh coarse = make_cylinder(r, h, 12);
    CHECK(compute_mesh_mass_properties(coarse.vertices, coarse.triangles, density).volume <
          0.96 * kPi * r * r * h);
}

TEST_CASE("Open or inside-out meshes, bad indices and densities are refused", "[mesh_mass]") {
    TriangleMesh box = make_box(Eigen::Vector3d(1, 1, 1));
    CHECK_THROWS_AS(compute_mesh_mass_properties(box.vertices, box.triangles, 0.0), InputError);
    CHECK_THROWS_AS(compute_mesh_mass_properties(box.vertices, box.triangles, NAN), InputError);
    TriangleMesh inside_out = box;
    for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
    CHECK_THROWS_AS(compute_mesh_mass_properties(inside_out.vertices, inside_out.triangles, 1.0),
                    InputError);
    TriangleMesh bad_index = box;
    bad_index.triangles.back()[2] = 8;
    CHECK_THROWS_AS(compute_mesh_mass_properties(bad_index.vertices, bad_index.triangles, 1.0),
                    InputError);
    CHECK_THROWS_AS(compute_mesh_mass_properties({}, {}, 1.0), InputError);
}
