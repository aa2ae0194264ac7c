// SPDX-License-Identifier: MIT
// The asymmetric profile (course notes Part 4, "Asymmetric Shp-5"):
//   s = 28τ³ − 48τ^(7/2) + 21τ⁴,  s' = 84τ²(1 − √τ)²,  s'' = 84τ(1 − √τ)(2 − 3√τ),
//   s''' = 42(4 − 15√τ + 12τ).
// Zero q̇ and q̈ at both ends; it speeds up harder than it slows down (jerk 168 at τ = 0, 42 at
// τ = 1): a gentler stop, meant to excite less vibration. Derivation: docs/trajectory.md.
#pragma once

#include "trajectory/shape.hpp"

namespace robomech {

// τ in [0, 1].
ShapeState evaluate_asymmetric_shape(Real tau);

// c_v = 1344/729 at τ = 4/9 (√τ = 2/3);
// c_a = 84r²(1 − r)(2 − 3r) ≈ 6.47046 at √τ = r = (15 − √33)/24,
//       the notes' W_a = (630 − √58212)/1008;
// c_d ≈ 5.04858 at √τ = (15 + √33)/24 (the same expression, negated).
ShapeExtrema make_asymmetric_extrema();

}  // namespace robomech
