// SPDX-License-Identifier: MIT
#include "math/matrix_operators.hpp"

#include <catch2/catch.hpp>

#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("skew{A} = A - Aᵀ is antisymmetric and kills symmetric matrices", "[operators]") {
    test::RandomStates random(21);
    Eigen::Matrix4d A;
    for (int k = 0; k < 16; ++k) A(k / 4, k % 4) = random.uniform(-1, 1);
    const Eigen::Matrix4d S = skew(A);
    CHECK((S + S.transpose()).cwiseAbs().maxCoeff() == 0.0);
    CHECK(skew(A + A.transpose()).cwiseAbs().maxCoeff() == 0.0);
    CHECK(S(0, 1) == A(0, 1) - A(1, 0));
}

TEST_CASE("trace sums the diagonal", "[operators]") {
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    A.diagonal() << 1, 2, 3, 4;
    A(0, 3) = 100;
    CHECK(trace(A) == 10.0);
}

TEST_CASE("The pseudo-scalar product picks the six entries of a screw or action matrix",
          "[operators]") {
    // Each of the six course entries contributes alone.
    const int entries[6][2] = {{0, 3}, {1, 3}, {2, 3}, {2, 1}, {0, 2}, {1, 0}};
    for (const auto& e : entries) {
        Eigen::Matrix4d A = Eigen::Matrix4d::Zero(), B = Eigen::Matrix4d::Zero();
        A(e[0], e[1]) = 3.0;
        B(e[0], e[1]) = -2.0;
        CAPTURE(e[0], e[1]);
        CHECK(pseudo_scalar_product(A, B) == -6.0);
    }
    // The others (diagonal, the mirrored rotation entries, the bottom row) do not.
    Eigen::Matrix4d A = Eigen::Matrix4d::Ones(), B = Eigen::Matrix4d::Ones();
    CHECK(pseudo_scalar_product(A, B) == 6.0);
}

TEST_CASE("Force and moment against a screw give power: Φ•L = F·v + M·ω", "[operators]") {
    // An action matrix Φ = [skew(M) F; -Fᵀ 0] (Legnani) and a velocity-like screw
    // L = [skew(ω) v; 0 0]: their pseudo-scalar product is the power F·v + M·ω.
    test::RandomStates random(22);
    const auto skew3 = [](const Eigen::Vector3d& a) {
        Eigen::Matrix3d S;
        S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
        return S;
    };
    for (int k = 0; k < 50; ++k) {
        const Eigen::Vector3d F = random.uniform_vector(3, -5, 5),
                              M = random.uniform_vector(3, -5, 5);
        const Eigen::Vector3d w = random.uniform_vector(3, -2, 2),
                              v = random.uniform_vector(3, -2, 2);
        Eigen::Matrix4d Phi = Eigen::Matrix4d::Zero(), L = Eigen::Matrix4d::Zero();
        Phi.topLeftCorner<3, 3>() = skew3(M);
        Phi.topRightCorner<3, 1>() = F;
        Phi.bottomLeftCorner<1, 3>() = -F.transpose();
        L.topLeftCorner<3, 3>() = skew3(w);
        L.topRightCorner<3, 1>() = v;
        CHECK(pseudo_scalar_product(Phi, L) == Approx(F.dot(v) + M.dot(w)).epsilon(1e-14));
    }
}
