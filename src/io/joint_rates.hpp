// SPDX-License-Identifier: MIT
// Joint velocities and accelerations typed by a person, in the course's units: °/s and °/s² for
// revolute joints, m/s and m/s² for prismatic ones (SI inside, like io/course_units.hpp). They are
// checked against the joint's rate limits, v_max for velocities and max(a_max, d_max) for
// accelerations (a value opposite to the motion is a deceleration, bounded by d_max).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/robot.hpp"

namespace robomech {

enum class JointRate { Velocity, Acceleration };

// "/s" or "/s²".
std::string rate_suffix(JointRate rate);

// One value per joint, course units -> SI. Throws InputError naming the option, the joint, its
// value and its limit when the count is wrong, a value is not a finite number or |value| exceeds
// the limit. Tests: tests/io/joint_rates_test.cpp.
Eigen::VectorXd parse_joint_rates(const Robot& robot, const std::vector<std::string>& values,
                                  const std::string& option, JointRate rate);

// "q̇1 = 30.0000°/s, q̇2 = 0.2000 m/s, ..." (or q̈) in course units.
std::string format_joint_rates(const Robot& robot, const Eigen::VectorXd& si_values, JointRate rate,
                               int precision = 4);

}  // namespace robomech
