// SPDX-License-Identifier: MIT
#include "velocity/damped_bound.hpp"

#include <Eigen/QR>
#include <catch2/catch.hpp>
#include <cmath>

#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

// A random orthogonal 6 x 6 matrix (Q of the QR decomposition of a random matrix).
Eigen::MatrixXd random_orthogonal(test::RandomStates& random) {
    Eigen::MatrixXd A(6, 6);
    for (int c = 0; c < 6; ++c) A.col(c) = random.uniform_vector(6, -1, 1);
    return Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
}

}  // namespace

TEST_CASE("Damped bound: random damped solutions stay within |rhs| / 2λ", "[inverse][damped]") {
    test::RandomStates random(491);
    int damped = 0;
    for (int k = 0; k < 500; ++k) {
        // Singular values from 1 down to ~1e-6: |det J| below tiny, so damped least squares.
        Eigen::VectorXd sigma(6);
        for (int i = 0; i < 6; ++i) sigma[i] = std::pow(10.0, random.uniform(-6, 0));
        const Eigen::MatrixXd J =
            random_orthogonal(random) * sigma.asDiagonal() * random_orthogonal(random).transpose();
        const Eigen::VectorXd rhs = random.uniform_vector(6, -2, 2);
        const InverseSolution solution = compute_inverse_velocity(J, rhs);
        const std::optional<double> bound = compute_damped_bound(solution, rhs);
        CAPTURE(k, sigma.transpose(), solution.damping);
        REQUIRE(solution.singular() == bound.has_value());
        if (!bound) continue;
        ++damped;
        CHECK(*bound == Approx(rhs.norm() / (2 * solution.damping)).epsilon(kRoundingTol));
        CHECK(solution.x.norm() <= *bound * (1 + kRoundingTol));
    }
    CHECK(damped > 400);
}

TEST_CASE("Damped bound: reached when a singular value equals λ and rhs lies along it",
          "[inverse][damped]") {
    // λ² = λmax² (1 - (w / tiny)²) at w = |det J|: with σ = (w, 1, 1, 1, 1, 1), σ1 = λ where
    // w = λmax / √(1 + λmax² / tiny²).
    const InverseKinematicsOptions options;
    const double w =
        options.max_damping / std::sqrt(1 + std::pow(options.max_damping / options.tiny, 2));
    test::RandomStates random(492);
    for (int k = 0; k < 50; ++k) {
        const Eigen::MatrixXd U = random_orthogonal(random), V = random_orthogonal(random);
        Eigen::VectorXd sigma = Eigen::VectorXd::Ones(6);
        sigma[0] = w;
        const Eigen::MatrixXd J = U * sigma.asDiagonal() * V.transpose();
        const Eigen::VectorXd rhs = 1.5 * U.col(0);
        const InverseSolution solution = compute_inverse_velocity(J, rhs, options);
        const std::optional<double> bound = compute_damped_bound(solution, rhs);
        REQUIRE(bound);
        CHECK(solution.damping == Approx(w).epsilon(kInverseRoundTripTol));
        CHECK(solution.x.norm() == Approx(*bound).epsilon(kInverseRoundTripTol));
    }
}

TEST_CASE("Damped bound: none for an exact inverse", "[inverse][damped]") {
    const Eigen::MatrixXd J = Eigen::MatrixXd::Identity(6, 6);
    const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(6);
    const InverseSolution solution = compute_inverse_velocity(J, rhs);
    REQUIRE_FALSE(solution.singular());
    CHECK_FALSE(compute_damped_bound(solution, rhs).has_value());
}
