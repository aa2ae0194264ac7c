// SPDX-License-Identifier: MIT
#include "velocity/dh_derivatives.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "math/tolerances.hpp"
#include "model/dh.hpp"
#include "support/random_states.hpp"
#include "velocity/motion_fixtures.hpp"
#include "velocity/screw.hpp"

using namespace robomech;
using robomech::kFiniteDifferenceTol;
using robomech::test::max_abs;

TEST_CASE("Derivatives of Rz(θ) Tz(d) by hand, and a prismatic joint's", "[dh_derivatives]") {
    const DhRow row{JointType::Revolute, 0.0, 0.4, 0.0, 0.0};
    const double q = 0.3, c = std::cos(q), s = std::sin(q);
    Eigen::Matrix4d first, second;
    // clang-format off
    first << -s, -c, 0, 0,
              c, -s, 0, 0,
              0, 0, 0, 0,
              0, 0, 0, 0;
    // clang-format on
    second << -c, s, 0, 0, -s, -c, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
    CHECK(max_abs(make_dh_transform_derivative(DhConvention::Standard, row, q) - first) < 1e-16);
    CHECK(max_abs(make_dh_transform_second_derivative(DhConvention::Standard, row, q) - second) <
          1e-16);
    // A prismatic joint slides along z (standard) or along the twisted z (modified, -sα, cα).
    const DhRow slider{JointType::Prismatic, 0.2, 0.1, 0.3, 0.5};
    Eigen::Matrix4d along_z = Eigen::Matrix4d::Zero();
    along_z(2, 3) = 1.0;
    CHECK(make_dh_transform_derivative(DhConvention::Standard, slider, 0.1) == along_z);
    CHECK(make_dh_transform_second_derivative(DhConvention::Standard, slider, 0.1) ==
          Eigen::Matrix4d::Zero());
    CHECK(make_dh_transform_derivative(DhConvention::Modified, slider, 0.1)(1, 3) ==
          -std::sin(0.5));
}

TEST_CASE("∂M/∂q and ∂²M/∂q² against differences of the closed form, both conventions",
          "[dh_derivatives]") {
    test::RandomStates random(431);
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified})
        for (int k = 0; k < 200; ++k) {
            const Robot robot = random.chain(1, convention);
            const DhRow& row = robot.joints[0].dh;
            const double q = random.configuration(robot)[0];
            const auto M = [&](double t) -> Eigen::MatrixXd {
                return make_dh_transform(convention, row, q + t).to_matrix();
            };
            CAPTURE(convention == DhConvention::Standard, to_string(row.type), q);
            CHECK(max_abs(make_dh_transform_derivative(convention, row, q) -
                          test::differentiate(M)) < kFiniteDifferenceTol);
            CHECK(max_abs(make_dh_transform_second_derivative(convention, row, q) -
                          test::differentiate_twice(M)) < kFiniteDifferenceTol);
        }
}

TEST_CASE("∂M(i-1,i)/∂q = L M (standard) and M L (modified) with L of the joint's own frame",
          "[dh_derivatives]") {
    test::RandomStates random(432);
    for (int k = 0; k < 200; ++k) {
        const DhConvention convention = k % 2 ? DhConvention::Standard : DhConvention::Modified;
        const Robot robot = random.chain(1, convention);
        const DhRow& row = robot.joints[0].dh;
        const double q = random.configuration(robot)[0];
        const Eigen::Matrix4d M = make_dh_transform(convention, row, q).to_matrix();
        const Eigen::Matrix4d L = make_screw_matrix_in_own_frame(row.type).to_matrix();
        const Eigen::Matrix4d expected = convention == DhConvention::Standard ? L * M : M * L;
        CAPTURE(convention == DhConvention::Standard, to_string(row.type), q);
        CHECK(max_abs(make_dh_transform_derivative(convention, row, q) - expected) < 1e-15);
        CHECK(max_abs(make_dh_transform_second_derivative(convention, row, q) -
                      (convention == DhConvention::Standard ? L * L * M : M * L * L)) < 1e-15);
    }
}
