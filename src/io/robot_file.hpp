// SPDX-License-Identifier: MIT
// Robot description files: a YAML file holding one Denavit-Hartenberg row per joint with the
// joint's limits and the mass properties and visuals of the link it moves (docs/robot-file.md).
// Everything is converted to SI (m, kg, s, rad) in the Robot. Every bad input throws
// robomech::InputError with one message "FILE:LINE: field 'joints[2].link.mass': expected ...".
// Tested in tests/io/robot_file_test.cpp and tests/io/robot_file_errors_test.cpp.
#pragma once

#include <cstdint>
#include <string>

#include "model/robot.hpp"

namespace robomech {

// Files larger than this are refused before they are read.
constexpr std::uintmax_t kMaxRobotFileBytes = 16u * 1024u * 1024u;
// A robot has 1..kMaxJoints joints.
constexpr int kMaxJoints = 50;

// Reads the robot file at `path`. Relative mesh paths inside it are resolved against the file's
// folder. Robot::source and every message name the file as `path` is spelt.
Robot load_robot(const std::string& path);

// Reads a robot description from text. `source_name` names it in messages and in
// Robot::source; relative mesh paths are resolved against `base_directory` (itself made
// absolute against the current folder; empty means the current folder).
Robot load_robot_from_text(const std::string& yaml_text, const std::string& source_name,
                           const std::string& base_directory);

// The course robot (robots/cylindrical.yaml as compiled into the library), source
// "<embedded robots/cylindrical.yaml>"; its meshes are resolved in the source tree's robots/.
Robot load_default_robot();

// load_default_robot() when `path_or_empty` is empty, else load_robot(path_or_empty): what a
// program with an optional --robot argument calls.
Robot load_robot_or_default(const std::string& path_or_empty);

}  // namespace robomech
