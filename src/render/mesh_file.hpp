// SPDX-License-Identifier: MIT
// Mesh files: any format assimp reads (OBJ, STL, PLY, glTF, ...) as one triangle mesh. A file
// holding several meshes (OBJ groups, scene nodes) is merged into one, each part placed by its
// node transforms; polygons are triangulated; points and lines are dropped. Corners that share a
// position and a normal in the file share a vertex here, so a smooth surface stays connected and
// a sharp edge stays split (the renderer's shading follows that). Units are the file's (metres
// for robomech's meshes). Tested in tests/render/mesh_file_test.cpp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/robot.hpp"

namespace robomech {

// The largest mesh file read, and the largest file it may refer to (materials, buffers,
// textures): a robot's meshes are a few megabytes; anything larger is not one.
constexpr std::uintmax_t kMaxMeshFileBytes = 64u * 1024u * 1024u;

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;      // in the file's frame and units
    std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// Throws InputError naming the path when the file is missing, empty, unreadable or holds no
// triangle ("mesh file '/.../arm.obj': ...").
TriangleMesh load_mesh_file(const std::string& path);

// A robot's visual mesh, its file loaded: the InputError for a file that holds no mesh also names
// where the robot file declares it (VisualMesh::declared_at), so the student knows which line
// to fix.
TriangleMesh load_visual_mesh(const VisualMesh& visual);

// The axis-aligned bounding box of the vertices: (min, max), m. Zero for an empty mesh.
std::pair<Eigen::Vector3d, Eigen::Vector3d> compute_bounding_box(const TriangleMesh& mesh);

}  // namespace robomech
