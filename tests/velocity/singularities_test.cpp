// SPDX-License-Identifier: MIT
#include "velocity/singularities.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"
#include "model/dh.hpp"
#include "support/random_states.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/motion_fixtures.hpp"
#include "math/units.hpp"

using namespace robomech;
using robomech::test::max_abs;

namespace {

struct AtQ {
    ChainPoses poses;
    ChainScrews screws;
    double det_J = 0.0;
};

AtQ at(const Robot& robot, const Eigen::VectorXd& q) {
    AtQ a;
    a.poses = compute_forward_kinematics(robot, q);
    a.screws = compute_screws(robot, a.poses);
    a.det_J = *compute_jacobian_properties(compute_tool_jacobian(a.poses, a.screws)).determinant;
    return a;
}

// A random arm with a spherical wrist in the standard convention: a4 = a5 = d5 = 0 puts O4 = O5
// on the axes of joints 4, 5 and 6 (z3, z4, z5).
Robot spherical_wrist_arm(test::RandomStates& random) {
    Robot robot = random.chain(6, DhConvention::Standard);
    for (int i = 3; i < 6; ++i) robot.joints[i].dh.type = JointType::Revolute;
    for (int i = 3; i < 6; ++i) robot.joints[i].limits = {-kPi, kPi, 2, 4, 4};
    robot.joints[3].dh.a = 0.0;
    robot.joints[4].dh.a = 0.0;
    robot.joints[4].dh.d = 0.0;
    return robot;
}

}  // namespace

TEST_CASE("Course robot: det J = -d3 cos q5, arm factor d3, wrist factor cos q5",
          "[singularities][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(471);
    for (int k = 0; k < 1000; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const AtQ a = at(robot, q);
        const WristDecoupling w = compute_wrist_decoupling(a.screws);
        const double d3 = joint_d(robot.joints[2].dh, q[2]);
        CAPTURE(q);
        REQUIRE(w.spherical_wrist);
        CHECK(max_abs(w.wrist_centre_0 - a.poses.M_0[4].p) < 1e-12);
        CHECK(w.arm_factor == Approx(d3).epsilon(1e-12));
        CHECK(w.wrist_factor == Approx(std::cos(q[4])).margin(1e-12));
        CHECK(a.det_J == Approx(-d3 * std::cos(q[4])).margin(1e-12));
        CHECK(a.det_J == Approx(-w.arm_factor * w.wrist_factor).margin(1e-12));
    }
}

TEST_CASE("Random spherical-wrist arms: det J = -arm factor · wrist factor", "[singularities]") {
    test::RandomStates random(472);
    for (int k = 0; k < 200; ++k) {
        const Robot robot = spherical_wrist_arm(random);
        const Eigen::VectorXd q = random.configuration(robot);
        const AtQ a = at(robot, q);
        const WristDecoupling w = compute_wrist_decoupling(a.screws);
        CAPTURE(k, q);
        REQUIRE(w.spherical_wrist);
        CHECK(a.det_J == Approx(-w.arm_factor * w.wrist_factor).epsilon(1e-10).margin(1e-13));
    }
}

TEST_CASE("No spherical wrist: a general 6-joint chain, or n ≠ 6", "[singularities]") {
    test::RandomStates random(473);
    const Robot general = random.chain(6);
    const Eigen::VectorXd q = random.configuration(general);
    CHECK_FALSE(compute_wrist_decoupling(at(general, q).screws).spherical_wrist);
    const Robot two = test::planar_2r(1, 1);
    const ChainPoses poses = compute_forward_kinematics(two, Eigen::VectorXd::Zero(2));
    CHECK_FALSE(compute_wrist_decoupling(compute_screws(two, poses)).spherical_wrist);
}

TEST_CASE("Course robot sweeps: det J follows q3 and q5 only", "[singularities][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(474);
    const Eigen::VectorXd q = random.configuration(robot);
    for (int joint = 1; joint <= 6; ++joint) {
        const JointLimits& limits = robot.joints[joint - 1].limits;
        std::vector<double> values;
        for (int k = 0; k <= 8; ++k)
            values.push_back(limits.q_min + k * (limits.q_max - limits.q_min) / 8);
        const std::vector<double> dets = compute_determinant_sweep(robot, q, joint, values);
        REQUIRE(dets.size() == values.size());
        for (std::size_t k = 0; k < values.size(); ++k) {
            Eigen::VectorXd q_k = q;
            q_k[joint - 1] = values[k];
            const double expected = -joint_d(robot.joints[2].dh, q_k[2]) * std::cos(q_k[4]);
            CAPTURE(joint, values[k]);
            CHECK(dets[k] == Approx(expected).margin(1e-12));
        }
    }
    CHECK_THROWS_AS(compute_determinant_sweep(robot, q, 7, {0.0}), std::out_of_range);
}
