// SPDX-License-Identifier: MIT
#include "render/arrow_scale.hpp"

#include <cmath>
#include <stdexcept>

namespace robomech {

double choose_arrow_scale(double magnitude, double target_length) {
    if (!(std::isfinite(target_length) && target_length > 0.0))
        throw std::invalid_argument("choose_arrow_scale: the target length must be a number > 0");
    if (!std::isfinite(magnitude))
        throw std::invalid_argument("choose_arrow_scale: magnitude not finite");
    if (magnitude <= 0.0) return 0.0;
    const double wanted = target_length / magnitude;
    const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
    // 1, 2, 5 times the decade, the largest not above the wanted scale (a hair of slack for
    // a wanted scale that is itself round, such as 0.5 = 5e-1 computed as 0.49999...).
    double scale = decade;
    for (const double step : {2.0, 5.0, 10.0})
        if (step * decade <= wanted * (1 + 1e-12)) scale = step * decade;
    return scale;
}

}  // namespace robomech
