// SPDX-License-Identifier: MIT
#include "trajectory/polynomial.hpp"

#include <cmath>

namespace robomech {

ShapeState evaluate_quintic_shape(Real tau) {
    const Real u = tau * (1.0 - tau);
    ShapeState shape;
    shape.s = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    shape.ds = 30.0 * u * u;
    shape.dds = 60.0 * u * (1.0 - 2.0 * tau);
    shape.ddds = 60.0 * (1.0 - 6.0 * u);  // 60 − 360τ + 360τ²
    return shape;
}

ShapeState evaluate_cubic_shape(Real tau) {
    ShapeState shape;
    shape.s = tau * tau * (3.0 - 2.0 * tau);
    shape.ds = 6.0 * tau * (1.0 - tau);
    shape.dds = 6.0 - 12.0 * tau;
    shape.ddds = -12.0;
    return shape;
}

ShapeState evaluate_septic_shape(Real tau) {
    const Real u = tau * (1.0 - tau);
    ShapeState shape;
    shape.s = tau * tau * tau * tau * (35.0 + tau * (-84.0 + tau * (70.0 - 20.0 * tau)));
    shape.ds = 140.0 * u * u * u;
    shape.dds = 420.0 * u * u * (1.0 - 2.0 * tau);
    shape.ddds = 840.0 * u * (1.0 - 5.0 * u);
    return shape;
}

ShapeExtrema make_quintic_extrema() {
    const Real root3 = sqrt(3.0);
    ShapeExtrema extrema;
    extrema.tau_velocity = 0.5;
    extrema.velocity = 15.0 / 8.0;
    extrema.tau_acceleration = (3.0 - root3) / 6.0;
    extrema.acceleration = 10.0 / root3;
    extrema.tau_deceleration = (3.0 + root3) / 6.0;
    extrema.deceleration = 10.0 / root3;
    return extrema;
}

ShapeExtrema make_cubic_extrema() {
    ShapeExtrema extrema;
    extrema.tau_velocity = 0.5;
    extrema.velocity = 1.5;
    extrema.tau_acceleration = 0.0;
    extrema.acceleration = 6.0;
    extrema.tau_deceleration = 1.0;
    extrema.deceleration = 6.0;
    return extrema;
}

ShapeExtrema make_septic_extrema() {
    const Real root5 = sqrt(5.0);
    ShapeExtrema extrema;
    extrema.tau_velocity = 0.5;
    extrema.velocity = 35.0 / 16.0;
    extrema.tau_acceleration = 0.5 * (1.0 - 1.0 / root5);
    extrema.acceleration = 84.0 / (5.0 * root5);
    extrema.tau_deceleration = 0.5 * (1.0 + 1.0 / root5);
    extrema.deceleration = 84.0 / (5.0 * root5);
    return extrema;
}

}  // namespace robomech
