// SPDX-License-Identifier: MIT
#include "velocity/inverse_velocity.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>

namespace robomech {

std::string to_string(InverseMethod method) {
    switch (method) {
        case InverseMethod::Inverse:
            return "inverse";
        case InverseMethod::PseudoInverse:
            return "pseudo-inverse";
        default:
            return "damped least squares";
    }
}

InverseSolution compute_jacobian_solution(const Eigen::MatrixXd& J, const Eigen::VectorXd& rhs,
                                          const InverseKinematicsOptions& options) {
    if (J.rows() != rhs.size() || J.cols() == 0)
        throw std::invalid_argument("compute_jacobian_solution: J is " + std::to_string(J.rows()) +
                                    " x " + std::to_string(J.cols()) +
                                    ", the right-hand side has " + std::to_string(rhs.size()) +
                                    " entries");
    if (!(options.tiny > 0.0) || !std::isfinite(options.tiny) || !(options.max_damping > 0.0) ||
        !std::isfinite(options.max_damping))
        throw std::invalid_argument(
            "compute_jacobian_solution: tiny and max_damping must be "
            "positive and finite");
    InverseSolution solution;
    const bool square = J.rows() == J.cols();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    solution.measure = square ? std::abs(J.partialPivLu().determinant()) : sigma.prod();

    if (solution.measure >= options.tiny) {
        solution.method = square ? InverseMethod::Inverse : InverseMethod::PseudoInverse;
        if (square) {
            solution.x = J.partialPivLu().solve(rhs);
        } else {
            // Every σ is above zero here (their product is at least tiny).
            solution.x = svd.matrixV() * (svd.matrixU().transpose() * rhs).cwiseQuotient(sigma);
        }
    } else {
        solution.method = InverseMethod::DampedLeastSquares;
        const double ratio = solution.measure / options.tiny;
        solution.damping = options.max_damping * std::sqrt(1.0 - ratio * ratio);
        const double lambda2 = solution.damping * solution.damping;
        // x = V diag(σ / (σ² + λ²)) Uᵀ rhs: each factor is at most 1 / (2λ); a σ that is
        // exactly zero with λ = 0 cannot happen (it would make the measure zero, so λ = λmax).
        Eigen::VectorXd gains(sigma.size());
        for (Eigen::Index k = 0; k < sigma.size(); ++k) {
            const double denominator = sigma[k] * sigma[k] + lambda2;
            gains[k] = denominator > 0.0 ? sigma[k] / denominator : 0.0;
        }
        solution.x = svd.matrixV() * gains.asDiagonal() * (svd.matrixU().transpose() * rhs);
    }
    solution.residual = (J * solution.x - rhs).norm();
    return solution;
}

InverseSolution compute_inverse_velocity(const Eigen::MatrixXd& J, const Eigen::VectorXd& twist,
                                         const InverseKinematicsOptions& options) {
    return compute_jacobian_solution(J, twist, options);
}

InverseSolution compute_inverse_acceleration(const Eigen::MatrixXd& J,
                                             const Eigen::VectorXd& J_dot_qd,
                                             const Eigen::VectorXd& twist_rate,
                                             const InverseKinematicsOptions& options) {
    if (J_dot_qd.size() != twist_rate.size())
        throw std::invalid_argument(
            "compute_inverse_acceleration: J̇q̇ and the twist rate differ "
            "in size");
    return compute_jacobian_solution(J, twist_rate - J_dot_qd, options);
}

}  // namespace robomech
