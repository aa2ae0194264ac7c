// SPDX-License-Identifier: MIT
// How long an arrow for a velocity or an acceleration is drawn: a picture shows a vector of
// magnitude |x| (m/s, rad/s, m/s², ...) as an arrow of |x| · s metres, with s a round number
// (1, 2 or 5 times a power of ten, metres per unit) chosen so the arrow is between 40% and 100%
// of a wanted length. A round scale can be read off the picture's legend ("0.5 m per m/s").
// Tested in tests/render/arrow_scale_test.cpp.
#pragma once

namespace robomech {

// The largest 1-2-5 scale s (m per unit) with magnitude · s <= target_length (m). Magnitudes of
// zero or below give 0 (nothing to draw). Throws std::invalid_argument for a target_length that
// is not a finite number > 0 or a magnitude that is not finite.
double choose_arrow_scale(double magnitude, double target_length);

}  // namespace robomech
