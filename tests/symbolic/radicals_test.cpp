// SPDX-License-Identifier: MIT
// simplify_radicals: square factors out of whole roots, contents out of radicands, roots of whole
// numbers merged; equal radicands cancel; and on random expressions the simplified form has the
// original's value.
#include "symbolic/radicals.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "math/tolerances.hpp"

using namespace robomech;
using robomech::symbolic::simplify_radicals;

namespace {

GiNaC::ex root(int n) { return GiNaC::sqrt(GiNaC::ex(n)); }

double value_of(const GiNaC::ex& e, const GiNaC::exmap& at) {
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double();
}

}  // namespace

TEST_CASE("Whole roots lose their square factors, products of them merge", "[symbolic]") {
    CHECK(simplify_radicals(root(58212)).is_equal(42 * root(33)));
    CHECK(simplify_radicals(root(43200)).is_equal(120 * root(3)));
    CHECK(simplify_radicals(GiNaC::sqrt(GiNaC::ex(GiNaC::numeric(8, 9))))
              .is_equal(GiNaC::numeric(2, 3) * root(2)));
    CHECK(simplify_radicals(root(6) * root(5)).is_equal(root(30)));
    CHECK(simplify_radicals(root(49)).is_equal(GiNaC::ex(7)));
    // (630 − √58212)/1008 is the notes' form of (15 − √33)/24.
    CHECK(simplify_radicals((630 - root(58212)) / 1008 - (15 - root(33)) / 24).is_zero());
}

TEST_CASE("Radicands equal as polynomials cancel, whatever their content", "[symbolic]") {
    const GiNaC::possymbol S("S"), a("a");
    const GiNaC::ex W = (15 - root(33)) / 24;
    const GiNaC::ex printed =
        GiNaC::sqrt(S / a * (168 * pow(W, 2) - 420 * pow(W, 3) + 252 * pow(W, 4)));
    const GiNaC::ex factored = GiNaC::sqrt(84 * pow(W, 2) * (1 - W) * (2 - 3 * W) * S / a);
    CHECK(simplify_radicals(printed - factored).is_zero());
    CHECK(simplify_radicals(GiNaC::sqrt(2 * S + 2 * root(3) * S) -
                            root(2) * GiNaC::sqrt(S) * GiNaC::sqrt(1 + root(3)))
              .is_zero());
    // A slip stays a difference.
    CHECK_FALSE(simplify_radicals(GiNaC::sqrt(2 * S) - GiNaC::sqrt(3 * S)).is_zero());
}

TEST_CASE("simplify_radicals keeps the value of random expressions", "[symbolic]") {
    const GiNaC::possymbol S("S"), a("a");
    std::mt19937 random(907);
    std::uniform_int_distribution<int> whole(1, 400);
    std::uniform_real_distribution<double> positive(0.1, 5.0);
    for (int k = 0; k < 300; ++k) {
        const GiNaC::ex inner =
            whole(random) * S + whole(random) * root(whole(random)) * a + whole(random) * S * a;
        const GiNaC::ex e =
            GiNaC::sqrt(whole(random) * pow(inner, 2) / a) * root(whole(random)) -
            GiNaC::sqrt(GiNaC::ex(GiNaC::numeric(whole(random), whole(random))) * S * inner);
        const GiNaC::exmap at{{S, positive(random)}, {a, positive(random)}};
        const double expected = value_of(e, at), actual = value_of(simplify_radicals(e), at);
        CAPTURE(k, e);
        CHECK(actual == Approx(expected).margin(kRoundingTol * std::max(1.0, std::abs(expected))));
    }
}
