// SPDX-License-Identifier: MIT
#include "io/pose_input.hpp"

#include "io/course_units.hpp"
#include "io/physical_ranges.hpp"
#include "kinematics/ik_solution.hpp"
#include "math/euler_angles.hpp"
#include "math/homogeneous.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"

namespace robomech {
namespace {

// Value k of `option` inside `range` (the goal's position in m, its angles in degrees).
void check_value_range(double value, const std::string& text, const std::string& option,
                       std::size_t k, const PhysicalRange& range, double per_si,
                       const std::string& unit) {
    if (value / per_si >= range.min && value / per_si <= range.max) return;
    throw InputError(option + " value " + std::to_string(k + 1) + ": expected " +
                     describe_range(range, per_si, unit) + ", got " + text);
}

std::vector<double> parse_numbers(const std::vector<std::string>& values, std::size_t count,
                                  const std::string& option, const std::string& meaning) {
    if (values.size() != count)
        throw InputError(option + ": expected " + std::to_string(count) + " values (" + meaning +
                         "), got " + std::to_string(values.size()));
    std::vector<double> numbers;
    for (std::size_t k = 0; k < count; ++k) {
        try {
            numbers.push_back(parse_number(values[k], option + " value " + std::to_string(k + 1)));
        } catch (const InputError& e) {
            throw InputError(std::string(e.what()) + " (" + option + " takes " + meaning + ")");
        }
    }
    return numbers;
}
}  // namespace

Eigen::Matrix4d parse_pose_with_euler_angles(const std::vector<std::string>& values,
                                             const std::string& convention,
                                             const std::string& option) {
    const std::vector<double> v =
        parse_numbers(values, 6, option, "x y z in m, then three Euler angles in degrees");
    for (std::size_t k = 0; k < 6; ++k) {
        if (k < 3)
            check_value_range(v[k], values[k], option, k, physical::kLength, 1.0, "");
        else
            check_value_range(v[k], values[k], option, k, physical::kAngle, 1.0 / kRadiansPerDegree,
                              "°");
    }
    EulerConvention euler = EulerConvention::XYZ;
    try {
        euler = parse_euler_convention(convention);
    } catch (const InputError& e) {
        throw InputError(std::string("--euler: ") + e.what());
    }
    const Eigen::Vector3d angles(v[3] * kRadiansPerDegree, v[4] * kRadiansPerDegree,
                                 v[5] * kRadiansPerDegree);
    return make_homogeneous(make_rotation_from_euler(euler, angles),
                            Eigen::Vector3d(v[0], v[1], v[2]));
}

Eigen::Matrix4d parse_pose_matrix(const std::vector<std::string>& values,
                                  const std::string& option) {
    const std::vector<double> v = parse_numbers(values, 16, option, "a 4x4 matrix, row by row");
    for (std::size_t k = 0; k < 16; ++k)  // a rotation's entries are within 1, a position's 1 km
        check_value_range(v[k], values[k], option, k, physical::kLength, 1.0, "");
    Eigen::Matrix4d M;
    for (int k = 0; k < 16; ++k) M(k / 4, k % 4) = v[static_cast<std::size_t>(k)];
    if (M.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
        throw InputError(option + ": the last row of a pose must be 0 0 0 1, got " + values[12] +
                         " " + values[13] + " " + values[14] + " " + values[15]);
    }
    check_goal_pose(M, option);
    return M;
}

}  // namespace robomech
