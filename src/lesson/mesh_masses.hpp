// SPDX-License-Identifier: MIT
// --mass-from-meshes DENSITY, shared by the dynamics lessons (6 and 7): each link's mass,
// centre of mass and inertia from its meshes (render/mass_from_meshes.hpp) instead of the robot
// file's numbers, and the line that tells the student so.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "lesson/lesson_cli.hpp"
#include "model/robot.hpp"

namespace robomech {

void add_mass_from_meshes_option(LessonCli& cli, std::string& density_text);

// The density typed (kg/m³), or 0 when the option was not given. InputError naming the option
// for anything but a number > 0.
double parse_mass_from_meshes(const std::string& density_text);

// The robot with its links' mass properties from the meshes at `density` (> 0), or the robot
// itself for density 0.
Robot apply_mass_from_meshes(const Robot& robot, double density);

// Prints which masses the meshes gave and returns them for the JSON ({"density", "link_masses"});
// prints nothing and returns null for density 0.
nlohmann::json describe_mass_from_meshes(const Robot& robot, double density);

}  // namespace robomech
