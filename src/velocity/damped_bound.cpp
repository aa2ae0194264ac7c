// SPDX-License-Identifier: MIT
#include "velocity/damped_bound.hpp"

namespace robomech {

std::optional<double> compute_damped_bound(const InverseSolution& solution,
                                           const Eigen::VectorXd& rhs) {
    if (!solution.singular() || !(solution.damping > 0.0)) return std::nullopt;
    return rhs.norm() / (2 * solution.damping);
}

}  // namespace robomech
