// SPDX-License-Identifier: MIT
#include "kinematics/tool_orientation.hpp"

#include <algorithm>

namespace robomech {

std::vector<ToolEulerAngles> compute_tool_euler_angles(const Eigen::Matrix3d& R_0_t) {
    std::vector<ToolEulerAngles> orientations;
    for (const EulerConvention convention : kEulerConventions) {
        ToolEulerAngles orientation;
        orientation.convention = convention;
        orientation.angles = to_euler_angles(convention, R_0_t);
        const EulerAngles& angles = orientation.angles;
        for (const Eigen::Vector3d& set : {angles.branch_1, angles.branch_2})
            orientation.round_trip_error =
                std::max(orientation.round_trip_error,
                         (make_rotation_from_euler(convention, set) - R_0_t).cwiseAbs().maxCoeff());
        orientations.push_back(orientation);
    }
    return orientations;
}

double compute_largest_round_trip_error(const std::vector<ToolEulerAngles>& orientations) {
    double largest = 0.0;
    for (const ToolEulerAngles& orientation : orientations)
        largest = std::max(largest, orientation.round_trip_error);
    return largest;
}

}  // namespace robomech
