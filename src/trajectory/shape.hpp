// SPDX-License-Identifier: MIT
// A normalised motion law: q(t) = Qin + DQ·s(τ), τ = t/T, with s(0) = 0, s(1) = 1 and s' ≥ 0.
// q̇ = DQ/T·s'(τ), q̈ = DQ/T²·s''(τ), jerk = DQ/T³·s'''(τ). The limits give the minimum time
// (course notes Part 4, "same procedure for every joint"): T_v = c_v·|DQ|/v_max,
// T_a = sqrt(c_a·|DQ|/a_max), T_d = sqrt(c_d·|DQ|/d_max), T = max(T_v, T_a, T_d).
// The quintic, cubic and septic live in polynomial, the others in asymmetric and cycloidal.
#pragma once

#include "model/robot.hpp"

namespace robomech {

// s(τ) and its derivatives with respect to τ (dimensionless).
struct ShapeState {
    Real s = 0.0;
    Real ds = 0.0;
    Real dds = 0.0;
    Real ddds = 0.0;
};

// Where a shape's velocity and acceleration peak, and how high (dimensionless): c_v = max s',
// c_a = max s'' (speeding up), c_d = max -s'' (slowing down). Proved by tests/trajectory/
// shape_test.cpp, which searches every shape numerically.
struct ShapeExtrema {
    Real tau_velocity = 0.0;
    Real velocity = 0.0;  // c_v
    Real tau_acceleration = 0.0;
    Real acceleration = 0.0;  // c_a
    Real tau_deceleration = 0.0;
    Real deceleration = 0.0;  // c_d
};

// The three candidate minimum times of a shape for a displacement S = |DQ| >= 0 (rad or m) and
// the joint's limits (assumed checked: finite and > 0), in s.
struct ShapeMinimumTimes {
    Real T_v = 0.0;  // the velocity peak reaches v_max
    Real T_a = 0.0;  // the acceleration peak reaches a_max
    Real T_d = 0.0;  // the deceleration peak reaches d_max
    Real T = 0.0;    // max of the three
};

ShapeMinimumTimes make_shape_minimum_times(const ShapeExtrema& extrema, Real S,
                                           const JointLimits& limits);

}  // namespace robomech
