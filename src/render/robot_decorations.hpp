// SPDX-License-Identifier: MIT
// Internal to the renderer: the robot as Simbody decorations. Its visual meshes (robot file:
// mesh, placement, scale, colour) are loaded with assimp and fixed on the twin's bodies as
// DecorativeMesh; links without a mesh are drawn as sticks along their DH frames, and the
// frames, labels, arrows, polylines and floor of a Scene become decorations too. Includes
// Simbody: only for files compiled with -UNDEBUG. Tested in
// tests/render/robot_decorations_test.cpp.
#pragma once

#include <Simbody.h>

#include <map>
#include <vector>

#include "model/robot.hpp"
#include "render/decoration_tessellator.hpp"
#include "render/mesh_file.hpp"
#include "simbody/simbody_twin.hpp"

namespace robomech::render {

SimTK::PolygonalMesh to_polygonal_mesh(const TriangleMesh& mesh);

// Loads every visual mesh of the robot (each file once) and fixes it on the twin's body: the
// base's on Ground, link i's on body i. Returns the shaded meshes keyed by &mesh.getImpl(), for
// DecorationTessellator's cache. Throws InputError naming the mesh file that cannot be read.
std::map<const void*, ShadedMesh> add_visual_meshes(SimbodyTwin& twin, const Robot& robot);

// Ground-fixed sticks for the links without visual meshes, from the twin's body poses in
// `state`: the DH path O(i-1) -> P -> O(i) (standard: P = O(i) - a x(i); modified:
// P = O(i-1) + a x(i-1)), a cylinder on each revolute joint's axis and a box on each prismatic
// one's, a thinner stick from O(n) to the tool frame's origin. `radius` is the sticks' radius
// (m). Empty when every link has a mesh.
std::vector<SimTK::DecorativeGeometry> make_link_sticks(const Robot& robot, const SimbodyTwin& twin,
                                                        const SimTK::State& state, double radius);

// A triad of axis length L on `body`, placed in it by X_BD (the tool frame: X_BT on body n).
SimTK::DecorativeFrame make_frame_triad(int body, const SimTK::Transform& X_BD, double L);

// The label of axis `axis` (0 x, 1 y, 2 z) of a triad of length L: `text` at 1.22 L along the
// axis, in the axis' colour.
SimTK::DecorativeText make_axis_label(int body, const SimTK::Transform& X_BD, double L, int axis,
                                      const std::string& text);

// A floor under the bounds (x, y) at z0 = 0: a light slab and grid lines every `spacing` m.
std::vector<SimTK::DecorativeGeometry> make_floor_grid(const Bounds& scene);

}  // namespace robomech::render
