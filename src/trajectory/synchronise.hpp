// SPDX-License-Identifier: MIT
// Synchronisation (course notes Part 4): every joint starts and stops together, so no motor
// runs on after the others. Each joint's own minimum time T_i from its limits, T = max T_i, and
// every joint re-planned with the same law to end exactly at T; the trapezoid's re-planned joints
// take the minimum-power ramps (trajectory/trapezoid). Reported per joint: T_i, its case, the
// reached V_r, A_r, D_r and the peak ratios. Proved by tests/trajectory/synchronise_test.cpp.
#pragma once

#include <string>
#include <vector>

#include "math/real.hpp"
#include "model/robot.hpp"
#include "trajectory/profile.hpp"

namespace robomech {

struct JointPlan {
    std::string joint;                          // the joint's name (messages, tables)
    Real T_min = 0.0;                           // T_i, s
    TimingCase timing_case = TimingCase::Rest;  // what sets T_i
    Profile profile;                            // re-planned: profile.duration == T
    Real V_r = 0.0;                             // reached peak |q̇| at T: rad/s or m/s
    Real A_r = 0.0;                             // reached peak |q̈| speeding up: rad/s², m/s²
    Real D_r = 0.0;                             // reached peak |q̈| slowing down
    Real velocity_ratio = 0.0;                  // V_r / v_max
    Real acceleration_ratio = 0.0;              // max(A_r / a_max, D_r / d_max)
};

struct SynchronisedPlan {
    ProfileKind kind = ProfileKind::Quintic;
    Real T = 0.0;            // the common execution time, s
    int setting_joint = -1;  // index (0-based) of the joint whose T_i is T; -1 when all rest
    std::vector<JointPlan> joints;
};

// One joint per entry of q_initial, q_final (SI), limits and joint_names (all the same size,
// at least 1). Throws InputError naming the joint on bad limits or values, and on unequal sizes.
SynchronisedPlan plan_synchronised(ProfileKind kind, const VectorX& q_initial,
                                   const VectorX& q_final, const std::vector<JointLimits>& limits,
                                   const std::vector<std::string>& joint_names);

// The same for a robot: its joints' limits and names ("joint k: <name>").
SynchronisedPlan plan_synchronised(const Robot& robot, ProfileKind kind, const VectorX& q_initial,
                                   const VectorX& q_final);

// The instant the setting joint speeds up hardest, in s: τ_a·T for a shape (its c_a peak,
// make_shape_extrema), the middle of the first ramp for a trapezoid, 0 when every joint rests.
// Where the lessons look at the dynamics: q̈ ≠ 0 there, so what multiplies q̈ shows. The cubic
// speeds up hardest at its start (q̈ = 6·DQ/T²·(1 − 2τ)), so for it the instant is t = 0.
Real find_peak_acceleration_time(const SynchronisedPlan& plan);

}  // namespace robomech
