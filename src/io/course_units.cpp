// SPDX-License-Identifier: MIT
#include "io/course_units.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "io/number_text.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"
#include "model/dh.hpp"

namespace robomech {
namespace {}

double to_course_units(JointType type, double si_value) {
    return type == JointType::Revolute ? si_value * kDegreesPerRadian : si_value;
}

double from_course_units(JointType type, double course_value) {
    return type == JointType::Revolute ? course_value / kDegreesPerRadian : course_value;
}

Eigen::VectorXd to_course_units(const Robot& robot, const Eigen::VectorXd& si_values) {
    Eigen::VectorXd course(si_values.size());
    for (int i = 0; i < si_values.size(); ++i)
        course[i] = to_course_units(robot.joints[i].dh.type, si_values[i]);
    return course;
}

std::string course_unit(JointType type, const std::string& per) {
    return (type == JointType::Revolute ? "°" : " m") + per;
}

double parse_number(const std::string& text, const std::string& what) {
    const NumberText number = read_number_text(text);
    if (number.kind != NumberTextKind::Number)
        throw InputError(what + ": '" + text + "' " + describe_number_problem(number.kind));
    return number.value;
}

double parse_number_in(const std::string& text, const std::string& what,
                       const PhysicalRange& range) {
    const double value = parse_number(text, what);
    if (!is_in_range(value, range))
        throw InputError(fmt::format("{}: expected {}, got {}", what, describe_range(range), text));
    return value;
}

double parse_positive_number(const std::string& text, const std::string& what) {
    const double value = parse_number(text, what);
    if (!(value > 0.0)) throw InputError(what + ": '" + text + "' must be a positive number");
    return value;
}

Eigen::Vector3d parse_vector3(const std::vector<std::string>& values, const std::string& option,
                              const PhysicalRange& range) {
    if (values.size() != 3)
        throw InputError(
            fmt::format("{}: expected 3 values (x y z in frame 0), got {}", option, values.size()));
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k)
        v[k] = parse_number_in(values[k], fmt::format("{} value {}", option, k + 1), range);
    return v;
}

Eigen::VectorXd parse_joint_values(const Robot& robot, const std::vector<std::string>& values,
                                   const std::string& option, RangePolicy range_policy) {
    const int n = robot.dof();
    if (static_cast<int>(values.size()) != n)
        throw InputError(fmt::format(
            "{}: expected {} values (one per joint of '{}': degrees for revolute, metres for "
            "prismatic), got {}",
            option, n, robot.name, values.size()));
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) {
        const Joint& joint = robot.joints[i];
        const std::string range = fmt::format(
            "[{:g}, {:g}]{}", to_course_units(joint.dh.type, joint.limits.q_min),
            to_course_units(joint.dh.type, joint.limits.q_max), course_unit(joint.dh.type));
        double typed = 0.0;
        try {
            typed = parse_number(values[i], fmt::format("{} value {}", option, i + 1));
        } catch (const InputError& e) {
            throw InputError(fmt::format("{} (joint {} is {}: a number in its range {})", e.what(),
                                         i + 1, to_string(joint.dh.type), range));
        }
        q[i] = from_course_units(joint.dh.type, typed);
        const bool inside =
            q[i] >= joint.limits.q_min - 1e-12 && q[i] <= joint.limits.q_max + 1e-12;
        if (range_policy == RangePolicy::Reject && !inside)
            throw InputError(fmt::format("{}: joint {} ({}) value {:g}{} is outside its range {}",
                                         option, i + 1, to_string(joint.dh.type), typed,
                                         course_unit(joint.dh.type), range));
    }
    return q;
}

std::string format_joint_values(const Robot& robot, const Eigen::VectorXd& si_values,
                                int precision) {
    std::string text;
    for (int i = 0; i < si_values.size(); ++i) {
        const JointType type = robot.joints[i].dh.type;
        text += fmt::format("{}q{} = {:.{}f}{}", i ? ", " : "", i + 1,
                            to_course_units(type, si_values[i]), precision, course_unit(type));
    }
    return text;
}

}  // namespace robomech
