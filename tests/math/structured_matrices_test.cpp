// SPDX-License-Identifier: MIT
// Every structured matrix type stores and multiplies only the non-zero blocks of a course matrix:
// its 4x4 view must equal the dense 4x4 product on random inputs, to 1e-14 of the magnitude.
#include <catch2/catch.hpp>

#include "math/action_matrix.hpp"
#include "math/homogeneous.hpp"
#include "math/matrix_operators.hpp"
#include "math/motion_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/rigid_transform.hpp"
#include "math/units.hpp"
#include "model/dh.hpp"
#include "support/dense_oracles.hpp"
#include "support/random_states.hpp"

using namespace robomech;
using namespace robomech::test::dense;

namespace {

constexpr double kStructuredTol = 1e-14;  // relative to max(1, largest entry)

double difference(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

RigidTransform random_transform(test::RandomStates& random) {
    return {random.rotation(), random.uniform_vector(3, -2, 2)};
}

MotionMatrix random_motion(test::RandomStates& random) {
    return {random.uniform_vector(3, -2, 2), random.uniform_vector(3, -2, 2)};
}

AccelerationMatrix random_acceleration(test::RandomStates& random) {
    AccelerationMatrix H;
    for (int k = 0; k < 9; ++k) H.A(k / 3, k % 3) = random.uniform(-2, 2);
    H.a = random.uniform_vector(3, -2, 2);
    return H;
}

PseudoInertiaMatrix random_pseudo_inertia(test::RandomStates& random) {
    const double m = random.uniform(0.5, 10.0);
    const Eigen::Vector3d c = random.uniform_vector(3, -0.5, 0.5);
    const Eigen::Matrix3d I = random.inertia_about_com(m);
    const Eigen::Matrix3d S =
        0.5 * I.trace() * Eigen::Matrix3d::Identity() - I + m * c * c.transpose();
    return {0.5 * (S + S.transpose()), m * c, m};
}

}  // namespace

TEST_CASE("RigidTransform: product, inverse and action on a point match the 4x4 matrices",
          "[structured]") {
    test::RandomStates random(901);
    for (int k = 0; k < 50; ++k) {
        const RigidTransform a = random_transform(random), b = random_transform(random);
        CAPTURE(k, a.to_matrix(), b.to_matrix());
        CHECK(difference((a * b).to_matrix(), a.to_matrix() * b.to_matrix()) <= kStructuredTol);
        CHECK(difference(a.inverse().to_matrix(), invert_homogeneous(a.to_matrix())) <=
              kStructuredTol);
        CHECK(RigidTransform::from_matrix(a.to_matrix()).to_matrix() == a.to_matrix());
        const Eigen::Vector3d x = random.uniform_vector(3, -1, 1);
        const Eigen::Vector4d dense = a.to_matrix() * Eigen::Vector4d(x.x(), x.y(), x.z(), 1.0);
        CHECK((a.apply(x) - dense.head<3>()).cwiseAbs().maxCoeff() <= kStructuredTol * 4);
        CHECK(dense[3] == 1.0);
    }
}

TEST_CASE("MotionMatrix: sum, scaling, change of frame and product match the 4x4 matrices",
          "[structured]") {
    test::RandomStates random(902);
    for (int k = 0; k < 50; ++k) {
        const MotionMatrix w1 = random_motion(random), w2 = random_motion(random);
        const RigidTransform M = random_transform(random);
        const double s = random.uniform(-3, 3);
        CAPTURE(k, w1.to_matrix(), w2.to_matrix(), M.to_matrix());
        const Eigen::Matrix4d W1 = w1.to_matrix(), W2 = w2.to_matrix();
        CHECK((W1 + W1.transpose()).topLeftCorner<3, 3>().cwiseAbs().maxCoeff() == 0.0);
        CHECK(W1.row(3).cwiseAbs().maxCoeff() == 0.0);
        CHECK(difference((w1 + w2).to_matrix(), W1 + W2) <= kStructuredTol);
        CHECK(difference((w1 * s).to_matrix(), W1 * s) <= kStructuredTol);
        CHECK(difference(to_frame(M, w1).to_matrix(),
                         M.to_matrix() * W1 * invert_homogeneous(M.to_matrix())) <= kStructuredTol);
        CHECK(difference((w1 * w2).to_matrix(), W1 * W2) <= kStructuredTol);
        CHECK(MotionMatrix::from_matrix(W1).to_matrix() == W1);
        const Eigen::Vector3d x = random.uniform_vector(3, -1, 1);
        const Eigen::Vector4d dense = W1 * Eigen::Vector4d(x.x(), x.y(), x.z(), 1.0);
        CHECK((w1.apply(x) - dense.head<3>()).cwiseAbs().maxCoeff() <= kStructuredTol * 4);
    }
}

TEST_CASE("AccelerationMatrix: sum, a motion matrix's view and the action on a point match",
          "[structured]") {
    test::RandomStates random(903);
    for (int k = 0; k < 50; ++k) {
        const AccelerationMatrix h1 = random_acceleration(random), h2 = random_acceleration(random);
        const MotionMatrix w = random_motion(random);
        CAPTURE(k, h1.to_matrix(), h2.to_matrix());
        CHECK(difference((h1 + h2).to_matrix(), h1.to_matrix() + h2.to_matrix()) <= kStructuredTol);
        CHECK(AccelerationMatrix::from_motion(w).to_matrix() == w.to_matrix());
        CHECK(AccelerationMatrix::from_matrix(h1.to_matrix()).to_matrix() == h1.to_matrix());
        const Eigen::Vector3d x = random.uniform_vector(3, -1, 1);
        const Eigen::Vector4d dense = h1.to_matrix() * Eigen::Vector4d(x.x(), x.y(), x.z(), 1.0);
        CHECK((h1.apply(x) - dense.head<3>()).cwiseAbs().maxCoeff() <= kStructuredTol * 4);
    }
}

TEST_CASE("PseudoInertiaMatrix: sum and change of frame M J Mᵀ match the 4x4 matrices",
          "[structured]") {
    test::RandomStates random(904);
    for (int k = 0; k < 50; ++k) {
        const PseudoInertiaMatrix j1 = random_pseudo_inertia(random),
                                  j2 = random_pseudo_inertia(random);
        const RigidTransform M = random_transform(random);
        CAPTURE(k, j1.to_matrix(), M.to_matrix());
        const Eigen::Matrix4d J1 = j1.to_matrix();
        CHECK(J1 == J1.transpose());
        CHECK(difference((j1 + j2).to_matrix(), J1 + j2.to_matrix()) <= kStructuredTol);
        const Eigen::Matrix4d moved = to_frame(M, j1).to_matrix();
        CHECK(moved == moved.transpose());
        CHECK(difference(moved, M.to_matrix() * J1 * M.to_matrix().transpose()) <= kStructuredTol);
        CHECK(PseudoInertiaMatrix::from_matrix(J1).to_matrix() == J1);
    }
}

TEST_CASE("ActionMatrix: skew{H J}, skew{W J} and Φ•L match the 4x4 operators", "[structured]") {
    test::RandomStates random(905);
    for (int k = 0; k < 50; ++k) {
        const AccelerationMatrix H = random_acceleration(random);
        const MotionMatrix W = random_motion(random), L = random_motion(random);
        const PseudoInertiaMatrix J = random_pseudo_inertia(random);
        CAPTURE(k, H.to_matrix(), W.to_matrix(), J.to_matrix());
        const Eigen::Matrix4d dense_HJ = skew(H.to_matrix() * J.to_matrix());
        const Eigen::Matrix4d dense_WJ = skew(W.to_matrix() * J.to_matrix());
        CHECK(difference(skew_product(H, J).to_matrix(), dense_HJ) <= kStructuredTol);
        CHECK(difference(skew_product(W, J).to_matrix(), dense_WJ) <= kStructuredTol);
        const ActionMatrix Phi = skew_product(H, J);
        const double dense = pseudo_scalar_product(Phi.to_matrix(), L.to_matrix());
        CHECK(pseudo_scalar_product(Phi, L) ==
              Approx(dense).epsilon(0).margin(kStructuredTol * std::max(1.0, std::abs(dense))));
        CHECK(difference((Phi + skew_product(W, J)).to_matrix(), dense_HJ + dense_WJ) <=
              kStructuredTol);
        CHECK(difference((Phi - skew_product(W, J)).to_matrix(), dense_HJ - dense_WJ) <=
              kStructuredTol);
        CHECK(ActionMatrix::from_matrix(Phi.to_matrix()).to_matrix() == Phi.to_matrix());
    }
}

TEST_CASE("ActionMatrix: change of frame M Φ Mᵀ matches the 4x4 product", "[structured]") {
    test::RandomStates random(906);
    for (int k = 0; k < 200; ++k) {
        const ActionMatrix Phi{random.uniform_vector(3, -5, 5), random.uniform_vector(3, -5, 5)};
        const RigidTransform M = random_transform(random);
        CAPTURE(k);
        CHECK(difference(to_frame(M, Phi).to_matrix(),
                         M.to_matrix() * Phi.to_matrix() * M.to_matrix().transpose()) <=
              kStructuredTol);
    }
}

TEST_CASE("A DH step's elementary matrices change the frame of J and Φ as M(i-1,i) does",
          "[structured]") {
    // to_parent_frame applies Rx, Tx, Tz, Rz (or the modified order) one at a time; the reference
    // is the general change of frame by the DH matrix the same values build.
    test::RandomStates random(907);
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
        for (int k = 0; k < 200; ++k) {
            DhRow row;
            row.a = k % 5 == 0 ? 0.0 : random.uniform(-1, 1);  // a = 0 and d = 0 skip a step
            row.set_alpha(random.uniform(-kPi, kPi));
            const double theta = random.uniform(-kPi, kPi);
            const DhJointValues values{std::cos(theta), std::sin(theta),
                                       k % 7 == 0 ? 0.0 : random.uniform(-1, 1)};
            RigidTransform M;
            make_dh_transform(convention, row, values, M);
            const PseudoInertiaMatrix J = random_pseudo_inertia(random);
            const ActionMatrix Phi{random.uniform_vector(3, -5, 5),
                                   random.uniform_vector(3, -5, 5)};
            CAPTURE(to_string(convention), k, row.a, theta, values.d);
            const PseudoInertiaMatrix J_parent = to_parent_frame(convention, row, values, J);
            CHECK(difference(J_parent.to_matrix(), to_frame(M, J).to_matrix()) <= kStructuredTol);
            CHECK(J_parent.S == J_parent.S.transpose());
            CHECK(difference(to_parent_frame(convention, row, values, Phi).to_matrix(),
                             to_frame(M, Phi).to_matrix()) <= kStructuredTol);
        }
    }
}
