// SPDX-License-Identifier: MIT
// Where det J = 0 (course notes Part 3, the `tiny` test of the inverse Jacobian). For a 6-joint
// arm whose last three axes meet in one point W (a spherical wrist) the Jacobian taken at W is
// [A B; C 0] (the wrist joints move W not at all), and moving the reference point does not change
// det J, so   det J = -det C · det B:
//   det C, the arm factor: the velocities of W given by joints 1-3 (zero: the arm cannot move W
//   in some direction); det B = u4·(u5 × u6), the triple product of the wrist axes, the wrist
//   factor (zero: two wrist axes aligned).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "model/robot.hpp"
#include "velocity/screw.hpp"

namespace robomech {

struct WristDecoupling {
    bool spherical_wrist = false;  // 6 joints, the last three revolute, their axes meet (1e-9 m)
    Eigen::Vector3d wrist_centre_0 = Eigen::Vector3d::Zero();  // W in frame 0 (m)
    Eigen::Matrix3d C =
        Eigen::Matrix3d::Zero();  // columns: velocity of W per unit rate of joints 1-3
    Eigen::Matrix3d B = Eigen::Matrix3d::Zero();  // columns: the axes of joints 4-6 (unit, frame 0)
    double arm_factor = 0.0;                      // det C (m for the course robot: it equals d3)
    double wrist_factor = 0.0;                    // det B (for the course robot sin θ5 = cos q5)
};

// Tests: tests/velocity/singularities_test.cpp (det J = -arm · wrist on the course robot and on
// random spherical-wrist arms; arm = d3 and wrist = cos q5 on the course robot).
WristDecoupling compute_wrist_decoupling(const ChainScrews& screws);

// det J (n = 6) or the manipulability (n ≠ 6) of the tool Jacobian while joint `joint` (1..n)
// takes each of `values` (rad or m) and the other joints stay at q: which joints a singularity
// depends on.
std::vector<double> compute_determinant_sweep(const Robot& robot, const Eigen::VectorXd& q,
                                              int joint, const std::vector<double>& values);

}  // namespace robomech
