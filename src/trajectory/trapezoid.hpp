// SPDX-License-Identifier: MIT
// The trapezoidal velocity profile with separate acceleration a and deceleration d (course notes
// Part 4, first section): speed up at A for t_a, cruise at V for t_c, slow down at D for t_d.
//   S_lim = v_max²/2·(1/a + 1/d)
//   case 1, S > S_lim (v_max reached):  T = S/v_max + v_max/2·(1/a + 1/d)
//   case 2, S < S_lim (triangular):     T = sqrt(2S·(1/a + 1/d)),  V = sqrt(2S/(1/a + 1/d))
//   case 3, S = S_lim (borderline):     T = v_max·(1/a + 1/d)
// Re-planned for a longer T (synchronisation): the minimum-power ramps, derived in
// docs/trajectory.md ("The minimum-power trapezoid").
// All quantities here are unsigned (S = |DQ| >= 0); trajectory/profile applies the sign of DQ.
#pragma once

#include "model/robot.hpp"

namespace robomech {

enum class TrapezoidCase { CruiseReached = 1, Triangular = 2, Borderline = 3 };

// How the ramps of a trapezoid were chosen.
enum class RampChoice {
    MinimumTime,        // the joint's own minimum time: A = a_max, D = d_max
    MinimumPower,       // ramps together 2T/3 (t_a = t_d = T/3 when a = d): A·V is minimum
    VelocityLimit,      // 2T/3 would exceed v_max: shortest ramps with V = v_max
    AccelerationLimit,  // 2T/3 would exceed a_max and d_max: longest ramps with A = a_max
};

// |S − S_lim| <= this · S_lim is the borderline case 3. T is continuous across the boundary,
// so the tolerance only decides the case's name.
constexpr double kBorderlineRelativeTol = 1e-12;

// One trapezoid: rad or m, s, rad/s (m/s), rad/s² (m/s²). t_a + t_c + t_d = T and
// S = V·(t_a/2 + t_c + t_d/2), A = V/t_a, D = V/t_d.
struct TrapezoidRamps {
    Real S = 0.0;
    Real T = 0.0;
    Real t_a = 0.0;
    Real t_c = 0.0;
    Real t_d = 0.0;
    Real V = 0.0;  // V_r, the cruise (peak) velocity
    Real A = 0.0;  // A_r, the acceleration
    Real D = 0.0;  // D_r, the deceleration (a magnitude)
    RampChoice choice = RampChoice::MinimumTime;
};

// The unsigned motion at time t in [0, T]: distance s, velocity v, acceleration a. At a switch
// between ramps the value is the one of the ramp that ends there; at t = 0 and t = T the
// acceleration is the ramp's (A and −D), the one-sided limit from inside the motion.
struct TrapezoidState {
    Real s = 0.0;
    Real v = 0.0;
    Real a = 0.0;
};

// The limits must be checked (finite, > 0) by the caller: trajectory/profile does it.
Real make_limiting_displacement(const JointLimits& limits);
TrapezoidCase classify_trapezoid(Real S, const JointLimits& limits);
Real make_trapezoid_minimum_time(Real S, const JointLimits& limits);

// Fastest motion over S: A = a_max, D = d_max, V = v_max in case 1 and 3.
TrapezoidRamps plan_trapezoid_minimum_time(Real S, const JointLimits& limits);

// The minimum-power trapezoid over S lasting T (T >= the minimum time; a T below it by rounding
// only is accepted, and the ramps then sit on the limits). The ramps keep A/a = D/d, so t_a : t_d
// = d : a; their total ρ is 2T/3 clamped into the feasible [ρ_a, ρ_v] (docs/trajectory.md).
TrapezoidRamps plan_trapezoid_with_duration(Real S, const JointLimits& limits, Real T);

TrapezoidState evaluate_trapezoid(const TrapezoidRamps& ramps, Real t);

const char* trapezoid_case_name(TrapezoidCase trapezoid_case);  // "case 1 (v_max reached)" ...
const char* ramp_choice_name(RampChoice choice);

}  // namespace robomech
