// SPDX-License-Identifier: MIT
#include "trajectory/shape.hpp"

#include <algorithm>
#include <cmath>

namespace robomech {

ShapeMinimumTimes make_shape_minimum_times(const ShapeExtrema& extrema, Real S,
                                           const JointLimits& limits) {
    ShapeMinimumTimes times;
    times.T_v = extrema.velocity * S / limits.v_max;
    times.T_a = sqrt(extrema.acceleration * S / limits.a_max);
    times.T_d = sqrt(extrema.deceleration * S / limits.d_max);
    times.T = std::max({times.T_v, times.T_a, times.T_d});
    return times;
}

}  // namespace robomech
