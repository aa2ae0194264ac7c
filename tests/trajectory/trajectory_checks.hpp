// SPDX-License-Identifier: MIT
// What the trajectory tests share (their tolerances are the published ones, math/tolerances.hpp):
// random joint limits and displacements drawn from the seeded RandomStates, central differences
// and Gauss-Legendre quadrature of a profile.
#pragma once

#include <array>
#include <cmath>

#include "math/tolerances.hpp"
#include "model/robot.hpp"
#include "support/random_states.hpp"
#include "trajectory/profile.hpp"

namespace robomech::test {

// kTrajectoryLimitTol, kTrajectoryExactTol, kTrajectoryQuadratureTol: math/tolerances.hpp.
// Central differences on a profile use the step kTrajectoryDifferenceStep·T and are compared
// with the published kFiniteDifferenceTol relative to the derivative's peak.
constexpr double kTrajectoryDifferenceStep = 1e-5;

struct RandomMotion {
    JointLimits limits;
    double q_initial = 0.0;
    double displacement = 0.0;
};

// Limits over three decades, d = a half of the time; |DQ| log-uniform in [1e-3, 10] with either
// sign (the trapezoid falls in case 1 and case 2 about equally).
inline RandomMotion random_motion(RandomStates& random) {
    RandomMotion motion;
    motion.limits.v_max = std::exp(random.uniform(std::log(0.05), std::log(5.0)));
    motion.limits.a_max = std::exp(random.uniform(std::log(0.05), std::log(10.0)));
    motion.limits.d_max = random.uniform(0.0, 1.0) < 0.5
                              ? motion.limits.a_max
                              : std::exp(random.uniform(std::log(0.05), std::log(10.0)));
    motion.limits.q_min = -1e9;
    motion.limits.q_max = 1e9;
    motion.q_initial = random.uniform(-1.0, 1.0);
    const double S = std::exp(random.uniform(std::log(1e-3), std::log(10.0)));
    motion.displacement = random.uniform(0.0, 1.0) < 0.5 ? S : -S;
    return motion;
}

struct Differences {
    double velocity = 0.0;      // (q(t+h) − q(t−h))/2h
    double acceleration = 0.0;  // from q̇
    double jerk = 0.0;          // from q̈
};

inline Differences central_differences(const Profile& profile, double t, double h) {
    const ProfileState before = evaluate_profile(profile, t - h);
    const ProfileState after = evaluate_profile(profile, t + h);
    return {(after.q - before.q) / (2.0 * h), (after.qd - before.qd) / (2.0 * h),
            (after.qdd - before.qdd) / (2.0 * h)};
}

// ∫₀ᵀ q̇ dt, panel by panel (the trapezoid's switches are panel edges, so each panel is smooth).
inline double integrate_velocity(const Profile& profile) {
    static const std::array<double, 5> x = {0.0, -0.5384693101056831, 0.5384693101056831,
                                            -0.9061798459386640, 0.9061798459386640};
    static const std::array<double, 5> w = {0.5688888888888889, 0.4786286704993665,
                                            0.4786286704993665, 0.2369268850561891,
                                            0.2369268850561891};
    const double T = profile.duration;
    std::array<double, 4> edges = {0.0, T, T, T};
    if (profile.kind == ProfileKind::Trapezoidal)
        edges = {0.0, profile.ramps.t_a, profile.ramps.t_a + profile.ramps.t_c, T};
    const auto gauss = [&](double lo, double hi) {
        const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        double sum = 0.0;
        for (int k = 0; k < 5; ++k)
            sum += half * w[k] * evaluate_profile(profile, mid + half * x[k]).qd;
        return sum;
    };
    // 64 panels per piece; the end panels are graded geometrically (16 halvings) towards the
    // piece's ends, where the asymmetric law's q̇ ~ τ² − 2τ^(5/2) is not smooth.
    constexpr int kPanels = 64, kHalvings = 16;
    double sum = 0.0;
    for (int piece = 0; piece < 3; ++piece) {
        const double lo = edges[piece], hi = edges[piece + 1];
        const double width = (hi - lo) / kPanels;
        for (int p = 1; p < kPanels - 1; ++p) sum += gauss(lo + p * width, lo + (p + 1) * width);
        double inner = width;
        for (int h = 0; h < kHalvings; ++h, inner *= 0.5) {
            sum += gauss(lo + 0.5 * inner, lo + inner) + gauss(hi - inner, hi - 0.5 * inner);
        }
        sum += gauss(lo, lo + inner) + gauss(hi - inner, hi);
    }
    return sum;
}

}  // namespace robomech::test
