// SPDX-License-Identifier: MIT
// The built-in stroke font: glyphs inside their cell, the layout's advance, unknown characters.
#include "render/stroke_font.hpp"

#include <catch2/catch.hpp>

#include "math/tolerances.hpp"

using namespace robomech;

TEST_CASE("Every glyph stays in its 4 x 6 cell (descenders to -2)", "[font]") {
    const std::string all =
        "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz-+.,:()[]/=_'|%*";
    std::vector<std::string> glyphs;
    for (const char c : all) glyphs.emplace_back(1, c);
    for (const char* c : {"\u00B0", "\u00B2", "\u00B7", "\u03B1", "\u03C9"}) glyphs.emplace_back(c);
    const std::vector<StrokeLine> box = make_text_strokes("#");
    for (const std::string& c : glyphs) {
        const std::vector<StrokeLine> strokes = make_text_strokes(c);
        CHECK(strokes != box);  // a glyph of its own, not the unknown character's box
        CAPTURE(c);
        CHECK(!strokes.empty());
        for (const StrokeLine& line : strokes) {
            CHECK(line.size() >= 2);
            for (const Eigen::Vector2d& p : line) {
                CHECK(p.x() >= 0.0);
                CHECK(p.x() <= 4.0);
                CHECK(p.y() >= -2.0);
                CHECK(p.y() <= kStrokeCapHeight);
            }
        }
    }
    CHECK(make_text_strokes(" ").empty());
}

TEST_CASE("Characters advance by 5 units, the degree sign and unknown ones are drawn", "[font]") {
    const std::vector<StrokeLine> two = make_text_strokes("11");
    double max_x = 0.0;
    for (const StrokeLine& line : two)
        for (const Eigen::Vector2d& p : line) max_x = std::max(max_x, p.x());
    CHECK(max_x ==
          Approx(kStrokeAdvance + 3.0).epsilon(kRoundingTol));  // the second "1" foot ends at x = 3
    CHECK(compute_text_width("z3") == Approx(2 * kStrokeAdvance - 1).epsilon(kRoundingTol));
    CHECK(compute_text_width("") == 0.0);
    CHECK(compute_text_width("90\u00B0") ==
          Approx(3 * kStrokeAdvance - 1).epsilon(kRoundingTol));  // one glyph for °
    // The degree sign is one closed ring at least half a digit wide and as tall as it is wide:
    // a narrower one reads as a double quote at caption size.
    const std::vector<StrokeLine> degree = make_text_strokes("\u00B0");
    REQUIRE(degree.size() == 1);
    CHECK(degree.front().front() == degree.front().back());
    Eigen::Vector2d low = degree.front().front(), high = low;
    for (const Eigen::Vector2d& p : degree.front()) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    CHECK(high.x() - low.x() >= 2.0);
    CHECK(high.y() - low.y() == Approx(high.x() - low.x()).epsilon(kRoundingTol));
    CHECK(!make_text_strokes("#").empty());  // a box
}
