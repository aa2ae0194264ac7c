// SPDX-License-Identifier: MIT
#include "trajectory/profile.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "math/input_error.hpp"
#include "trajectory/asymmetric.hpp"
#include "trajectory/cycloidal.hpp"
#include "trajectory/polynomial.hpp"

namespace robomech {
namespace {

std::string number(Real value) {
    std::ostringstream text;
    text.precision(10);
    text << static_cast<double>(value);  // a message, not a computation
    return text.str();
}

void check_positive(Real value, const std::string& joint, const char* field, const char* unit) {
    if (!(isfinite(value) && value > 0.0))
        throw InputError("joint '" + joint + "': " + field + " must be a finite number > 0 (" +
                         unit + "), got " + number(value));
}

void check_finite(Real value, const std::string& joint, const char* field) {
    if (!isfinite(value))
        throw InputError("joint '" + joint + "': " + field + " must be a finite number, got " +
                         number(value));
}

TimingCase to_timing_case(TrapezoidCase trapezoid_case) {
    switch (trapezoid_case) {
        case TrapezoidCase::CruiseReached:
            return TimingCase::CruiseReached;
        case TrapezoidCase::Triangular:
            return TimingCase::Triangular;
        case TrapezoidCase::Borderline:
            return TimingCase::Borderline;
    }
    return TimingCase::Rest;
}

Profile make_profile(ProfileKind kind, Real q_initial, Real q_final, Real T) {
    Profile profile;
    profile.kind = kind;
    profile.q_initial = q_initial;
    profile.q_final = q_final;
    profile.displacement = q_final - q_initial;
    profile.duration = T;
    return profile;
}

}  // namespace

const std::vector<ProfileKind>& all_profile_kinds() {
    static const std::vector<ProfileKind> kinds = {ProfileKind::Trapezoidal, ProfileKind::Quintic,
                                                   ProfileKind::Asymmetric,  ProfileKind::Cubic,
                                                   ProfileKind::Cycloidal,   ProfileKind::Septic};
    return kinds;
}

const char* profile_kind_name(ProfileKind kind) {
    switch (kind) {
        case ProfileKind::Trapezoidal:
            return "trapezoidal";
        case ProfileKind::Quintic:
            return "quintic";
        case ProfileKind::Asymmetric:
            return "asymmetric";
        case ProfileKind::Cubic:
            return "cubic";
        case ProfileKind::Cycloidal:
            return "cycloidal";
        case ProfileKind::Septic:
            return "septic";
    }
    return "?";
}

ProfileKind parse_profile_kind(const std::string& name, const std::string& what) {
    std::string allowed;
    for (const ProfileKind kind : all_profile_kinds()) {
        if (name == profile_kind_name(kind)) return kind;
        allowed += std::string(allowed.empty() ? "" : "|") + profile_kind_name(kind);
    }
    throw InputError(what + ": unknown profile '" + name + "', expected one of " + allowed);
}

const char* timing_case_name(TimingCase timing_case) {
    switch (timing_case) {
        case TimingCase::Rest:
            return "rest (DQ = 0)";
        case TimingCase::CruiseReached:
            return trapezoid_case_name(TrapezoidCase::CruiseReached);
        case TimingCase::Triangular:
            return trapezoid_case_name(TrapezoidCase::Triangular);
        case TimingCase::Borderline:
            return trapezoid_case_name(TrapezoidCase::Borderline);
        case TimingCase::VelocityLimit:
            return "T_v (velocity limit)";
        case TimingCase::AccelerationLimit:
            return "T_a (acceleration limit)";
        case TimingCase::DecelerationLimit:
            return "T_d (deceleration limit)";
    }
    return "?";
}

void check_joint_limits(const JointLimits& limits, const std::string& joint) {
    check_positive(limits.v_max, joint, "v_max", "rad/s or m/s");
    check_positive(limits.a_max, joint, "a_max", "rad/s² or m/s²");
    check_positive(limits.d_max, joint, "d_max", "rad/s² or m/s²");
}

ShapeState evaluate_shape(ProfileKind kind, Real tau) {
    switch (kind) {
        case ProfileKind::Quintic:
            return evaluate_quintic_shape(tau);
        case ProfileKind::Asymmetric:
            return evaluate_asymmetric_shape(tau);
        case ProfileKind::Cubic:
            return evaluate_cubic_shape(tau);
        case ProfileKind::Cycloidal:
            return evaluate_cycloidal_shape(tau);
        case ProfileKind::Septic:
            return evaluate_septic_shape(tau);
        case ProfileKind::Trapezoidal:
            break;
    }
    throw std::invalid_argument("evaluate_shape: the trapezoid is not a normalised shape");
}

ShapeExtrema make_shape_extrema(ProfileKind kind) {
    switch (kind) {
        case ProfileKind::Quintic:
            return make_quintic_extrema();
        case ProfileKind::Asymmetric:
            return make_asymmetric_extrema();
        case ProfileKind::Cubic:
            return make_cubic_extrema();
        case ProfileKind::Cycloidal:
            return make_cycloidal_extrema();
        case ProfileKind::Septic:
            return make_septic_extrema();
        case ProfileKind::Trapezoidal:
            break;
    }
    throw std::invalid_argument("make_shape_extrema: the trapezoid is not a normalised shape");
}

MinimumTime make_minimum_time(ProfileKind kind, Real displacement, const JointLimits& limits,
                              const std::string& joint) {
    check_joint_limits(limits, joint);
    check_finite(displacement, joint, "displacement DQ");
    const Real S = abs(displacement);
    MinimumTime minimum;
    if (S == 0.0) return minimum;
    if (kind == ProfileKind::Trapezoidal) {
        minimum.T = make_trapezoid_minimum_time(S, limits);
        minimum.timing_case = to_timing_case(classify_trapezoid(S, limits));
        return minimum;
    }
    const ShapeMinimumTimes times = make_shape_minimum_times(make_shape_extrema(kind), S, limits);
    minimum.T = times.T;
    minimum.timing_case = times.T == times.T_v   ? TimingCase::VelocityLimit
                          : times.T == times.T_a ? TimingCase::AccelerationLimit
                                                 : TimingCase::DecelerationLimit;
    return minimum;
}

Profile plan_minimum_time(ProfileKind kind, Real q_initial, Real q_final, const JointLimits& limits,
                          const std::string& joint) {
    check_finite(q_initial, joint, "initial value Qin");
    check_finite(q_final, joint, "final value Qfin");
    const MinimumTime minimum = make_minimum_time(kind, q_final - q_initial, limits, joint);
    Profile profile = make_profile(kind, q_initial, q_final, minimum.T);
    if (kind == ProfileKind::Trapezoidal)
        profile.ramps = plan_trapezoid_minimum_time(abs(profile.displacement), limits);
    return profile;
}

Profile plan_with_duration(ProfileKind kind, Real q_initial, Real q_final,
                           const JointLimits& limits, Real T, const std::string& joint) {
    check_finite(q_initial, joint, "initial value Qin");
    check_finite(q_final, joint, "final value Qfin");
    const MinimumTime minimum = make_minimum_time(kind, q_final - q_initial, limits, joint);
    if (!isfinite(T) || T < 0.0 || T < minimum.T * (1.0 - kDurationRelativeTol))
        throw InputError("joint '" + joint + "': duration T = " + number(T) +
                         " s is not a finite time >= the joint's minimum time " +
                         number(minimum.T) + " s (" + profile_kind_name(kind) + ")");
    Profile profile = make_profile(kind, q_initial, q_final, T);
    if (kind == ProfileKind::Trapezoidal)
        profile.ramps = plan_trapezoid_with_duration(abs(profile.displacement), limits, T);
    return profile;
}

ProfileState evaluate_profile(const Profile& profile, Real t) {
    if (isnan(t)) throw InputError("trajectory: time t is not a number");
    const Real T = profile.duration;
    ProfileState state;
    if (t < 0.0) {
        state.q = profile.q_initial;
        return state;
    }
    if (t > T || T == 0.0) {
        state.q = profile.q_final;
        return state;
    }
    const Real DQ = profile.displacement;
    if (profile.kind == ProfileKind::Trapezoidal) {
        const TrapezoidState motion = evaluate_trapezoid(profile.ramps, t);
        const Real sign = DQ < 0.0 ? -1.0 : 1.0;
        state.q = profile.q_initial + sign * motion.s;
        state.qd = sign * motion.v;
        state.qdd = sign * motion.a;
    } else {
        const ShapeState shape = evaluate_shape(profile.kind, t / T);
        state.q = profile.q_initial + DQ * shape.s;
        state.qd = DQ / T * shape.ds;
        state.qdd = DQ / (T * T) * shape.dds;
        state.qddd = DQ / (T * T * T) * shape.ddds;
    }
    if (t == T) state.q = profile.q_final;
    return state;
}

ProfilePeaks make_profile_peaks(const Profile& profile) {
    ProfilePeaks peaks;
    const Real T = profile.duration;
    if (T == 0.0) return peaks;
    if (profile.kind == ProfileKind::Trapezoidal) {
        peaks.velocity = profile.ramps.V;
        peaks.acceleration = profile.ramps.A;
        peaks.deceleration = profile.ramps.D;
        return peaks;
    }
    const Real S = abs(profile.displacement);
    const ShapeExtrema extrema = make_shape_extrema(profile.kind);
    peaks.velocity = extrema.velocity * S / T;
    peaks.acceleration = extrema.acceleration * S / (T * T);
    peaks.deceleration = extrema.deceleration * S / (T * T);
    return peaks;
}

}  // namespace robomech
