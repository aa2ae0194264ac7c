// SPDX-License-Identifier: MIT
// One joint's point-to-point motion from Qin to Qfin = Qin + DQ in time T, by one of six laws
// (course notes Part 4): the trapezoid (trajectory/trapezoid), or q = Qin + DQ·s(t/T) with s the
// quintic, cubic or septic (polynomial), the asymmetric law or the cycloid. Times come from |DQ|,
// signs from DQ, so a negative DQ mirrors the motion. Before t = 0 and after t = T the joint
// rests. Examples proved in tests/trajectory/profile_test.cpp.
#pragma once

#include <string>
#include <vector>

#include "model/robot.hpp"
#include "trajectory/shape.hpp"
#include "trajectory/trapezoid.hpp"

namespace robomech {

enum class ProfileKind { Trapezoidal, Quintic, Asymmetric, Cubic, Cycloidal, Septic };

// Every kind, in the order above (a lesson's --profile choices).
const std::vector<ProfileKind>& all_profile_kinds();
// "trapezoidal", "quintic", "asymmetric", "cubic", "cycloidal", "septic".
const char* profile_kind_name(ProfileKind kind);
// The kind named `name` (as above). Throws InputError naming `what` (e.g. "--profile") and the
// allowed names otherwise.
ProfileKind parse_profile_kind(const std::string& name, const std::string& what);

// What sets a joint's minimum time: the trapezoid's three cases, or the bound a shape reaches.
enum class TimingCase {
    Rest,               // DQ = 0: T = 0
    CruiseReached,      // trapezoid case 1, S > S_lim
    Triangular,         // trapezoid case 2, S < S_lim
    Borderline,         // trapezoid case 3, S = S_lim
    VelocityLimit,      // shape: T = T_v
    AccelerationLimit,  // shape: T = T_a
    DecelerationLimit,  // shape: T = T_d
};
// "case 1 (v_max reached)", ..., "T_v (velocity limit)", "rest (DQ = 0)".
const char* timing_case_name(TimingCase timing_case);

// A T shorter than a joint's minimum time by at most this fraction (rounding) is accepted.
constexpr double kDurationRelativeTol = 1e-12;

// One joint's motion. Build it with plan_minimum_time or plan_with_duration.
struct Profile {
    ProfileKind kind = ProfileKind::Quintic;
    Real q_initial = 0.0;     // Qin: rad (revolute) or m (prismatic)
    Real q_final = 0.0;       // Qin + DQ, returned exactly from t = T on
    Real displacement = 0.0;  // DQ = q_final − q_initial, signed
    Real duration = 0.0;      // T, s
    TrapezoidRamps ramps;     // kind == Trapezoidal only: the unsigned ramps for S = |DQ|
};

// q, q̇, q̈ and jerk: rad, rad/s, rad/s², rad/s³ (m... for a prismatic joint).
struct ProfileState {
    Real q = 0.0;
    Real qd = 0.0;
    Real qdd = 0.0;
    Real qddd = 0.0;
};

// Peak |q̇|, peak |q̈| while speeding up and while slowing down (magnitudes, SI): the reached
// V_r, A_r and D_r of the course.
struct ProfilePeaks {
    Real velocity = 0.0;
    Real acceleration = 0.0;
    Real deceleration = 0.0;
};

struct MinimumTime {
    Real T = 0.0;  // s
    TimingCase timing_case = TimingCase::Rest;
};

// Throws InputError naming the joint and the field unless v_max, a_max and d_max are finite
// and > 0.
void check_joint_limits(const JointLimits& limits, const std::string& joint);

// The joint's own minimum time T_i for |DQ| under its limits (checked).
MinimumTime make_minimum_time(ProfileKind kind, Real displacement, const JointLimits& limits,
                              const std::string& joint);

// The fastest motion: duration T_i, one limit reached (the trapezoid reaches a_max, d_max and,
// in case 1 and 3, v_max).
Profile plan_minimum_time(ProfileKind kind, Real q_initial, Real q_final, const JointLimits& limits,
                          const std::string& joint);

// The same law stretched to a given T >= T_i (for synchronisation): a shape is scaled in time,
// the trapezoid gets the minimum-power ramps (plan_trapezoid_with_duration). Throws InputError
// naming the joint when T is not finite or is shorter than T_i, or Qin, Qfin are not finite.
Profile plan_with_duration(ProfileKind kind, Real q_initial, Real q_final,
                           const JointLimits& limits, Real T, const std::string& joint);

// The state at time t (s). t < 0: rest at Qin; t > T: rest at Qfin; q(T) = Qfin exactly. At
// t = 0 and t = T, q̇ and q̈ are the limits from inside the motion (so the trapezoid and the cubic
// show their acceleration jumps there). The trapezoid's jerk is zero between its switches (it is
// an impulse at them, not represented). Throws InputError when t is NaN.
ProfileState evaluate_profile(const Profile& profile, Real t);

// Exact peaks from the law (no sampling).
ProfilePeaks make_profile_peaks(const Profile& profile);

// The normalised law s(τ) of a shape kind (not Trapezoidal: throws std::invalid_argument).
ShapeState evaluate_shape(ProfileKind kind, Real tau);
ShapeExtrema make_shape_extrema(ProfileKind kind);

}  // namespace robomech
