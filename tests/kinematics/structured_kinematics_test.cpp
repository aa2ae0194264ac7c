// SPDX-License-Identifier: MIT
// Forward kinematics writes into storage the caller owns: a reused ChainPoses is rewritten bit
// for bit, whatever chain it held before, and a twist changed with set_alpha carries its new
// cosine and sine into the frames (the product of the elementary matrices is the oracle).
#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/homogeneous.hpp"
#include "math/tolerances.hpp"
#include "model/dh.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("A reused ChainPoses is rewritten bit for bit", "[kinematics][structured]") {
    test::RandomStates random(912);
    ChainPoses reused;
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const Eigen::VectorXd q = random.configuration(robot);
        CAPTURE(robot.name, to_string(robot.convention), q.transpose());
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        compute_forward_kinematics(robot, q, reused);
        REQUIRE(reused.M_0.size() == poses.M_0.size());
        for (int i = 0; i <= robot.dof(); ++i) {
            CHECK(reused.M_0[i].to_matrix() == poses.M_0[i].to_matrix());
            CHECK(reused.M_im1_i[i].to_matrix() == poses.M_im1_i[i].to_matrix());
        }
        CHECK(reused.M_0_t.to_matrix() == poses.M_0_t.to_matrix());
    }
}

TEST_CASE("A twist changed with set_alpha moves the frames with it", "[kinematics][structured]") {
    test::RandomStates random(913);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        Robot bent = robot;
        DhRow& row = bent.joints[0].dh;
        row.set_alpha(row.alpha() + 0.3);
        const Eigen::VectorXd q = random.configuration(bent);
        CAPTURE(robot.name, to_string(robot.convention), q.transpose());
        const double theta = joint_theta(row, q[0]), d = joint_d(row, q[0]);
        const Eigen::Matrix4d oracle = bent.convention == DhConvention::Standard
                                           ? Eigen::Matrix4d(make_Rz(theta) * make_Tz(d) *
                                                             make_Tx(row.a) * make_Rx(row.alpha()))
                                           : Eigen::Matrix4d(make_Rx(row.alpha()) * make_Tx(row.a) *
                                                             make_Rz(theta) * make_Tz(d));
        const ChainPoses poses = compute_forward_kinematics(bent, q);
        CHECK((poses.M_im1_i[1].to_matrix() - oracle).cwiseAbs().maxCoeff() <=
              robomech::kKinematicsTol);
    }
}
