// SPDX-License-Identifier: MIT
// The legends of the lessons' pictures: joint rates in the course's units per second.
#include "lesson/lesson_pictures.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"

using namespace robomech;

TEST_CASE("A picture's joint rates are in degrees or metres per second and per second squared",
          "[pictures]") {
    const Robot robot = load_default_robot();  // R P P R R R
    Eigen::VectorXd rates(6);
    rates << M_PI / 6, 0.2, -0.1, M_PI / 4, -M_PI / 3, M_PI / 2;
    CHECK(format_short_joint_rates(robot, rates, 1) ==
          "(30.0°/s, 0.200 m/s, -0.100 m/s, 45.0°/s, -60.0°/s, 90.0°/s)");
    CHECK(format_short_joint_rates(robot, rates, 2) ==
          "(30.0°/s², 0.200 m/s², -0.100 m/s², 45.0°/s², -60.0°/s², 90.0°/s²)");
}
