// SPDX-License-Identifier: MIT
// The cycloidal profile (beyond the course): s = τ − sin(2πτ)/(2π), s' = 1 − cos(2πτ),
// s'' = 2π·sin(2πτ), s''' = 4π²·cos(2πτ). Zero q̇ and q̈ at both ends, jerk 4π²·DQ/T³ there.
// The law is point-symmetric about τ = 1/2 and is evaluated on the nearer half, so q̇ and q̈
// are exactly zero at both ends.
#pragma once

#include "trajectory/shape.hpp"

namespace robomech {

// τ in [0, 1].
ShapeState evaluate_cycloidal_shape(Real tau);

// c_v = 2 at τ = 1/2; c_a = c_d = 2π at τ = 1/4 and 3/4.
ShapeExtrema make_cycloidal_extrema();

}  // namespace robomech
