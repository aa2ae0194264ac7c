// SPDX-License-Identifier: MIT
// Closed-form position inverse kinematics by Paul's method (course notes Part 2), for the course
// robot's family: a revolute base about Z0, a vertical and a radial prismatic joint, and a
// spherical wrist. From the goal M0t: the wrist centre Pw = origin of M0t·Mnt⁻¹ (less d6 along
// Z5); q2 from its height, q3 and q1 from its radius and azimuth (two arm branches: +r, and -r
// with the base turned by 180°); then R36 = R03⁻¹ R06, whose ZYZ angles give q4, q5, q6 (two
// wrist branches). Four solutions in all. Tests: tests/kinematics/paul_inverse_kinematics_test.cpp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "kinematics/ik_solution.hpp"
#include "math/real.hpp"
#include "model/robot.hpp"

namespace robomech {

// Empty when the robot belongs to the family (standard DH; joints R, P, P, R, R, R; joint 2
// parallel to joint 1, joint 3 perpendicular to it, no link lengths a1..a6, a spherical wrist
// with d4 = d5 = 0 and twists of ±90°); otherwise the first reason it does not.
std::string describe_paul_family_mismatch(const Robot& robot);

// The intermediate results of the method, for a lesson to print.
struct PaulArmBranch {
    Real radius_sign = 1.0;  // +1: d3 = +r; -1: d3 = -r, base turned by 180°
    Vector3 q_arm;           // q1 (rad), q2 (m), q3 (m)
    Matrix3 R_0_3;           // from the solved q1..q3
    Matrix3 R_3_6;           // R03⁻¹ R06 = R03ᵀ R06
};

struct PaulSteps {
    Matrix4 M_0_t;         // the goal
    Matrix4 M_0_n;         // the goal of the last frame: M0t · Mnt⁻¹
    Vector3 wrist_centre;  // in frame 0, m
    Real radius = 0.0;     // horizontal distance of the wrist centre from Z0, m
    Real height = 0.0;     // its height, m
    std::array<PaulArmBranch, 2> arm;
};

struct PaulIkResult {
    PaulSteps steps;
    // NS1: +r, wrist branch 1; NS2: +r, wrist branch 2; NS3: -r, branch 1; NS4: -r, branch 2.
    std::vector<IkSolution> solutions;
    bool wrist_singular = false;  // joints 4 and 6 aligned (q5 = ±90° on the course robot)
    bool on_base_axis = false;    // the wrist centre lies on Z0: q1 is free
};

// Distance of the wrist from its singularity (|sin| of the ZYZ middle angle) below which it is
// treated as singular, and of the wrist centre from Z0 (m) below which q1 is free.
constexpr double kWristSingularTolerance = 1e-9;
constexpr double kBaseAxisTolerance = 1e-9;

// All four solutions. q_current (size n) decides what the method cannot: at the wrist
// singularity q4 keeps its current value (q6 takes the rest of the rotation); on the base axis
// q1 keeps its current value. Revolute angles are wrapped into their ranges where a 2π shift
// allows. Throws InputError when the robot is not of the family, or the goal is not rigid.
PaulIkResult solve_paul_inverse_kinematics(const Robot& robot, const Matrix4& M_0_t_goal,
                                           const VectorX& q_current);

}  // namespace robomech
