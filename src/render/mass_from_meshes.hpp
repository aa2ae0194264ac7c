// SPDX-License-Identifier: MIT
// The course's --mass-from-meshes: each link's mass, centre of mass and inertia computed from
// its visual meshes for a uniform density (model/mesh_mass_properties.hpp, the divergence
// theorem), the meshes placed and scaled in the link frame as the robot file says; the parts of
// one link combined about their common centre of mass (parallel axes). Links without meshes,
// the payload and the motors keep the robot file's numbers. Tested in
// tests/render/mass_from_meshes_test.cpp.
#pragma once

#include "model/robot.hpp"

namespace robomech {

// Throws InputError for a density that is not a number > 0 kg/m³, or naming a mesh file that
// cannot be read or encloses no volume.
Robot with_mass_from_meshes(const Robot& robot, double density);

}  // namespace robomech
