// SPDX-License-Identifier: MIT
#include "model/dh.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "math/homogeneous.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"

using namespace robomech;
using robomech::kKinematicsTol;

namespace {

DhRow random_row(test::RandomStates& random, JointType type) {
    DhRow row;
    row.type = type;
    row.theta = random.uniform(-kPi, kPi);
    row.d = random.uniform(-1, 1);
    row.a = random.uniform(-1, 1);
    row.set_alpha(random.uniform(-kPi, kPi));
    return row;
}
}  // namespace

TEST_CASE("Standard DH: M = Rz(θ) Tz(d) Tx(a) Rx(α) in closed form", "[dh]") {
    test::RandomStates random(41);
    for (const JointType type : {JointType::Revolute, JointType::Prismatic}) {
        for (int k = 0; k < 500; ++k) {
            const DhRow row = random_row(random, type);
            const double q = random.uniform(-2, 2);
            const Eigen::Matrix4d product = make_Rz(joint_theta(row, q)) *
                                            make_Tz(joint_d(row, q)) * make_Tx(row.a) *
                                            make_Rx(row.alpha());
            CAPTURE(to_string(type), q);
            CHECK((make_dh_transform(DhConvention::Standard, row, q).to_matrix() - product)
                      .cwiseAbs()
                      .maxCoeff() < kKinematicsTol);
        }
    }
}

TEST_CASE("Modified DH: M = Rx(α) Tx(a) Rz(θ) Tz(d) in closed form", "[dh]") {
    test::RandomStates random(42);
    for (const JointType type : {JointType::Revolute, JointType::Prismatic}) {
        for (int k = 0; k < 500; ++k) {
            const DhRow row = random_row(random, type);
            const double q = random.uniform(-2, 2);
            const Eigen::Matrix4d product = make_Rx(row.alpha()) * make_Tx(row.a) *
                                            make_Rz(joint_theta(row, q)) * make_Tz(joint_d(row, q));
            CAPTURE(to_string(type), q);
            CHECK((make_dh_transform(DhConvention::Modified, row, q).to_matrix() - product)
                      .cwiseAbs()
                      .maxCoeff() < kKinematicsTol);
        }
    }
}

TEST_CASE("The joint variable enters θ for revolute joints and d for prismatic ones", "[dh]") {
    DhRow row;
    row.theta = 0.5;
    row.d = 0.8;
    row.type = JointType::Revolute;
    CHECK(joint_theta(row, 0.25) == 0.75);
    CHECK(joint_d(row, 0.25) == 0.8);
    row.type = JointType::Prismatic;
    CHECK(joint_theta(row, 0.25) == 0.5);
    CHECK(joint_d(row, 0.25) == 1.05);
}

TEST_CASE("Course robot, joint 2: M12 = Rz(90°) Tz(q2 + 0.8) Rx(90°) worked by hand", "[dh]") {
    DhRow row{JointType::Prismatic, kPi / 2, 0.80, 0.0, kPi / 2};
    Eigen::Matrix4d expected;
    expected << 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0.9, 0, 0, 0, 1;
    CHECK((make_dh_transform(DhConvention::Standard, row, 0.1).to_matrix() - expected)
              .cwiseAbs()
              .maxCoeff() < kKinematicsTol);
}

TEST_CASE("compose_with_dh_transform is the product M · M(i-1,i) in both conventions", "[dh]") {
    test::RandomStates random(42);
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified})
        for (const JointType type : {JointType::Revolute, JointType::Prismatic})
            for (int k = 0; k < 300; ++k) {
                const DhRow row = random_row(random, type);
                const double q = random.uniform(-2, 2);
                const RigidTransform M{random.rotation(), random.uniform_vector(3, -2, 2)};
                const double theta = joint_theta(row, q);
                const Eigen::Matrix4d product =
                    M.to_matrix() * make_dh_transform(convention, row, q).to_matrix();
                RigidTransform composed;
                compose_with_dh_transform(M, convention, row,
                                          {std::cos(theta), std::sin(theta), joint_d(row, q)},
                                          composed);
                CAPTURE(to_string(convention), to_string(type), q);
                CHECK((composed.to_matrix() - product).cwiseAbs().maxCoeff() < kKinematicsTol);
            }
}
