// SPDX-License-Identifier: MIT
// The course robot (robots/cylindrical.yaml) compiled into the library.
#pragma once

namespace robomech {

// The text of robots/cylindrical.yaml as it was when the library was built.
const char* embedded_robot_yaml();

// The folder that relative paths inside the embedded file (meshes) are resolved against.
const char* embedded_robot_directory();

}  // namespace robomech
