// SPDX-License-Identifier: MIT
// The transcribed Part 4 formulas: each slip really differs from the right value at the example
// the lesson shows, each formula marked right agrees with it everywhere in its domain, and the
// right value (worked by hand in src/lesson/course_notes_part4.cpp) is the library's, so the notes,
// the transcription and the library are checked against each other.
#include "lesson/course_notes_part4.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "trajectory/asymmetric.hpp"
#include "trajectory/polynomial.hpp"
#include "trajectory/profile.hpp"
#include "trajectory/trajectory_checks.hpp"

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
    REQUIRE(formulas.size() == 21);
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
    // The triangular time, S_lim with a ≠ d, A_r and V_r of case 2, the quintic's W and T_ia.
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
