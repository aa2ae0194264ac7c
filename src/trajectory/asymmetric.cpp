// SPDX-License-Identifier: MIT
#include "trajectory/asymmetric.hpp"

#include <cmath>

namespace robomech {

ShapeState evaluate_asymmetric_shape(Real tau) {
    const Real r = sqrt(tau);
    const Real one_minus_r = 1.0 - r;
    ShapeState shape;
    shape.s = tau * tau * tau * (28.0 - 48.0 * r + 21.0 * tau);
    shape.ds = 84.0 * tau * tau * one_minus_r * one_minus_r;
    shape.dds = 84.0 * tau * one_minus_r * (2.0 - 3.0 * r);
    shape.ddds = 42.0 * (4.0 - 15.0 * r + 12.0 * tau);
    return shape;
}

ShapeExtrema make_asymmetric_extrema() {
    const Real root33 = sqrt(33.0);
    const Real r_a = (15.0 - root33) / 24.0;
    const Real r_d = (15.0 + root33) / 24.0;
    ShapeExtrema extrema;
    extrema.tau_velocity = 4.0 / 9.0;
    extrema.velocity = 1344.0 / 729.0;
    extrema.tau_acceleration = r_a * r_a;
    extrema.acceleration = 84.0 * r_a * r_a * (1.0 - r_a) * (2.0 - 3.0 * r_a);
    extrema.tau_deceleration = r_d * r_d;
    extrema.deceleration = -84.0 * r_d * r_d * (1.0 - r_d) * (2.0 - 3.0 * r_d);
    return extrema;
}

}  // namespace robomech
