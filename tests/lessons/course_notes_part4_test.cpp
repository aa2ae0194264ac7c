// SPDX-License-Identifier: MIT
// The transcribed Part 4 formulas: each slip really differs from the right value at the example
// the lesson shows, each formula marked right agrees with it everywhere in its domain, and the
// right value (worked by hand in src/lesson/course_notes_part4.cpp) is the library's, so the notes,
// the transcription and the library are checked against each other.
#include "lesson/course_notes_part4.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "symbolic/radicals.hpp"
#include "trajectory/asymmetric.hpp"
#include "trajectory/polynomial.hpp"
#include "trajectory/profile.hpp"
#include "trajectory/trajectory_checks.hpp"
#include "trajectory/trapezoid.hpp"

using namespace robomech;
using robomech::kTrajectoryExactTol;

namespace {

JointLimits limits_of(const Part4Example& e) { return {-1e9, 1e9, e.v_max, e.a_max, e.d_max}; }

// The library's value of each quantity, at an example inside the quantity's domain.
double library_value(Part4Quantity quantity, const Part4Example& e) {
    const JointLimits L = limits_of(e);
    switch (quantity) {
        case Part4Quantity::LimitingDisplacement:
            return make_limiting_displacement(L);
        case Part4Quantity::RampDisplacement: {
            const TrapezoidRamps ramps = plan_trapezoid_minimum_time(e.S, L);
            return 0.5 * ramps.V * ramps.t_a;
        }
        case Part4Quantity::CruiseTime:
        case Part4Quantity::CruiseTimeEqualRates:
        case Part4Quantity::TriangularTime:
        case Part4Quantity::TriangularTimeEqualRates:
        case Part4Quantity::BorderlineTime:
        case Part4Quantity::BorderlineTimeEqualRates:
            return plan_minimum_time(ProfileKind::Trapezoidal, 0.0, e.S, L, "j").duration;
        case Part4Quantity::TriangularAcceleration:
            return make_profile_peaks(plan_minimum_time(ProfileKind::Trapezoidal, 0, e.S, L, "j"))
                .acceleration;
        case Part4Quantity::TriangularVelocity:
            return make_profile_peaks(plan_minimum_time(ProfileKind::Trapezoidal, 0, e.S, L, "j"))
                .velocity;
        case Part4Quantity::QuinticAccelerationInstant:
            return make_quintic_extrema().tau_acceleration;
        case Part4Quantity::QuinticAccelerationTime:
            return make_shape_minimum_times(make_quintic_extrema(), e.S, L).T_a;
        case Part4Quantity::QuinticVelocityTime:
            return make_shape_minimum_times(make_quintic_extrema(), e.S, L).T_v;
        case Part4Quantity::AsymmetricAccelerationInstant:
            return std::sqrt(make_asymmetric_extrema().tau_acceleration);
        case Part4Quantity::AsymmetricAccelerationTime:
            return make_shape_minimum_times(make_asymmetric_extrema(), e.S, L).T_a;
        case Part4Quantity::AsymmetricVelocityTime:
            return make_shape_minimum_times(make_asymmetric_extrema(), e.S, L).T_v;
        case Part4Quantity::QuinticVelocity:
        case Part4Quantity::QuinticAcceleration:
        case Part4Quantity::QuinticJerk:
        case Part4Quantity::AsymmetricVelocity:
        case Part4Quantity::AsymmetricAcceleration:
        case Part4Quantity::AsymmetricJerk: {
            const bool quintic = quantity == Part4Quantity::QuinticVelocity ||
                                 quantity == Part4Quantity::QuinticAcceleration ||
                                 quantity == Part4Quantity::QuinticJerk;
            const Profile p = plan_with_duration(
                quintic ? ProfileKind::Quintic : ProfileKind::Asymmetric, 0.0, e.S, L, e.T, "j");
            const ProfileState state = evaluate_profile(p, e.t);
            if (quantity == Part4Quantity::QuinticVelocity ||
                quantity == Part4Quantity::AsymmetricVelocity)
                return state.qd;
            if (quantity == Part4Quantity::QuinticAcceleration ||
                quantity == Part4Quantity::AsymmetricAcceleration)
                return state.qdd;
            return state.qddd;
        }
    }
    return NAN;
}

// A random example inside the quantity's domain (its case, a = d where the formula assumes it,
// T at the minimum time where the formula is about T_i, T >= T_min for the laws in time).
Part4Example random_example(Part4Quantity quantity, test::RandomStates& random) {
    Part4Example e;
    e.v_max = random.uniform(0.1, 3.0);
    e.a_max = random.uniform(0.1, 5.0);
    e.d_max = random.uniform(0.1, 5.0);
    switch (quantity) {
        case Part4Quantity::LimitingDisplacement:
        case Part4Quantity::CruiseTimeEqualRates:
        case Part4Quantity::TriangularTimeEqualRates:
        case Part4Quantity::BorderlineTimeEqualRates:
        case Part4Quantity::TriangularAcceleration:
        case Part4Quantity::TriangularVelocity:
            e.d_max = e.a_max;
            break;
        default:
            break;
    }
    const double S_lim = make_limiting_displacement(limits_of(e));
    e.S = random.uniform(0.01, 5.0);
    switch (quantity) {
        case Part4Quantity::RampDisplacement:
        case Part4Quantity::CruiseTime:
        case Part4Quantity::CruiseTimeEqualRates:
            e.S = S_lim * random.uniform(1.01, 10.0);
            break;
        case Part4Quantity::TriangularTime:
        case Part4Quantity::TriangularTimeEqualRates:
        case Part4Quantity::TriangularAcceleration:
        case Part4Quantity::TriangularVelocity:
            e.S = S_lim * random.uniform(0.01, 0.99);
            break;
        case Part4Quantity::BorderlineTime:
        case Part4Quantity::BorderlineTimeEqualRates:
            e.S = S_lim;
            break;
        default:
            break;
    }
    const JointLimits L = limits_of(e);
    e.T = make_minimum_time(ProfileKind::Trapezoidal, e.S, L, "j").T;
    switch (quantity) {
        case Part4Quantity::QuinticVelocity:
        case Part4Quantity::QuinticAcceleration:
        case Part4Quantity::QuinticJerk:
            e.T = make_minimum_time(ProfileKind::Quintic, e.S, L, "j").T * random.uniform(1, 3);
            break;
        case Part4Quantity::AsymmetricVelocity:
        case Part4Quantity::AsymmetricAcceleration:
        case Part4Quantity::AsymmetricJerk:
            e.T = make_minimum_time(ProfileKind::Asymmetric, e.S, L, "j").T * random.uniform(1, 3);
            break;
        default:
            break;
    }
    e.t = e.T * random.uniform(0.0, 1.0);
    return e;
}

// Relative to the quantity's natural scale (a function of t is compared with its peak size).
double gap(double a, double b, double scale) { return std::abs(a - b) / scale; }

double scale_of(Part4Quantity quantity, const Part4Example& e, double value) {
    switch (quantity) {
        case Part4Quantity::QuinticVelocity:
        case Part4Quantity::AsymmetricVelocity:
            return e.S / e.T;
        case Part4Quantity::QuinticAcceleration:
        case Part4Quantity::AsymmetricAcceleration:
            return e.S / (e.T * e.T);
        case Part4Quantity::QuinticJerk:
        case Part4Quantity::AsymmetricJerk:
            return e.S / (e.T * e.T * e.T);
        default:
            return std::abs(value);
    }
}

}  // namespace

TEST_CASE("Course notes Part 4: each slip differs at its example, the rest agree", "[notes]") {
    const auto formulas = course_notes_part4_formulas();
    REQUIRE(formulas.size() == 22);
    int slips = 0;
    for (const Part4Formula& f : formulas) {
        const double printed = f.printed_value(f.example)(0, 0);
        const double correct = f.correct_value(f.example)(0, 0);
        const double scale = scale_of(f.quantity, f.example, correct);
        CAPTURE(f.name, f.printed, f.correct, f.slip, printed, correct);
        REQUIRE(std::isfinite(printed));
        REQUIRE(std::isfinite(correct));
        if (f.slip.empty()) {
            CHECK(gap(printed, correct, scale) <= kTrajectoryExactTol);
        } else {
            ++slips;
            CHECK(gap(printed, correct, scale) > 1e-3);
        }
    }
    // The triangular time, one ramp's distance (v²/a for v²/(2a)), A_r and V_r of case 2, the
    // quintic's W and T_ia.
    CHECK(slips == 6);
}

TEST_CASE("Course notes Part 4: the right value is the library's", "[notes]") {
    for (const Part4Formula& f : course_notes_part4_formulas()) {
        const double at_example = library_value(f.quantity, f.example);
        const double correct = f.correct_value(f.example)(0, 0);
        CAPTURE(f.name, correct, at_example);
        CHECK(gap(correct, at_example, scale_of(f.quantity, f.example, correct)) <=
              kTrajectoryExactTol);
    }
}

TEST_CASE("Course notes Part 4: right formulas hold across their domain", "[notes]") {
    test::RandomStates random(531);
    for (const Part4Formula& f : course_notes_part4_formulas()) {
        double worst_library = 0.0, worst_printed = 0.0;
        for (int k = 0; k < 300; ++k) {
            const Part4Example e = random_example(f.quantity, random);
            const double correct = f.correct_value(e)(0, 0);
            const double scale = scale_of(f.quantity, e, correct);
            worst_library =
                std::max(worst_library, gap(correct, library_value(f.quantity, e), scale));
            if (f.slip.empty())
                worst_printed =
                    std::max(worst_printed, gap(correct, f.printed_value(e)(0, 0), scale));
        }
        CAPTURE(f.name, worst_library, worst_printed);
        // The borderline's S_lim and T_i are each rounded once more than the hand formula.
        CHECK(worst_library <= 1e-11);
        CHECK(worst_printed <= 1e-11);
    }
}

namespace {

// printed - correct of the formula named `name`, and the symbols S, v_max, a, d, T, t it is in.
struct SymbolicSlip {
    GiNaC::ex difference;
    GiNaC::ex S, v, a, d, T, t;
    // Whether the difference is `expected` (both expanded, roots simplified as the lessons do;
    // the symbols are positive).
    bool is(const GiNaC::ex& expected) const {
        return symbolic::simplify_radicals(GiNaC::expand(difference - expected)).is_zero();
    }
};

// The symbol called `name` in e (the readings hold positive symbols; a copy into
// ChainSymbols::named is a plain symbol, which GiNaC does not take as the same).
GiNaC::ex find_symbol(const GiNaC::ex& e, const std::string& name) {
    for (GiNaC::const_preorder_iterator i = e.preorder_begin(); i != e.preorder_end(); ++i)
        if (GiNaC::is_a<GiNaC::symbol>(*i) && GiNaC::ex_to<GiNaC::symbol>(*i).get_name() == name)
            return *i;
    return GiNaC::symbol(name);  // not in e: any symbol of that name
}

SymbolicSlip symbolic_slip_of(const std::string& name) {
    for (const Part4Formula& f : course_notes_part4_formulas()) {
        if (f.name != name) continue;
        REQUIRE(f.symbolic);
        const SymbolicReadings r = f.symbolic();
        const GiNaC::ex both = r.printed(0, 0) + 2 * r.correct(0, 0);
        const auto s = [&](const char* n) { return find_symbol(both, n); };
        return {GiNaC::expand(r.printed(0, 0) - r.correct(0, 0)),
                s("S"),
                s("v_max"),
                s("a"),
                s("d"),
                s("T"),
                s("t")};
    }
    FAIL("no formula " << name);
    return {};
}

}  // namespace

TEST_CASE("Course notes Part 4 judged symbolically: right formulas are identical", "[notes]") {
    int judged = 0;
    for (const Part4Formula& f : course_notes_part4_formulas()) {
        if (!f.symbolic) continue;
        ++judged;
        CAPTURE(f.name, f.slip);
        const std::vector<std::string> difference = compare_symbolically(f.symbolic());
        CHECK(difference.empty() == f.slip.empty());
    }
    // Every formula of the table, the ones with roots in their numbers too.
    CHECK(judged == 22);
}

TEST_CASE("Part 4 slip: the quintic's W divides by 760 for 720 while √58212 = 42√33 is right",
          "[notes]") {
    // (360 − √43200)/760 − (3 − √3)/6 with √43200 = 120√3: (360 − 120√3)·(1/760 − 1/720).
    const GiNaC::ex root3 = GiNaC::sqrt(GiNaC::ex(3));
    const SymbolicSlip W = symbolic_slip_of("quintic acceleration peak instant W");
    CHECK(W.is((360 - 120 * root3) * (GiNaC::numeric(1, 760) - GiNaC::numeric(1, 720))));
    CHECK(symbolic_slip_of("asymmetric acceleration peak W_a = √τ_a").is(0));
}

TEST_CASE("Part 4 slip: one ramp covers v²/(2a), not v²/a, while S_lim = v²/a is right at a = d",
          "[notes]") {
    CHECK(symbolic_slip_of("limiting displacement S_lim").is(0));
    const SymbolicSlip ramp = symbolic_slip_of("one ramp's distance (S = ½at², v = at)");
    CHECK(ramp.is(ramp.v * ramp.v / (2 * ramp.a)));
}

TEST_CASE("Part 4 slip: the triangular time has (a² + d²) for (a + d)²", "[notes]") {
    // At a = d: sqrt(2)·sqrt(S/a) printed for 2·sqrt(S/a).
    const SymbolicSlip triangle = symbolic_slip_of("case 2 time (triangular)");
    CHECK(triangle.is((GiNaC::sqrt(GiNaC::ex(2)) - 2) * GiNaC::sqrt(triangle.S / triangle.a)));
}

TEST_CASE("Part 4 slip: the triangle's A_r is half of 4·DQ/T_i², and V_r inherits it", "[notes]") {
    const SymbolicSlip A_r = symbolic_slip_of("case 2 reached acceleration A_r");
    CHECK(A_r.is(-2 * A_r.S / (A_r.T * A_r.T)));
    const SymbolicSlip V_r = symbolic_slip_of("case 2 reached velocity V_r");
    CHECK(V_r.is(-V_r.S / V_r.T));
}
