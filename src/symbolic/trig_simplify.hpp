// SPDX-License-Identifier: MIT
// The simplification the notes do by hand on products of sines and cosines: expand, then use
// Ci² + Si² = 1 for every revolute joint in whichever direction leaves fewer terms. (Angle sums
// such as C2C3 - S2S3 = C23 are left as products: the course robot has no two parallel revolute
// axes in a row, so its forms never need them.)
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace robomech::symbolic {

// `angles`: the revolute joint variables whose cos and sin appear in e.
GiNaC::ex simplify_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& angles);

// The same on every entry of a matrix.
GiNaC::matrix simplify_trig(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& angles);

}  // namespace robomech::symbolic
