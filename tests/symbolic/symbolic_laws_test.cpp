// SPDX-License-Identifier: MIT
// The laws s(τ) as expressions against trajectory/'s numeric laws at 1001 values of τ, their
// boundary values exactly, and their peaks against the numeric extrema.
#include "symbolic/symbolic_laws.hpp"

#include <catch2/catch.hpp>
#include <functional>

#include "math/tolerances.hpp"
#include "trajectory/asymmetric.hpp"
#include "trajectory/cycloidal.hpp"
#include "trajectory/polynomial.hpp"
#include "trajectory/trapezoid.hpp"

using namespace robomech;
using namespace robomech::symbolic;

namespace {

constexpr int kSamples = 1000;  // τ = k/kSamples, k = 0..kSamples

double value_of(const GiNaC::ex& e, const GiNaC::exmap& at) {
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double();
}

// |expected - actual| within kTrajectoryExactTol relative to max(1, |expected|).
void check_close(double actual, double expected) {
    const double scale = std::max(1.0, std::abs(expected));
    CHECK(actual == Approx(expected).margin(kTrajectoryExactTol * scale));
}

const SymbolicLaw& law_named(const std::vector<SymbolicLaw>& laws, const std::string& name) {
    for (const SymbolicLaw& law : laws)
        if (law.name == name) return law;
    FAIL("no law " << name);
    return laws.front();
}

void check_smooth_law(const SymbolicLaw& law, ShapeState (*numeric_law)(double),
                      const ShapeExtrema& extrema) {
    CAPTURE(law.name);
    REQUIRE(law.pieces.size() == 1);
    const LawPiece& piece = law.pieces.front();
    for (int k = 0; k <= kSamples; ++k) {
        const double tau = double(k) / kSamples;
        const GiNaC::exmap at{{law_tau(), GiNaC::numeric(k, kSamples)}};
        const ShapeState expected = numeric_law(tau);
        check_close(value_of(piece.s, at), expected.s);
        check_close(value_of(piece.ds, at), expected.ds);
        check_close(value_of(piece.dds, at), expected.dds);
        check_close(value_of(piece.ddds, at), expected.ddds);
    }
    check_close(value_of(law.velocity.value, {}), extrema.velocity);
    check_close(value_of(law.velocity.tau, {}), extrema.tau_velocity);
    check_close(value_of(law.acceleration.value, {}), extrema.acceleration);
    check_close(value_of(law.acceleration.tau, {}), extrema.tau_acceleration);
    check_close(value_of(law.deceleration.value, {}), extrema.deceleration);
    check_close(value_of(law.deceleration.tau, {}), extrema.tau_deceleration);
}

}  // namespace

TEST_CASE("each smooth law and its derivatives equal trajectory/'s at 1001 values of tau") {
    const std::vector<SymbolicLaw> laws = make_symbolic_laws();
    check_smooth_law(law_named(laws, "cubic"), evaluate_cubic_shape, make_cubic_extrema());
    check_smooth_law(law_named(laws, "quintic"), evaluate_quintic_shape, make_quintic_extrema());
    check_smooth_law(law_named(laws, "septic"), evaluate_septic_shape, make_septic_extrema());
    check_smooth_law(law_named(laws, "asymmetric"), evaluate_asymmetric_shape,
                     make_asymmetric_extrema());
    check_smooth_law(law_named(laws, "cycloidal"), evaluate_cycloidal_shape,
                     make_cycloidal_extrema());
}

TEST_CASE("the laws read as the notes and trajectory/ write them") {
    const GiNaC::ex tau = law_tau();
    const GiNaC::ex quintic =
        10 * GiNaC::pow(tau, 3) - 15 * GiNaC::pow(tau, 4) + 6 * GiNaC::pow(tau, 5);
    CHECK((make_symbolic_quintic_law().pieces[0].s - quintic).expand().is_zero());
    const GiNaC::ex asymmetric = 28 * GiNaC::pow(tau, 3) -
                                 48 * GiNaC::pow(tau, GiNaC::numeric(7, 2)) +
                                 21 * GiNaC::pow(tau, 4);
    CHECK((make_symbolic_asymmetric_law().pieces[0].s - asymmetric).expand().is_zero());
    CHECK((make_symbolic_quintic_law().velocity.value - GiNaC::numeric(15, 8)).is_zero());
    CHECK((make_symbolic_asymmetric_law().velocity.tau - GiNaC::numeric(4, 9)).is_zero());
}

TEST_CASE("every law starts at 0 and ends at 1 at rest, exactly") {
    for (const SymbolicLaw& law : make_symbolic_laws()) {
        CAPTURE(law.name);
        const LawPiece &first = law.pieces.front(), &last = law.pieces.back();
        const auto at = [](const GiNaC::ex& e, int t) {
            return GiNaC::normal(e.subs(law_tau() == t));
        };
        CHECK(at(first.s, 0).is_zero());
        CHECK(at(last.s, 1) == 1);
        CHECK(at(first.ds, 0).is_zero());
        CHECK(at(last.ds, 1).is_zero());
        if (law.name != "cubic" && law.name != "trapezoid") {
            CHECK(at(first.dds, 0).is_zero());
            CHECK(at(last.dds, 1).is_zero());
        }
        if (law.name == "septic") {
            CHECK(at(first.ddds, 0).is_zero());
            CHECK(at(last.ddds, 1).is_zero());
        }
        // Pieces join with s and s' continuous.
        for (std::size_t i = 1; i < law.pieces.size(); ++i) {
            const GiNaC::ex join = law.pieces[i].tau_begin;
            CHECK(GiNaC::normal((law.pieces[i].s - law.pieces[i - 1].s).subs(law_tau() == join))
                      .is_zero());
            CHECK(GiNaC::normal((law.pieces[i].ds - law.pieces[i - 1].ds).subs(law_tau() == join))
                      .is_zero());
        }
    }
}

TEST_CASE("the trapezoid's pieces equal evaluate_trapezoid at 1001 instants") {
    const SymbolicLaw law = make_symbolic_trapezoid_law();
    // A cruise (a != d), a triangle and the minimum-power ramps of a longer duration.
    const JointLimits limits{-10.0, 10.0, 0.5, 1.0, 2.0};
    const std::vector<TrapezoidRamps> plans{plan_trapezoid_minimum_time(1.0, limits),
                                            plan_trapezoid_minimum_time(0.1, limits),
                                            plan_trapezoid_with_duration(1.0, limits, 6.0)};
    for (const TrapezoidRamps& ramps : plans) {
        const GiNaC::exmap ramps_at{{law_tau_a(), ramps.t_a / ramps.T},
                                    {law_tau_d(), ramps.t_d / ramps.T}};
        for (int k = 0; k <= kSamples; ++k) {
            const double tau = double(k) / kSamples;
            const TrapezoidState expected = evaluate_trapezoid(ramps, tau * ramps.T);
            std::size_t p = 0;  // the piece that ends at or after τ, as evaluate_trapezoid picks
            while (p + 1 < law.pieces.size() && tau > value_of(law.pieces[p].tau_end, ramps_at))
                ++p;
            GiNaC::exmap at = ramps_at;
            at[law_tau()] = tau;
            check_close(value_of(law.pieces[p].s, at), expected.s / ramps.S);
            check_close(value_of(law.pieces[p].ds, at), expected.v * ramps.T / ramps.S);
            check_close(value_of(law.pieces[p].dds, at), expected.a * ramps.T * ramps.T / ramps.S);
        }
        check_close(value_of(law.velocity.value, ramps_at), ramps.V * ramps.T / ramps.S);
        check_close(value_of(law.acceleration.value, ramps_at),
                    ramps.A * ramps.T * ramps.T / ramps.S);
        check_close(value_of(law.deceleration.value, ramps_at),
                    ramps.D * ramps.T * ramps.T / ramps.S);
    }
}
