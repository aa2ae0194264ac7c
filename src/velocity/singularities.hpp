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
#include <array>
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

// The wrist singularity of a spherical wrist: the values of its middle joint (joint 5) at which
// the wrist factor det B = u4 · (u5 × u6) vanishes, the other joints as at q. Turning joint 5 by
// δ turns u6 about u5 and moves neither u4 nor u5, so det B(q5 + δ) = a cos δ + b sin δ with
// a = u4 · (u5 × u6) and b = -u4 · (u6 - (u5 · u6) u5): two zeros, half a turn apart. Where
// u5 ⊥ u4 and u5 ⊥ u6 (the course robot, twists of ±90°) they are the values at which u6 lines up
// with u4, joints 4 and 6 turning the hand about one line.
struct WristSingularity {
    bool found = false;  // a spherical wrist whose det B changes with joint 5
    int joint = 0;       // the middle wrist joint, 1..n (5)
    // Its two singular values (rad), each in (-π, π]: values[0] in (-π/2, π/2], values[1] half a
    // turn from it.
    std::array<double, 2> values = {0.0, 0.0};
    std::array<bool, 2> within_limits = {false, false};  // it, or it ± whole turns, within limits
    bool axes_aligned = false;  // u4 ∥ u6 there (not only coplanar with u5)
    // q with joint 5 at the first of values[] within its limits (values[0] when neither is),
    // moved by whole turns into the limits.
    Eigen::VectorXd q_singular;
};
// Tests: tests/velocity/singularities_test.cpp (det J = 0 at q_singular and det J = A sin(q5 - q5*)
// around it on random spherical-wrist arms; ±90° on the course robot).
WristSingularity find_wrist_singularity(const Robot& robot, const Eigen::VectorXd& q);

// The shoulder singularity: the wrist centre W on the axis of joint 1 (revolute), where turning
// joint 1 no longer moves W (the first column of C, u1 × (W - P1), vanishes, and det J with it).
// Joints 2 and 3 are moved, joint 1 and the wrist stay as at q: Gauss-Newton on the part of
// W - P1 across axis 1, r = (I - u1 u1ᵀ)(W - P1), whose derivatives are the columns of C seen
// across the axis, with minimum-norm steps (a joint that moves W along the axis stays put), from q
// and from a grid over the limits of joints 2 and 3.
struct ShoulderSingularity {
    bool found = false;          // some configuration puts W on axis 1 (to kOnAxisTolerance)
    bool within_limits = false;  // one of them lies within the limits of joints 2 and 3
    // That configuration: one within the limits when there is one, else the one reached from q.
    Eigen::VectorXd q_singular;
};
constexpr double kOnAxisTolerance = 1e-12;  // m: the distance of W from axis 1 taken as zero
// Tests: tests/velocity/singularities_test.cpp (det J = 0 at q_singular and not next to it, on the
// course robot with random offsets and limits and on random spherical-wrist arms; q3 = -0.5 m,
// out of reach, on the course robot).
ShoulderSingularity find_shoulder_singularity(const Robot& robot, const Eigen::VectorXd& q);

// Whether `value` (rad or m) lies within a joint's limits; a revolute joint's value may be moved
// by whole turns into them, and *within is then that value.
bool is_within_limits(JointType type, const JointLimits& limits, double value,
                      double* within = nullptr);

// How det J (n = 6) or the manipulability (n ≠ 6) changes while one joint is swept over its
// limits with the others at q: the sweep's smallest and largest value, and whether they differ
// by more than kSweepChangeTolerance relative to max(1, |largest|) (the joint a singularity of
// this robot depends on).
struct DeterminantRange {
    double smallest = 0.0;
    double largest = 0.0;
    bool depends_on_joint = false;
};
constexpr double kSweepChangeTolerance = 1e-9;
// `samples` + 1 evenly spaced values from q_min to q_max.
DeterminantRange compute_determinant_range(const Robot& robot, const Eigen::VectorXd& q, int joint,
                                           int samples);

// det J (n = 6) or the manipulability (n ≠ 6) of the tool Jacobian while joint `joint` (1..n)
// takes each of `values` (rad or m) and the other joints stay at q: which joints a singularity
// depends on.
std::vector<double> compute_determinant_sweep(const Robot& robot, const Eigen::VectorXd& q,
                                              int joint, const std::vector<double>& values);

}  // namespace robomech
