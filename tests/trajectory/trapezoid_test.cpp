// SPDX-License-Identifier: MIT
// The trapezoid: the three cases worked by hand on the course robot's joint 2, each case
// recognised on both sides of its boundary with T continuous across it, and the minimum-power
// ramps of a stretched trapezoid (t_a = T/3 when a = d; the feasible point nearest to it).
#include "trajectory/trapezoid.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "trajectory_checks.hpp"

using namespace robomech;
using robomech::kTrajectoryExactTol;
using robomech::kTrajectoryLimitTol;

namespace {

// Joint 2 of the course robot: 0.5 m/s, 1 m/s², a = d.
const JointLimits kJoint2{0.0, 1.0, 0.5, 1.0, 1.0};

bool near(double actual, double expected, double tol = kTrajectoryExactTol) {
    return std::abs(actual - expected) <= tol * std::max(1.0, std::abs(expected));
}

// The motion covers S: the ramps' geometry closes.
double covered(const TrapezoidRamps& r) { return r.V * (0.5 * r.t_a + r.t_c + 0.5 * r.t_d); }

}  // namespace

TEST_CASE("The three trapezoid cases worked by hand on joint 2", "[trapezoid]") {
    // S_lim = v²/2·(1/a + 1/d) = 0.25·... = 0.25 m.
    CHECK(near(make_limiting_displacement(kJoint2), 0.25));
    // Case 1, S = 0.8 m: T = S/v + v/a = 1.6 + 0.5 = 2.1 s, cruise 1.1 s at 0.5 m/s.
    const TrapezoidRamps one = plan_trapezoid_minimum_time(0.8, kJoint2);
    CHECK(classify_trapezoid(0.8, kJoint2) == TrapezoidCase::CruiseReached);
    CHECK(near(one.T, 2.1));
    CHECK(near(one.t_a, 0.5));
    CHECK(near(one.t_c, 1.1));
    CHECK(near(one.V, 0.5));
    // Case 2, S = 0.2 m: T = 2·sqrt(S/a) = 0.894427191 s, V = sqrt(S·a) = 0.4472 m/s.
    const TrapezoidRamps two = plan_trapezoid_minimum_time(0.2, kJoint2);
    CHECK(classify_trapezoid(0.2, kJoint2) == TrapezoidCase::Triangular);
    CHECK(near(two.T, 2.0 * std::sqrt(0.2)));
    CHECK(near(two.V, std::sqrt(0.2)));
    CHECK(two.t_c == 0.0);
    // A = 4S/T² for a triangle of duration T (the notes print 2S/T²).
    CHECK(near(two.A, 4.0 * 0.2 / (two.T * two.T)));
    // Case 3, S = 0.25 m: T = 2v/a = 1 s, the cruise shrinks to nothing.
    const TrapezoidRamps three = plan_trapezoid_minimum_time(0.25, kJoint2);
    CHECK(classify_trapezoid(0.25, kJoint2) == TrapezoidCase::Borderline);
    CHECK(near(three.T, 1.0));
    CHECK(three.t_c == 0.0);
    // Separate rates, v = 0.5, a = 1, d = 2: S_lim = 0.1875 m; S = 1 m gives t_a = 0.5 s,
    // t_d = 0.25 s, cruise 1.625 s, T = 2.375 s.
    const JointLimits unequal{0.0, 1.0, 0.5, 1.0, 2.0};
    CHECK(near(make_limiting_displacement(unequal), 0.1875));
    const TrapezoidRamps apart = plan_trapezoid_minimum_time(1.0, unequal);
    CHECK(near(apart.t_a, 0.5));
    CHECK(near(apart.t_d, 0.25));
    CHECK(near(apart.t_c, 1.625));
    CHECK(near(apart.T, 2.375));
}

TEST_CASE("Each trapezoid case is recognised at its boundary", "[trapezoid]") {
    test::RandomStates random(511);
    for (int k = 0; k < 2000; ++k) {
        const test::RandomMotion m = test::random_motion(random);
        const double S_lim = make_limiting_displacement(m.limits);
        const double tiny = 1e-9;  // far above the borderline tolerance, far below anything else
        CAPTURE(k, m.limits.v_max, m.limits.a_max, m.limits.d_max, S_lim);
        CHECK(classify_trapezoid(S_lim, m.limits) == TrapezoidCase::Borderline);
        CHECK(classify_trapezoid(S_lim * (1.0 + 0.5 * kBorderlineRelativeTol), m.limits) ==
              TrapezoidCase::Borderline);
        CHECK(classify_trapezoid(S_lim * (1.0 - 0.5 * kBorderlineRelativeTol), m.limits) ==
              TrapezoidCase::Borderline);
        CHECK(classify_trapezoid(S_lim * (1.0 + tiny), m.limits) == TrapezoidCase::CruiseReached);
        CHECK(classify_trapezoid(S_lim * (1.0 - tiny), m.limits) == TrapezoidCase::Triangular);
        // T is continuous across the boundary and equals v(1/a + 1/d) on it.
        const double T_border = m.limits.v_max * (1.0 / m.limits.a_max + 1.0 / m.limits.d_max);
        CHECK(near(make_trapezoid_minimum_time(S_lim, m.limits), T_border));
        const double above = make_trapezoid_minimum_time(S_lim * (1.0 + tiny), m.limits);
        const double below = make_trapezoid_minimum_time(S_lim * (1.0 - tiny), m.limits);
        CHECK(above > T_border * (1.0 - kTrajectoryExactTol));
        CHECK(below < T_border * (1.0 + kTrajectoryExactTol));
        CHECK(std::abs(above - below) <= 2.0 * tiny * T_border);
        // Only case 1 (and 3) reach v_max.
        CHECK(plan_trapezoid_minimum_time(S_lim * (1.0 + tiny), m.limits).V == m.limits.v_max);
        CHECK(plan_trapezoid_minimum_time(S_lim * (1.0 - tiny), m.limits).V < m.limits.v_max);
    }
}

TEST_CASE("Minimum-time trapezoids close their geometry and use their rates", "[trapezoid]") {
    test::RandomStates random(512);
    for (int k = 0; k < 2000; ++k) {
        const test::RandomMotion m = test::random_motion(random);
        const double S = std::abs(m.displacement);
        const TrapezoidRamps r = plan_trapezoid_minimum_time(S, m.limits);
        CAPTURE(k, S, m.limits.v_max, m.limits.a_max, m.limits.d_max, r.t_a, r.t_c, r.t_d);
        CHECK(near(covered(r), S));
        CHECK(near(r.t_a + r.t_c + r.t_d, r.T));
        CHECK(r.A == m.limits.a_max);
        CHECK(r.D == m.limits.d_max);
        CHECK(r.V <= m.limits.v_max);
        CHECK(near(r.V, r.A * r.t_a));
        CHECK(near(r.V, r.D * r.t_d));
        CHECK(evaluate_trapezoid(r, r.T).s == S);
    }
}

TEST_CASE("With a = d and a long T the ramps are T/3 each: the minimum of A·V", "[trapezoid]") {
    // S = 0.2 m in T = 3 s: t_a = t_d = 1 s, V = 3S/(2T) = 0.1 m/s, A = 9S/(2T²) = 0.1 m/s².
    const TrapezoidRamps r = plan_trapezoid_with_duration(0.2, kJoint2, 3.0);
    CHECK(r.choice == RampChoice::MinimumPower);
    CHECK(near(r.t_a, 1.0));
    CHECK(near(r.t_d, 1.0));
    CHECK(near(r.V, 0.1));
    CHECK(near(r.A, 0.1));
    CHECK(near(r.D, 0.1));
}

TEST_CASE("Stretched trapezoids take the feasible ramps nearest to minimum power", "[trapezoid]") {
    test::RandomStates random(513);
    int counts[4] = {0, 0, 0, 0};
    for (int k = 0; k < 3000; ++k) {
        const test::RandomMotion m = test::random_motion(random);
        const JointLimits& L = m.limits;
        const double S = std::abs(m.displacement);
        const double T_min = make_trapezoid_minimum_time(S, L);
        const double T = T_min * std::exp(random.uniform(0.0, std::log(3.0)));
        const TrapezoidRamps r = plan_trapezoid_with_duration(S, L, T);
        ++counts[static_cast<int>(r.choice)];
        const double rho = r.t_a + r.t_d;
        CAPTURE(k, S, L.v_max, L.a_max, L.d_max, T_min, T, rho, r.V, r.A, r.D,
                ramp_choice_name(r.choice));
        // It is the motion asked for, within the joint's limits.
        CHECK(r.T == T);
        CHECK(near(covered(r), S));
        CHECK(near(r.t_a + r.t_c + r.t_d, T));
        CHECK(r.V <= L.v_max * (1.0 + kTrajectoryLimitTol));
        CHECK(r.A <= L.a_max * (1.0 + kTrajectoryLimitTol));
        CHECK(r.D <= L.d_max * (1.0 + kTrajectoryLimitTol));
        // Both ramps use the same share of their own limit, so t_a : t_d = d : a.
        CHECK(near(r.A / L.a_max, r.D / L.d_max, 1e-12));
        // Minimum power: no feasible ρ on a fine grid gives a smaller A·V.
        const double power = r.A * r.V;
        for (int g = 1; g < 400; ++g) {
            const double other = T * g / 400.0;
            const double V = S / (T - 0.5 * other);
            const double t_a = other * L.d_max / (L.a_max + L.d_max);
            const double A = V / t_a;
            if (V > L.v_max || A > L.a_max) continue;
            CHECK(A * V >= power * (1.0 - kTrajectoryExactTol));
        }
        // Nearest to 2T/3: either it is 2T/3, or the limit it stops at is reached.
        switch (r.choice) {
            case RampChoice::MinimumPower:
                CHECK(near(rho, 2.0 * T / 3.0));
                break;
            case RampChoice::VelocityLimit:
                CHECK(rho < 2.0 * T / 3.0);
                CHECK(near(r.V, L.v_max, 1e-12));
                break;
            case RampChoice::AccelerationLimit:
                CHECK(rho > 2.0 * T / 3.0);
                CHECK(near(r.A, L.a_max, 1e-12));
                break;
            case RampChoice::MinimumTime:
                FAIL("a stretched trapezoid is never minimum-time");
        }
    }
    // Each choice was exercised.
    CAPTURE(counts[1], counts[2], counts[3]);
    CHECK(counts[1] > 100);
    CHECK(counts[2] > 100);
    CHECK(counts[3] > 100);
}

TEST_CASE("At T = T_min the stretched trapezoid is the minimum-time one", "[trapezoid]") {
    test::RandomStates random(514);
    for (int k = 0; k < 2000; ++k) {
        const test::RandomMotion m = test::random_motion(random);
        const double S = std::abs(m.displacement);
        const TrapezoidRamps fastest = plan_trapezoid_minimum_time(S, m.limits);
        const TrapezoidRamps stretched = plan_trapezoid_with_duration(S, m.limits, fastest.T);
        CAPTURE(k, S, m.limits.v_max, m.limits.a_max, m.limits.d_max, fastest.T);
        CHECK(near(stretched.t_a, fastest.t_a, 1e-6));
        CHECK(near(stretched.t_d, fastest.t_d, 1e-6));
        CHECK(near(stretched.V, fastest.V, 1e-6));
        CHECK(stretched.V <= m.limits.v_max * (1.0 + kTrajectoryLimitTol));
        CHECK(stretched.A <= m.limits.a_max * (1.0 + kTrajectoryLimitTol));
    }
}
