// SPDX-License-Identifier: MIT
// change_dh_convention (model/dh_convention_change.hpp): the same robot in the other convention
// moves the same way and carries the same masses — the tool and every joint axis where they were
// in the base frame, M(q) and φ(q, q̇, q̈) under gravity unchanged — on random chains of both
// conventions with prismatic joints, payloads, tools, bases and gravity in any direction.
#include "model/dh_convention_change.hpp"

#include <catch2/catch.hpp>

#include "dynamics/joint_space_dynamics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/tolerances.hpp"
#include "support/matrix_checks.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

// A random chain with everything a change of convention must carry along set at random.
Robot make_convention_change_chain(test::RandomStates& random, int n, DhConvention convention) {
    Robot robot = random.chain(n, convention);
    robot.M_b_0 = {random.rotation(), random.uniform_vector(3, -1, 1)};
    robot.M_n_t = {random.rotation(), random.uniform_vector(3, -0.3, 0.3)};
    robot.gravity_in_0 = random.uniform_vector(3, -10, 10);
    robot.payload.full_load.mass = random.uniform(0.5, 5);
    robot.payload.full_load.com_in_link = random.uniform_vector(3, -0.2, 0.2);
    robot.payload.full_load.inertia_about_com =
        random.inertia_about_com(robot.payload.full_load.mass);
    robot.payload.ratio = random.uniform(0, 1);
    return robot;
}

// The tool frame in the base frame b.
Eigen::Matrix4d tool_in_base(const Robot& robot, const Eigen::VectorXd& q) {
    return (robot.M_b_0 * compute_forward_kinematics(robot, q).M_0_t).to_matrix();
}

}  // namespace

TEST_CASE("A robot in the other DH convention moves and weighs the same", "[model][dh]") {
    test::RandomStates random(881);
    for (const DhConvention from : {DhConvention::Standard, DhConvention::Modified})
        for (int k = 0; k < 60; ++k) {
            const Robot robot = make_convention_change_chain(random, 1 + k % 7, from);
            const DhConvention to =
                from == DhConvention::Standard ? DhConvention::Modified : DhConvention::Standard;
            const ConventionChange change = change_dh_convention(robot, to);
            const Robot& other = change.robot;
            REQUIRE(other.convention == to);
            REQUIRE(other.dof() == robot.dof());
            CHECK(test::max_abs((robot.M_b_0 * change.M_old_0_new_0).to_matrix() -
                                other.M_b_0.to_matrix()) <= kKinematicsTol);
            for (int s = 0; s < 5; ++s) {
                const Eigen::VectorXd q = random.configuration(robot);
                const Eigen::VectorXd qd = random.velocities(robot);
                const Eigen::VectorXd qdd = random.accelerations(robot);
                CAPTURE(k, robot.dof(), q);
                CHECK(test::max_abs(tool_in_base(robot, q) - tool_in_base(other, q)) <=
                      kKinematicsTol);
                const Eigen::MatrixXd M = compute_mass_matrix(robot, q, true);
                CHECK(test::rel_diff(compute_mass_matrix(other, q, true), M) <= kMassMatrixTol);
                const Eigen::VectorXd phi = compute_joint_actions(robot, q, qd, qdd);
                CHECK(test::rel_diff(compute_joint_actions(other, q, qd, qdd), phi) <=
                      kDynamicsTol);
            }
            // And back: the round trip is the same robot again, as it moves.
            const Robot back = change_dh_convention(other, from).robot;
            const Eigen::VectorXd q = random.configuration(robot);
            CHECK(test::max_abs(tool_in_base(back, q) - tool_in_base(robot, q)) <= kKinematicsTol);
        }
}

TEST_CASE("A robot already in the convention asked for comes back unchanged", "[model][dh]") {
    test::RandomStates random(882);
    const Robot robot = random.chain(5, DhConvention::Modified);
    const ConventionChange same = change_dh_convention(robot, DhConvention::Modified);
    CHECK(same.robot.convention == DhConvention::Modified);
    CHECK(same.M_old_0_new_0.to_matrix() == Eigen::Matrix4d::Identity());
    for (int i = 0; i < robot.dof(); ++i) {
        CHECK(same.robot.joints[i].dh.a == robot.joints[i].dh.a);
        CHECK(same.robot.joints[i].dh.alpha() == robot.joints[i].dh.alpha());
    }
}
