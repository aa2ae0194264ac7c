// SPDX-License-Identifier: MIT
#include "io/joint_rates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/course_units.hpp"
#include "math/input_error.hpp"
#include "model/dh.hpp"

namespace robomech {
namespace {

double limit_of(const JointLimits& limits, JointRate rate) {
    return rate == JointRate::Velocity ? limits.v_max : std::max(limits.a_max, limits.d_max);
}

}  // namespace

std::string rate_suffix(JointRate rate) { return rate == JointRate::Velocity ? "/s" : "/s²"; }

Eigen::VectorXd parse_joint_rates(const Robot& robot, const std::vector<std::string>& values,
                                  const std::string& option, JointRate rate) {
    const int n = robot.dof();
    const std::string what = rate == JointRate::Velocity ? "velocities" : "accelerations";
    if (static_cast<int>(values.size()) != n)
        throw InputError(fmt::format(
            "{}: expected {} values (joint {} of '{}', one per joint: °{} for revolute, m{} for "
            "prismatic), got {}",
            option, n, what, robot.name, rate_suffix(rate), rate_suffix(rate), values.size()));
    Eigen::VectorXd rates(n);
    for (int i = 0; i < n; ++i) {
        const Joint& joint = robot.joints[i];
        const double limit = limit_of(joint.limits, rate);
        double typed = 0.0;
        try {
            typed = parse_number(values[i], fmt::format("{} value {}", option, i + 1));
        } catch (const InputError& e) {
            throw InputError(fmt::format("{} (joint {} is {}: a number within ±{:g}{})", e.what(),
                                         i + 1, to_string(joint.dh.type),
                                         to_course_units(joint.dh.type, limit),
                                         course_unit(joint.dh.type, rate_suffix(rate))));
        }
        rates[i] = from_course_units(joint.dh.type, typed);
        if (std::abs(rates[i]) > limit * (1.0 + 1e-12))
            throw InputError(fmt::format(
                "{}: joint {} ({}) value {:g}{} is outside its limit ±{:g}{}", option, i + 1,
                to_string(joint.dh.type), typed, course_unit(joint.dh.type, rate_suffix(rate)),
                to_course_units(joint.dh.type, limit),
                course_unit(joint.dh.type, rate_suffix(rate))));
    }
    return rates;
}

std::string format_joint_rates(const Robot& robot, const Eigen::VectorXd& si_values, JointRate rate,
                               int precision) {
    const std::string dots = rate == JointRate::Velocity ? "\u0307" : "\u0308";
    std::string text;
    for (int i = 0; i < si_values.size(); ++i) {
        const JointType type = robot.joints[i].dh.type;
        text += fmt::format("{}q{}{} = {:.{}f}{}", i ? ", " : "", dots, i + 1,
                            to_course_units(type, si_values[i]), precision,
                            course_unit(type, rate_suffix(rate)));
    }
    return text;
}

}  // namespace robomech
