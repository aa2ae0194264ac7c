// SPDX-License-Identifier: MIT
// π and the course's units on the command line: revolute values in degrees, prismatic ones in
// metres. Inside the library everything is SI (rad, m). The one place these are defined.
#pragma once

namespace robomech {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegreesPerRadian = 180.0 / kPi;
constexpr double kRadiansPerDegree = kPi / 180.0;

constexpr double to_degrees(double radians) { return radians * kDegreesPerRadian; }
constexpr double to_radians(double degrees) { return degrees / kDegreesPerRadian; }

}  // namespace robomech
