// SPDX-License-Identifier: MIT
// The orientation of the tool, R0t, read as Euler angles in each of the course's conventions
// (XYZ, ZXZ, ZYZ; math/euler_angles.hpp), both angle sets each, with how well every set rebuilds
// R0t: what lesson 1 prints and cross-checks. Tests: tests/kinematics/tool_orientation_test.cpp.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "math/euler_angles.hpp"

namespace robomech {

struct ToolEulerAngles {
    EulerConvention convention = EulerConvention::XYZ;
    EulerAngles angles;  // branch 1, branch 2, and whether R is at the convention's singularity
    // The largest abs entry of R1 R2 R3 (rebuilt from either branch) minus R, over both branches.
    double round_trip_error = 0.0;
};

// One entry per convention, in the order of kEulerConventions. R_0_t must be a rotation.
std::vector<ToolEulerAngles> compute_tool_euler_angles(const Eigen::Matrix3d& R_0_t);

// The largest round_trip_error over the conventions (0 for none).
double compute_largest_round_trip_error(const std::vector<ToolEulerAngles>& orientations);

}  // namespace robomech
