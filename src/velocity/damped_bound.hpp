// SPDX-License-Identifier: MIT
// The bound damped least squares keeps (velocity/inverse_velocity.hpp): x = V diag(σ/(σ² + λ²)) Uᵀ
// rhs, and every gain σ/(σ² + λ²) is at most 1/(2λ), reached at σ = λ, so |x| ≤ |rhs| / (2λ).
// Lessons 3 and 4 print it beside the damped joint rates and check the rates against it.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "velocity/inverse_velocity.hpp"

namespace robomech {

// |rhs| / (2λ) for a damped solution of J x = rhs; none when `solution` was not damped (λ = 0:
// nothing bounds the exact inverse but J's conditioning).
// Tests: tests/velocity/damped_bound_test.cpp (held by random damped solutions, reached at σ = λ).
std::optional<double> compute_damped_bound(const InverseSolution& solution,
                                           const Eigen::VectorXd& rhs);

}  // namespace robomech
