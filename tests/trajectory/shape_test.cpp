// SPDX-License-Identifier: MIT
// The normalised laws s(τ): s(0) = 0, s(1) = 1, s' >= 0, the derivatives by central
// differences, and each published extremum (c_v, c_a, c_d and where) found again by a numerical
// search that knows nothing of the closed forms.
#include "trajectory/shape.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "math/tolerances.hpp"
#include "trajectory/profile.hpp"

using namespace robomech;

namespace {

const ProfileKind kShapes[] = {ProfileKind::Quintic, ProfileKind::Asymmetric, ProfileKind::Cubic,
                               ProfileKind::Cycloidal, ProfileKind::Septic};

struct Extremum {
    double tau = 0.0;
    double value = -INFINITY;
};

// The maximum of f on [0, 1]: a grid of 10⁴ steps, then golden-section search around the best
// grid point (f is unimodal there). Accurate to ~1e-16 in the value at a smooth interior peak.
Extremum maximise(const std::function<double(double)>& f) {
    Extremum best;
    const int n = 10000;
    for (int k = 0; k <= n; ++k) {
        const double tau = static_cast<double>(k) / n;
        if (f(tau) > best.value) best = {tau, f(tau)};
    }
    double lo = std::max(0.0, best.tau - 1.0 / n), hi = std::min(1.0, best.tau + 1.0 / n);
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
        const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
        if (f(x1) < f(x2))
            lo = x1;
        else
            hi = x2;
    }
    const double tau = 0.5 * (lo + hi);
    if (f(tau) > best.value) best = {tau, f(tau)};
    return best;
}

}  // namespace

TEST_CASE("Every shape goes from 0 to 1 without turning back", "[shape]") {
    for (const ProfileKind kind : kShapes) {
        CAPTURE(profile_kind_name(kind));
        CHECK(evaluate_shape(kind, 0.0).s == 0.0);
        CHECK(evaluate_shape(kind, 1.0).s == 1.0);
        CHECK(evaluate_shape(kind, 0.0).ds == 0.0);
        CHECK(evaluate_shape(kind, 1.0).ds == 0.0);
        double previous = 0.0;
        for (int k = 1; k <= 1000; ++k) {
            const ShapeState state = evaluate_shape(kind, k / 1000.0);
            CHECK(state.ds >= 0.0);
            CHECK(state.s >= previous);
            previous = state.s;
        }
    }
}

TEST_CASE("Each shape's derivatives are the differences of the one above", "[shape]") {
    const double h = 1e-5;
    for (const ProfileKind kind : kShapes) {
        double worst = 0.0;
        for (int k = 1; k < 100; ++k) {
            const double tau = k / 100.0;
            const ShapeState lo = evaluate_shape(kind, tau - h), hi = evaluate_shape(kind, tau + h);
            const ShapeState at = evaluate_shape(kind, tau);
            worst = std::max({worst, std::abs((hi.s - lo.s) / (2 * h) - at.ds),
                              std::abs((hi.ds - lo.ds) / (2 * h) - at.dds),
                              std::abs((hi.dds - lo.dds) / (2 * h) - at.ddds) / 10.0});
        }
        CAPTURE(profile_kind_name(kind), worst);
        CHECK(worst < robomech::kFiniteDifferenceTol);
    }
}

TEST_CASE("Each shape's extrema are where a numerical search finds them", "[shape]") {
    for (const ProfileKind kind : kShapes) {
        const ShapeExtrema published = make_shape_extrema(kind);
        const Extremum v = maximise([kind](double t) { return evaluate_shape(kind, t).ds; });
        const Extremum a = maximise([kind](double t) { return evaluate_shape(kind, t).dds; });
        const Extremum d = maximise([kind](double t) { return -evaluate_shape(kind, t).dds; });
        CAPTURE(profile_kind_name(kind), published.velocity, v.value, published.acceleration,
                a.value, published.deceleration, d.value, v.tau, a.tau, d.tau);
        // Values to rounding; positions to ~1e-7 (a peak is flat: δvalue ~ δτ²).
        CHECK(std::abs(v.value - published.velocity) <= 1e-13 * published.velocity);
        CHECK(std::abs(a.value - published.acceleration) <= 1e-13 * published.acceleration);
        CHECK(std::abs(d.value - published.deceleration) <= 1e-13 * published.deceleration);
        CHECK(std::abs(v.tau - published.tau_velocity) < 1e-6);
        CHECK(std::abs(a.tau - published.tau_acceleration) < 1e-6);
        CHECK(std::abs(d.tau - published.tau_deceleration) < 1e-6);
        // And the closed forms hit the law's own value at their τ.
        CHECK(evaluate_shape(kind, published.tau_velocity).ds ==
              Approx(published.velocity).epsilon(1e-14));
        CHECK(evaluate_shape(kind, published.tau_acceleration).dds ==
              Approx(published.acceleration).epsilon(1e-14));
        CHECK(-evaluate_shape(kind, published.tau_deceleration).dds ==
              Approx(published.deceleration).epsilon(1e-14));
    }
}

TEST_CASE("The asymmetric law peaks at τ = 4/9 and speeds up harder than it stops", "[shape]") {
    const ShapeExtrema e = make_shape_extrema(ProfileKind::Asymmetric);
    CHECK(e.tau_velocity == Approx(4.0 / 9.0).epsilon(1e-15));
    CHECK(e.velocity == Approx(1344.0 / 729.0).epsilon(1e-15));
    CHECK(e.acceleration == Approx(6.470459945096722).epsilon(1e-14));
    CHECK(e.deceleration == Approx(5.048584945096721).epsilon(1e-14));
    // The notes' W_a = (630 − √58212)/1008 is √τ at the acceleration peak.
    CHECK(std::sqrt(e.tau_acceleration) ==
          Approx((630.0 - std::sqrt(58212.0)) / 1008.0).epsilon(1e-14));
}
