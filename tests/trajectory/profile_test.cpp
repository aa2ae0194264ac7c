// SPDX-License-Identifier: MIT
// Every profile over thousands of random (DQ, limits): exact boundary values, peaks within the
// limits with one limit reached at the minimum time, q̇, q̈ and jerk the derivatives of q, q̇ and
// q̈ (central differences), ∫q̇ dt = DQ, mirroring, rest motions and rejected input.
#include "trajectory/profile.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "trajectory_checks.hpp"

using namespace robomech;
using Catch::Matchers::Contains;
using robomech::kFiniteDifferenceTol;
using robomech::kTrajectoryExactTol;
using robomech::kTrajectoryLimitTol;

namespace {

constexpr int kRandomMotions = 2000;

double relative_gap(double a, double b) {
    return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

// The acceleration at t = 0 and t = T from inside the motion, from the law's own description:
// zero for every law but the trapezoid (A, −D) and the cubic (±6·DQ/T²).
double expected_start_acceleration(const Profile& p) {
    const double sign = p.displacement < 0.0 ? -1.0 : 1.0;
    if (p.kind == ProfileKind::Trapezoidal) return sign * p.ramps.A;
    if (p.kind == ProfileKind::Cubic) return 6.0 * p.displacement / (p.duration * p.duration);
    return 0.0;
}
double expected_end_acceleration(const Profile& p) {
    const double sign = p.displacement < 0.0 ? -1.0 : 1.0;
    if (p.kind == ProfileKind::Trapezoidal) return -sign * p.ramps.D;
    if (p.kind == ProfileKind::Cubic) return -6.0 * p.displacement / (p.duration * p.duration);
    return 0.0;
}

// True when [t − 3h, t + 3h] holds a switch of the trapezoid (its derivatives jump there).
bool near_switch(const Profile& p, double t, double h) {
    if (p.kind != ProfileKind::Trapezoidal) return false;
    const double switches[2] = {p.ramps.t_a, p.ramps.t_a + p.ramps.t_c};
    for (const double s : switches)
        if (std::abs(t - s) < 3.0 * h) return true;
    return false;
}

}  // namespace

TEST_CASE("Every profile starts and ends exactly at rest where its law says", "[profile]") {
    for (const ProfileKind kind : all_profile_kinds()) {
        test::RandomStates random(501);
        for (int k = 0; k < kRandomMotions; ++k) {
            const test::RandomMotion m = test::random_motion(random);
            const Profile p = plan_minimum_time(kind, m.q_initial, m.q_initial + m.displacement,
                                                m.limits, "joint 1");
            const ProfileState start = evaluate_profile(p, 0.0);
            const ProfileState end = evaluate_profile(p, p.duration);
            CAPTURE(profile_kind_name(kind), k, m.displacement, m.limits.v_max, m.limits.a_max,
                    m.limits.d_max, p.duration);
            REQUIRE(p.duration > 0.0);
            CHECK(start.q == m.q_initial);
            CHECK(end.q == p.q_final);
            CHECK(start.qd == 0.0);
            CHECK(end.qd == 0.0);
            // Zero where the law says zero, bit for bit; the jumps of the trapezoid and the
            // cubic to rounding.
            const double scale = std::abs(m.displacement) / (p.duration * p.duration);
            const double start_qdd = expected_start_acceleration(p);
            const double end_qdd = expected_end_acceleration(p);
            if (start_qdd == 0.0) CHECK(start.qdd == 0.0);
            if (end_qdd == 0.0) CHECK(end.qdd == 0.0);
            CHECK(std::abs(start.qdd - start_qdd) <= kTrajectoryExactTol * scale);
            CHECK(std::abs(end.qdd - end_qdd) <= kTrajectoryExactTol * scale);
            // Before and after: rest.
            const ProfileState before = evaluate_profile(p, -0.1 * p.duration);
            const ProfileState after = evaluate_profile(p, 1.1 * p.duration);
            CHECK(before.q == m.q_initial);
            CHECK(after.q == p.q_final);
            CHECK((before.qd == 0.0 && before.qdd == 0.0 && before.qddd == 0.0));
            CHECK((after.qd == 0.0 && after.qdd == 0.0 && after.qddd == 0.0));
        }
    }
}

TEST_CASE("The septic starts and ends with zero jerk, the others with their own jerk",
          "[profile]") {
    const JointLimits limits{-10, 10, 0.5, 1.0, 1.0};
    const double DQ = 0.7;
    for (const ProfileKind kind : all_profile_kinds()) {
        const Profile p = plan_minimum_time(kind, 0.1, 0.1 + DQ, limits, "joint 1");
        const double T = p.duration, unit = DQ / (T * T * T);
        const double start = evaluate_profile(p, 0.0).qddd, end = evaluate_profile(p, T).qddd;
        CAPTURE(profile_kind_name(kind), start, end, unit);
        switch (kind) {
            case ProfileKind::Septic:
                CHECK((start == 0.0 && end == 0.0));
                break;
            case ProfileKind::Quintic:
                CHECK(relative_gap(start, 60 * unit) < 1e-14);
                break;
            case ProfileKind::Asymmetric:
                CHECK(relative_gap(start, 168 * unit) < 1e-14);
                CHECK(relative_gap(end, 42 * unit) < 1e-14);
                break;
            case ProfileKind::Cubic:
                CHECK(relative_gap(start, -12 * unit) < 1e-14);
                break;
            case ProfileKind::Cycloidal:
                CHECK(relative_gap(start, 4.0 * kPi * kPi * unit) < 1e-14);
                break;
            case ProfileKind::Trapezoidal:
                CHECK((start == 0.0 && end == 0.0));
                break;
        }
    }
}

TEST_CASE("At its minimum time a profile stays within its limits and reaches one", "[profile]") {
    for (const ProfileKind kind : all_profile_kinds()) {
        test::RandomStates random(502);
        for (int k = 0; k < kRandomMotions; ++k) {
            const test::RandomMotion m = test::random_motion(random);
            const Profile p = plan_minimum_time(kind, m.q_initial, m.q_initial + m.displacement,
                                                m.limits, "joint 1");
            const ProfilePeaks peaks = make_profile_peaks(p);
            const double v = peaks.velocity / m.limits.v_max;
            const double a = peaks.acceleration / m.limits.a_max;
            const double d = peaks.deceleration / m.limits.d_max;
            CAPTURE(profile_kind_name(kind), k, m.displacement, m.limits.v_max, m.limits.a_max,
                    m.limits.d_max, v, a, d);
            CHECK(std::max({v, a, d}) <= 1.0 + kTrajectoryLimitTol);
            CHECK(std::max({v, a, d}) >= 1.0 - kTrajectoryLimitTol);
            // The analytic peaks are the sampled ones: never exceeded, and met on a fine grid.
            ProfilePeaks sampled;
            const int n = 2000;
            const double sign = m.displacement < 0.0 ? -1.0 : 1.0;
            // The grid, and the trapezoid's switches, where its triangular peak is a corner.
            std::vector<double> times = {p.ramps.t_a, p.ramps.t_a + p.ramps.t_c};
            for (int s = 0; s <= n; ++s) times.push_back(s == n ? p.duration : p.duration * s / n);
            for (const double t : times) {
                const ProfileState state = evaluate_profile(p, t);
                sampled.velocity = std::max(sampled.velocity, std::abs(state.qd));
                sampled.acceleration = std::max(sampled.acceleration, sign * state.qdd);
                sampled.deceleration = std::max(sampled.deceleration, -sign * state.qdd);
            }
            CHECK(sampled.velocity <= peaks.velocity * (1.0 + kTrajectoryExactTol));
            CHECK(sampled.acceleration <= peaks.acceleration * (1.0 + kTrajectoryExactTol));
            CHECK(sampled.deceleration <= peaks.deceleration * (1.0 + kTrajectoryExactTol));
            // Grid of 2000 steps: a smooth peak is missed by at most ~(1/4000)²·|s'''/s'| < 1e-5.
            CHECK(sampled.velocity >= peaks.velocity * (1.0 - 1e-5));
            CHECK(sampled.acceleration >= peaks.acceleration * (1.0 - 1e-5));
            CHECK(sampled.deceleration >= peaks.deceleration * (1.0 - 1e-5));
        }
    }
}

TEST_CASE("The minimum time is the largest of T_v, T_a and T_d", "[profile]") {
    // A quintic over 1 m with v_max = 0.5 m/s, a_max = 1 m/s²: T_v = 15/8·1/0.5 = 3.75 s,
    // T_a = sqrt(10/√3) = 2.4028 s, so the velocity sets T.
    const JointLimits limits{-10, 10, 0.5, 1.0, 1.0};
    const MinimumTime quintic = make_minimum_time(ProfileKind::Quintic, 1.0, limits, "joint 1");
    CHECK(quintic.T == Approx(3.75).epsilon(1e-15));
    CHECK(quintic.timing_case == TimingCase::VelocityLimit);
    // A short move is acceleration-limited: 0.01 m, T_a = sqrt(10/√3·0.01) = 0.24028 s.
    const MinimumTime short_move = make_minimum_time(ProfileKind::Quintic, -0.01, limits, "j");
    CHECK(short_move.T == Approx(std::sqrt(10.0 / std::sqrt(3.0) * 0.01)).epsilon(1e-15));
    CHECK(short_move.timing_case == TimingCase::AccelerationLimit);
    // The asymmetric law slows down more gently than it speeds up: with d_max = a_max/2 the
    // deceleration sets T (c_d/d = 5.0486/0.5 > c_a/a = 6.4705/1).
    const JointLimits soft_stop{-10, 10, 50.0, 1.0, 0.5};
    const MinimumTime asymmetric =
        make_minimum_time(ProfileKind::Asymmetric, 0.3, soft_stop, "joint 1");
    CHECK(asymmetric.timing_case == TimingCase::DecelerationLimit);
    CHECK(asymmetric.T == Approx(std::sqrt(5.048584945096721 * 0.3 / 0.5)).epsilon(1e-14));
}

TEST_CASE("Velocity, acceleration and jerk are the derivatives of the profile", "[profile]") {
    for (const ProfileKind kind : all_profile_kinds()) {
        test::RandomStates random(503);
        double worst = 0.0;
        for (int k = 0; k < kRandomMotions / 2; ++k) {
            const test::RandomMotion m = test::random_motion(random);
            const double stretch = random.uniform(0.0, 1.0) < 0.5 ? 1.0 : random.uniform(1.0, 3.0);
            const double T_min = make_minimum_time(kind, m.displacement, m.limits, "j").T;
            const Profile p = plan_with_duration(kind, m.q_initial, m.q_initial + m.displacement,
                                                 m.limits, stretch * T_min, "joint 1");
            const ProfilePeaks peaks = make_profile_peaks(p);
            const double T = p.duration, h = test::kTrajectoryDifferenceStep * T;
            const double S = std::abs(m.displacement);
            const double jerk_scale =
                kind == ProfileKind::Trapezoidal ? 1.0 : 168.0 * S / (T * T * T);
            for (int s = 0; s < 10; ++s) {
                // τ in [0.01, 0.99]: the asymmetric law's jerk has an infinite slope at τ = 0.
                const double t = T * random.uniform(0.01, 0.99);
                if (near_switch(p, t, h)) continue;
                const ProfileState state = evaluate_profile(p, t);
                const test::Differences fd = test::central_differences(p, t, h);
                const double ev = std::abs(fd.velocity - state.qd) / peaks.velocity;
                const double ea = std::abs(fd.acceleration - state.qdd) /
                                  std::max(peaks.acceleration, peaks.deceleration);
                const double ej = std::abs(fd.jerk - state.qddd) / jerk_scale;
                CAPTURE(profile_kind_name(kind), k, s, m.displacement, m.q_initial, T, t, ev, ea,
                        ej);
                CHECK(ev < kFiniteDifferenceTol);
                CHECK(ea < kFiniteDifferenceTol);
                CHECK(ej < kFiniteDifferenceTol);
                worst = std::max({worst, ev, ea, ej});
            }
        }
        CAPTURE(profile_kind_name(kind), worst);
        CHECK(worst > 0.0);  // the differences were really taken
    }
}

TEST_CASE("The velocity integrates to the displacement", "[profile]") {
    for (const ProfileKind kind : all_profile_kinds()) {
        test::RandomStates random(504);
        for (int k = 0; k < kRandomMotions / 4; ++k) {
            const test::RandomMotion m = test::random_motion(random);
            const double T_min = make_minimum_time(kind, m.displacement, m.limits, "j").T;
            const Profile p = plan_with_duration(kind, m.q_initial, m.q_initial + m.displacement,
                                                 m.limits, T_min * random.uniform(1.0, 2.0), "j");
            const double integral = test::integrate_velocity(p);
            CAPTURE(profile_kind_name(kind), k, m.displacement, p.duration, integral);
            CHECK(std::abs(integral - m.displacement) <=
                  robomech::kTrajectoryQuadratureTol * std::abs(m.displacement));
        }
    }
}

TEST_CASE("A negative displacement mirrors the motion", "[profile]") {
    for (const ProfileKind kind : all_profile_kinds()) {
        test::RandomStates random(505);
        for (int k = 0; k < 200; ++k) {
            test::RandomMotion m = test::random_motion(random);
            const double S = std::abs(m.displacement);
            const Profile forward = plan_minimum_time(kind, 0.0, S, m.limits, "j");
            const Profile backward = plan_minimum_time(kind, 0.0, -S, m.limits, "j");
            REQUIRE(forward.duration == backward.duration);
            for (int s = 0; s <= 20; ++s) {
                const double t = forward.duration * s / 20.0;
                const ProfileState f = evaluate_profile(forward, t);
                const ProfileState b = evaluate_profile(backward, t);
                CAPTURE(profile_kind_name(kind), k, S, t);
                CHECK(b.q == -f.q);
                CHECK(b.qd == -f.qd);
                CHECK(b.qdd == -f.qdd);
                CHECK(b.qddd == -f.qddd);
            }
        }
    }
}

TEST_CASE("A zero displacement is a rest, never NaN", "[profile]") {
    const JointLimits limits{-1, 1, 0.5, 1.0, 2.0};
    for (const ProfileKind kind : all_profile_kinds()) {
        CAPTURE(profile_kind_name(kind));
        const Profile instant = plan_minimum_time(kind, 0.25, 0.25, limits, "joint 1");
        CHECK(instant.duration == 0.0);
        CHECK(make_minimum_time(kind, 0.0, limits, "joint 1").timing_case == TimingCase::Rest);
        const Profile held = plan_with_duration(kind, 0.25, 0.25, limits, 2.0, "joint 1");
        CHECK(held.duration == 2.0);
        for (const Profile& p : {instant, held}) {
            for (const double t : {-1.0, 0.0, 0.3, 1.0, 2.0, 3.0}) {
                const ProfileState state = evaluate_profile(p, t);
                CAPTURE(t, p.duration, state.q, state.qd, state.qdd, state.qddd);
                CHECK(state.q == 0.25);
                CHECK((state.qd == 0.0 && state.qdd == 0.0 && state.qddd == 0.0));
            }
            const ProfilePeaks peaks = make_profile_peaks(p);
            CHECK(
                (peaks.velocity == 0.0 && peaks.acceleration == 0.0 && peaks.deceleration == 0.0));
        }
    }
}

TEST_CASE("Bad limits are rejected naming the joint and the field", "[profile]") {
    const double bad_values[] = {0.0, -1.0, std::nan(""), INFINITY};
    const char* fields[] = {"v_max", "a_max", "d_max"};
    for (int f = 0; f < 3; ++f) {
        for (const double bad : bad_values) {
            JointLimits limits{-1, 1, 0.5, 1.0, 1.0};
            double* field = f == 0 ? &limits.v_max : f == 1 ? &limits.a_max : &limits.d_max;
            *field = bad;
            CAPTURE(fields[f], bad);
            for (const ProfileKind kind : all_profile_kinds()) {
                CHECK_THROWS_WITH(plan_minimum_time(kind, 0.0, 0.5, limits, "wrist roll"),
                                  Contains("joint 'wrist roll'") && Contains(fields[f]));
                CHECK_THROWS_AS(plan_with_duration(kind, 0.0, 0.5, limits, 9.0, "wrist roll"),
                                InputError);
            }
        }
    }
}

TEST_CASE("Bad values and durations are rejected naming the joint", "[profile]") {
    const JointLimits limits{-1, 1, 0.5, 1.0, 1.0};
    for (const ProfileKind kind : all_profile_kinds()) {
        CAPTURE(profile_kind_name(kind));
        CHECK_THROWS_WITH(plan_minimum_time(kind, std::nan(""), 0.5, limits, "lift"),
                          Contains("joint 'lift'") && Contains("Qin"));
        CHECK_THROWS_WITH(plan_minimum_time(kind, 0.0, INFINITY, limits, "lift"),
                          Contains("joint 'lift'") && Contains("Qfin"));
        const double T_min = make_minimum_time(kind, 0.5, limits, "lift").T;
        CHECK_THROWS_WITH(plan_with_duration(kind, 0.0, 0.5, limits, 0.99 * T_min, "lift"),
                          Contains("joint 'lift'") && Contains("minimum time"));
        CHECK_THROWS_AS(plan_with_duration(kind, 0.0, 0.5, limits, std::nan(""), "lift"),
                        InputError);
        CHECK_THROWS_AS(plan_with_duration(kind, 0.0, 0.0, limits, -1.0, "lift"), InputError);
        CHECK_NOTHROW(plan_with_duration(kind, 0.0, 0.5, limits, T_min, "lift"));
        const Profile p = plan_minimum_time(kind, 0.0, 0.5, limits, "lift");
        CHECK_THROWS_AS(evaluate_profile(p, std::nan("")), InputError);
    }
}

TEST_CASE("Profile kinds have the lesson's names and unknown names are refused", "[profile]") {
    const char* names[] = {"trapezoidal", "quintic", "asymmetric", "cubic", "cycloidal", "septic"};
    REQUIRE(all_profile_kinds().size() == 6);
    for (int k = 0; k < 6; ++k) {
        CHECK(std::string(profile_kind_name(all_profile_kinds()[k])) == names[k]);
        CHECK(parse_profile_kind(names[k], "--profile") == all_profile_kinds()[k]);
    }
    CHECK_THROWS_WITH(parse_profile_kind("trapezoid", "--profile"),
                      Contains("--profile") && Contains("'trapezoid'") &&
                          Contains("trapezoidal|quintic|asymmetric|cubic|cycloidal|septic"));
}
