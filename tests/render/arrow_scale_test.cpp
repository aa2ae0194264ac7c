// SPDX-License-Identifier: MIT
// Arrow scales: round numbers (1, 2, 5 per decade) that draw a vector between 40% and 100% of
// the wanted length.
#include "render/arrow_scale.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("Arrow scales are 1, 2 or 5 times a power of ten, the arrow 40-100% of the target",
          "[arrow_scale]") {
    // By hand: 0.735 m/s with a 0.5 m target wants 0.68 m per m/s: 0.5 is the round scale.
    CHECK(choose_arrow_scale(0.735, 0.5) == Approx(0.5).epsilon(kRoundingTol));
    CHECK(choose_arrow_scale(2.0, 0.5) ==
          Approx(0.2).epsilon(kRoundingTol));  // exactly 0.25 wanted -> 0.2
    CHECK(choose_arrow_scale(1.0, 0.5) ==
          Approx(0.5).epsilon(kRoundingTol));  // a round wanted scale is kept
    CHECK(choose_arrow_scale(40.0, 0.6) == Approx(0.01).epsilon(kRoundingTol));
    CHECK(choose_arrow_scale(0.0, 0.5) == 0.0);
    CHECK(choose_arrow_scale(-1.0, 0.5) == 0.0);

    test::RandomStates random(909);
    for (int k = 0; k < 200; ++k) {
        const double magnitude = std::pow(10.0, random.uniform(-4, 4));
        const double target = random.uniform(0.1, 2.0);
        const double scale = choose_arrow_scale(magnitude, target);
        CAPTURE(magnitude, target, scale);
        const double length = magnitude * scale;
        CHECK(length <= target * (1 + 1e-12));
        CHECK(length > 0.4 * target * (1 - 1e-12));
        const double mantissa = scale / std::pow(10.0, std::floor(std::log10(scale) + 1e-12));
        CHECK((std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
               std::abs(mantissa - 5) < 1e-9));
    }
    CHECK_THROWS_AS(choose_arrow_scale(1.0, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(choose_arrow_scale(NAN, 1.0), std::invalid_argument);
}
