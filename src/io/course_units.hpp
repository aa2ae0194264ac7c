// SPDX-License-Identifier: MIT
// The units a person types and reads: the course's tables give revolute values in degrees and
// prismatic values in metres. Inside the library and in every JSON file everything is SI (rad, m);
// these functions are the only place where degrees appear.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/physical_ranges.hpp"
#include "model/robot.hpp"

namespace robomech {

// rad -> deg for revolute joints, m unchanged for prismatic.
double to_course_units(JointType type, double si_value);
double from_course_units(JointType type, double course_value);
Eigen::VectorXd to_course_units(const Robot& robot, const Eigen::VectorXd& si_values);

// "°" or "m" (and "°/s", "m/s" ... via the suffix, e.g. course_unit(type, "/s")).
std::string course_unit(JointType type, const std::string& per = "");

// A number typed by a person, in the one grammar of io/number_text.hpp: the whole text must be
// a finite decimal number. Throws InputError naming `what` (e.g. "--q value 3").
double parse_number(const std::string& text, const std::string& what);

// A number that must lie in its physical range: "--mass-from-meshes: expected a density in
// [1, 1e+05] kg/m³, got 1e-300".
double parse_number_in(const std::string& text, const std::string& what,
                       const PhysicalRange& range);

// A number that must be > 0 (a tolerance, a damping): InputError naming `what` otherwise.
double parse_positive_number(const std::string& text, const std::string& what);

// A vector typed as its three components (a force in N, a moment in N m): InputError naming the
// option when there are not exactly three or one is not a finite number inside `range`.
Eigen::Vector3d parse_vector3(const std::vector<std::string>& values, const std::string& option,
                              const PhysicalRange& range);

enum class RangePolicy { Reject, Allow };

// Joint values typed in course units (deg / m), one per joint, into SI. Throws InputError naming
// the option, the joint, its value and its allowed range when the count is wrong, a value is not
// a finite number, or (with RangePolicy::Reject) a value lies outside the joint's range.
Eigen::VectorXd parse_joint_values(const Robot& robot, const std::vector<std::string>& values,
                                   const std::string& option,
                                   RangePolicy range_policy = RangePolicy::Reject);

// "q1 = -90°, q2 = 0.1 m, ..." in course units.
std::string format_joint_values(const Robot& robot, const Eigen::VectorXd& si_values,
                                int precision = 4);

}  // namespace robomech
