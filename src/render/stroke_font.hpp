// SPDX-License-Identifier: MIT
// A tiny built-in stroke font, so that pictures can carry labels ("z3", "t", "NS1") without a font
// file: each glyph is a few polylines on a 4 x 6 grid (cap height 6, x-height 4, descenders to
// -2, advance 5), drawn by the renderer as lines. Covers ASCII letters, digits, space and
// - + . , : ( ) [ ] / = _ ' | % * and ° ² · α ω (degrees, m/s², angular velocity and
// acceleration); any other character is drawn as a small box.
// Tested in tests/render/stroke_font_test.cpp.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace robomech {

using StrokeLine = std::vector<Eigen::Vector2d>;  // a polyline, in glyph units

constexpr double kStrokeCapHeight = 6.0;  // glyph units from the baseline to the top of "H"
constexpr double kStrokeAdvance = 5.0;    // glyph units from one character to the next

// The polylines of `text` (UTF-8) laid out from the origin along +x, baseline at y = 0, y up,
// in glyph units (multiply by cap_height_px / kStrokeCapHeight for pixels).
std::vector<StrokeLine> make_text_strokes(const std::string& text);

// The width of the laid-out text in glyph units (characters times kStrokeAdvance, less the gap
// after the last one).
double compute_text_width(const std::string& text);

}  // namespace robomech
