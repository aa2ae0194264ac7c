// SPDX-License-Identifier: MIT
// Polynomial motion laws s(τ), τ = t/T (course notes Part 4, "5th order polynomial"):
//   quintic  s = 10τ³ − 15τ⁴ + 6τ⁵            zero q̇, q̈ at both ends; jerk jumps to 60·DQ/T³
//   cubic    s = 3τ² − 2τ³                     zero q̇ at the ends; q̈ jumps to ±6·DQ/T²
//   septic   s = 35τ⁴ − 84τ⁵ + 70τ⁶ − 20τ⁷    zero q̇, q̈ and jerk at both ends
// The cubic and the septic go beyond the course. Their extrema are derived in docs/trajectory.md.
#pragma once

#include "trajectory/shape.hpp"

namespace robomech {

// τ in [0, 1]. The factored forms make q̇ and q̈ exactly zero where they vanish at the ends.
ShapeState evaluate_quintic_shape(Real tau);
ShapeState evaluate_cubic_shape(Real tau);
ShapeState evaluate_septic_shape(Real tau);

// Quintic: c_v = 15/8 at τ = 1/2; c_a = c_d = 10/√3 at τ = (3 ∓ √3)/6.
ShapeExtrema make_quintic_extrema();
// Cubic: c_v = 3/2 at τ = 1/2; c_a = c_d = 6 at τ = 0 and τ = 1 (the jumps at the ends).
ShapeExtrema make_cubic_extrema();
// Septic: c_v = 35/16 at τ = 1/2; c_a = c_d = 84/(5√5) at τ = (1 ∓ 1/√5)/2.
ShapeExtrema make_septic_extrema();

}  // namespace robomech
