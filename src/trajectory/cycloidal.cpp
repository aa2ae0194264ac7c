// SPDX-License-Identifier: MIT
#include "trajectory/cycloidal.hpp"

#include <cmath>

namespace robomech {
namespace {
constexpr double kTwoPi = 6.28318530717958647692;

ShapeState first_half(Real tau) {
    const Real angle = kTwoPi * tau;
    ShapeState shape;
    shape.s = tau - sin(angle) / kTwoPi;
    shape.ds = 1.0 - cos(angle);
    shape.dds = kTwoPi * sin(angle);
    shape.ddds = kTwoPi * kTwoPi * cos(angle);
    return shape;
}
}  // namespace

ShapeState evaluate_cycloidal_shape(Real tau) {
    if (tau <= 0.5) return first_half(tau);
    // s(τ) = 1 − s(1 − τ): s' and s''' are even about 1/2, s'' is odd.
    ShapeState mirrored = first_half(1.0 - tau);
    mirrored.s = 1.0 - mirrored.s;
    mirrored.dds = -mirrored.dds;
    return mirrored;
}

ShapeExtrema make_cycloidal_extrema() {
    ShapeExtrema extrema;
    extrema.tau_velocity = 0.5;
    extrema.velocity = 2.0;
    extrema.tau_acceleration = 0.25;
    extrema.acceleration = kTwoPi;
    extrema.tau_deceleration = 0.75;
    extrema.deceleration = kTwoPi;
    return extrema;
}

}  // namespace robomech
