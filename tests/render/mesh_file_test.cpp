// SPDX-License-Identifier: MIT
// Mesh files through assimp: the course's OBJ meshes, an STL written here (ASCII and binary),
// several meshes merged into one, and each way a file can be bad reported with its path.
#include "render/mesh_file.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {

const std::string kMeshes = std::string(ROBOMECH_SOURCE_DIR) + "/meshes/";

void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// A tetrahedron with corners at the origin and on the three unit axes, as binary STL.
void write_binary_stl(const std::string& path) {
    const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    std::ofstream out(path, std::ios::binary);
    const char header[80] = "robomech test tetrahedron";
    out.write(header, 80);
    const std::uint32_t count = 4;
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& f : faces) {
        const float normal[3] = {0, 0, 0};
        out.write(reinterpret_cast<const char*>(normal), 12);
        for (const int v : f) out.write(reinterpret_cast<const char*>(corners[v]), 12);
        const std::uint16_t attributes = 0;
        out.write(reinterpret_cast<const char*>(&attributes), 2);
    }
}

}  // namespace

TEST_CASE("The course's OBJ meshes load with the README's triangle counts and boxes", "[mesh]") {
    const TriangleMesh base = load_mesh_file(kMeshes + "base_pedestal.obj");
    CHECK(base.triangles.size() == 632);
    const auto [lo, hi] = compute_bounding_box(base);
    CHECK(lo.isApprox(Eigen::Vector3d(-0.4, -0.4, 0.0), 1e-6));
    CHECK(hi.isApprox(Eigen::Vector3d(0.4, 0.4, 0.15), 1e-6));
    // Every index names a vertex.
    for (const auto& t : base.triangles)
        for (const int v : t) REQUIRE((v >= 0 && v < static_cast<int>(base.vertices.size())));

    CHECK(load_mesh_file(kMeshes + "column.obj").triangles.size() == 1036);
    CHECK(load_mesh_file(kMeshes + "flange_gripper.obj").triangles.size() == 240);
}

TEST_CASE("Corners sharing a position and a normal are joined, sharp edges stay split", "[mesh]") {
    // The radial arm is a box bar and an end plate: 24 triangles, 4 corners per flat face.
    const TriangleMesh arm = load_mesh_file(kMeshes + "radial_arm.obj");
    CHECK(arm.triangles.size() == 24);
    CHECK(arm.vertices.size() == 48);  // 2 boxes x 6 faces x 4 corners
}

TEST_CASE("STL files load, ASCII and binary", "[mesh]") {
    const std::string folder = test::make_temporary_folder("mesh-stl");
    const std::string ascii = folder + "/tetra_ascii.stl";
    write_text(ascii,
               "solid tetra\n"
               " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n"
               "   vertex 1 0 0\n  endloop\n endfacet\n"
               " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
               "   vertex 0 0 1\n  endloop\n endfacet\n"
               " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n"
               "   vertex 0 1 0\n  endloop\n endfacet\n"
               " facet normal 0.577 0.577 0.577\n  outer loop\n   vertex 1 0 0\n"
               "   vertex 0 1 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
               "endsolid tetra\n");
    const std::string binary = folder + "/tetra_binary.stl";
    write_binary_stl(binary);
    for (const std::string& path : {ascii, binary}) {
        CAPTURE(path);
        const TriangleMesh mesh = load_mesh_file(path);
        CHECK(mesh.triangles.size() == 4);
        const auto [lo, hi] = compute_bounding_box(mesh);
        CHECK(lo.norm() < 1e-12);
        CHECK(hi.isApprox(Eigen::Vector3d::Ones(), 1e-6));
    }
    std::filesystem::remove_all(folder);
}

TEST_CASE("A file holding several meshes is merged into one", "[mesh]") {
    const std::string folder = test::make_temporary_folder("mesh-multi");
    const std::string path = folder + "/two_parts.obj";
    // Two separate triangles in two objects with two materials-free groups.
    write_text(path,
               "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
               "o second\nv 0 0 2\nv 1 0 2\nv 0 1 2\nf 4 5 6\n");
    const TriangleMesh mesh = load_mesh_file(path);
    CHECK(mesh.triangles.size() == 2);
    const auto [lo, hi] = compute_bounding_box(mesh);
    CHECK(lo.z() == Approx(0.0).margin(1e-12));
    CHECK(hi.z() == Approx(2.0).epsilon(kRoundingTol));
    std::filesystem::remove_all(folder);
}

TEST_CASE("A missing, empty or unreadable mesh file is an InputError naming its path", "[mesh]") {
    const std::string folder = test::make_temporary_folder("mesh-bad");
    const std::string missing = folder + "/missing.obj";
    CHECK_THROWS_MATCHES(load_mesh_file(missing), InputError,
                         Catch::Matchers::Message("mesh file '" + missing + "': no such file"));

    const std::string empty = folder + "/empty.stl";
    write_text(empty, "");
    CHECK_THROWS_MATCHES(load_mesh_file(empty), InputError,
                         Catch::Matchers::Message("mesh file '" + empty + "': the file is empty"));

    const std::string garbage = folder + "/garbage.stl";
    std::string bytes(300, '\0');
    for (std::size_t k = 0; k < bytes.size(); ++k)
        bytes[k] = static_cast<char>((k * 37 + 11) % 256);
    write_text(garbage, bytes);
    try {
        load_mesh_file(garbage);
        FAIL("a garbage file loaded");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Contains("mesh file '" + garbage + "'"));
    }

    const std::string no_triangles = folder + "/points_only.obj";
    write_text(no_triangles, "v 0 0 0\nv 1 0 0\nl 1 2\n");
    try {
        load_mesh_file(no_triangles);
        FAIL("a mesh without triangles loaded");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Contains("mesh file '" + no_triangles + "'"));
    }

    CHECK_THROWS_MATCHES(
        load_mesh_file(folder), InputError,
        Catch::Matchers::Message("mesh file '" + folder + "': not a regular file"));
    std::filesystem::remove_all(folder);
}
