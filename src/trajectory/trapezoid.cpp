// SPDX-License-Identifier: MIT
#include "trajectory/trapezoid.hpp"

#include <algorithm>
#include <cmath>

namespace robomech {

Real make_limiting_displacement(const JointLimits& limits) {
    return 0.5 * limits.v_max * limits.v_max * (1.0 / limits.a_max + 1.0 / limits.d_max);
}

TrapezoidCase classify_trapezoid(Real S, const JointLimits& limits) {
    const Real S_lim = make_limiting_displacement(limits);
    if (abs(S - S_lim) <= kBorderlineRelativeTol * S_lim) return TrapezoidCase::Borderline;
    return S > S_lim ? TrapezoidCase::CruiseReached : TrapezoidCase::Triangular;
}

Real make_trapezoid_minimum_time(Real S, const JointLimits& limits) {
    return plan_trapezoid_minimum_time(S, limits).T;
}

TrapezoidRamps plan_trapezoid_minimum_time(Real S, const JointLimits& limits) {
    TrapezoidRamps ramps;
    ramps.S = S;
    ramps.choice = RampChoice::MinimumTime;
    if (S == 0.0) return ramps;  // a rest of zero length
    const Real rates = 1.0 / limits.a_max + 1.0 / limits.d_max;
    const Real S_lim = make_limiting_displacement(limits);
    // The borderline case is computed by whichever formula fits the actual S, so the motion
    // covers S exactly; both give T = v_max·(1/a + 1/d) at S = S_lim.
    ramps.V = S >= S_lim ? limits.v_max : sqrt(2.0 * S / rates);
    ramps.A = limits.a_max;
    ramps.D = limits.d_max;
    ramps.t_a = ramps.V / limits.a_max;
    ramps.t_d = ramps.V / limits.d_max;
    ramps.t_c = S >= S_lim ? (S - S_lim) / limits.v_max : 0.0;
    ramps.T = ramps.t_a + ramps.t_c + ramps.t_d;
    return ramps;
}

TrapezoidRamps plan_trapezoid_with_duration(Real S, const JointLimits& limits, Real T) {
    // The ramps take ρ = t_a + t_d, split t_a = ρ·d/(a + d), t_d = ρ·a/(a + d), so A/a = D/d:
    //   V = S/(T − ρ/2),   A/a = D/d = c/(ρ(T − ρ/2)),   c = S(1/a + 1/d),
    //   A·V ∝ 1/(ρ(T − ρ/2)²), smallest at ρ = 2T/3,
    //   V <= v_max  ⇔ ρ <= ρ_v = 2(T − S/v_max),
    //   A <= a_max  ⇔ ρ >= ρ_a = T − sqrt(T² − 2c) = 2c/(T + sqrt(T² − 2c)).
    if (T == 0.0) return plan_trapezoid_minimum_time(S, limits);  // S = 0: a rest of zero length
    TrapezoidRamps ramps;
    ramps.S = S;
    ramps.T = T;
    const Real c = S * (1.0 / limits.a_max + 1.0 / limits.d_max);
    const Real rho_power = 2.0 * T / 3.0;
    const Real rho_a = 2.0 * c / (T + sqrt(std::max(Real(0.0), T * T - 2.0 * c)));
    const Real rho_v = std::min(T, 2.0 * (T - S / limits.v_max));
    Real rho = rho_power;
    ramps.choice = RampChoice::MinimumPower;
    if (rho < rho_a) {
        rho = rho_a;
        ramps.choice = RampChoice::AccelerationLimit;
    }
    if (rho > rho_v) {  // checked last: at T = T_min by rounding ρ_a may exceed ρ_v by an ulp
        rho = rho_v;
        ramps.choice = RampChoice::VelocityLimit;
    }
    const Real share_a = limits.d_max / (limits.a_max + limits.d_max);
    ramps.t_a = rho * share_a;
    ramps.t_d = rho - ramps.t_a;
    ramps.t_c = T - rho;
    ramps.V = S / (T - 0.5 * rho);
    ramps.A = ramps.V / ramps.t_a;
    ramps.D = ramps.V / ramps.t_d;
    return ramps;
}

TrapezoidState evaluate_trapezoid(const TrapezoidRamps& ramps, Real t) {
    TrapezoidState state;
    if (t <= ramps.t_a) {
        state.s = 0.5 * ramps.A * t * t;
        state.v = ramps.A * t;
        state.a = ramps.A;
    } else if (t <= ramps.t_a + ramps.t_c) {
        state.s = 0.5 * ramps.V * ramps.t_a + ramps.V * (t - ramps.t_a);
        state.v = ramps.V;
        state.a = 0.0;
    } else {
        const Real left = std::max(Real(0.0), ramps.T - t);
        state.s = ramps.S - 0.5 * ramps.D * left * left;
        state.v = ramps.D * left;
        state.a = -ramps.D;
    }
    return state;
}

const char* trapezoid_case_name(TrapezoidCase trapezoid_case) {
    switch (trapezoid_case) {
        case TrapezoidCase::CruiseReached:
            return "case 1 (v_max reached)";
        case TrapezoidCase::Triangular:
            return "case 2 (triangular)";
        case TrapezoidCase::Borderline:
            return "case 3 (borderline)";
    }
    return "?";
}

const char* ramp_choice_name(RampChoice choice) {
    switch (choice) {
        case RampChoice::MinimumTime:
            return "minimum time";
        case RampChoice::MinimumPower:
            return "minimum power (ramps 2T/3)";
        case RampChoice::VelocityLimit:
            return "ramps shortened to keep v_max";
        case RampChoice::AccelerationLimit:
            return "ramps lengthened to keep a_max, d_max";
    }
    return "?";
}

}  // namespace robomech
