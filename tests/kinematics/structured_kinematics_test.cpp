// SPDX-License-Identifier: MIT
// Forward kinematics runs on RigidTransform: its DH closed form equals model/dh.hpp's 4x4 one,
// compute_frames equals the 4x4 views of ChainPoses, and reusing a ChainPoses changes nothing.
#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "model/dh.hpp"
#include "support/random_states.hpp"
#include "support/tolerances.hpp"

using namespace robomech;

TEST_CASE("The DH rigid transform equals the DH matrix in both conventions", "[kinematics][structured]") {
    test::RandomStates random(911);
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified})
        for (int k = 0; k < 40; ++k) {
            DhRow row{k % 2 ? JointType::Revolute : JointType::Prismatic, random.uniform(-3, 3),
                      random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-3, 3)};
            const double q = random.uniform(-3, 3);
            CAPTURE(to_string(convention), k, q);
            const Eigen::Matrix4d structured =
                make_dh_rigid_transform(convention, row, q, std::cos(row.alpha), std::sin(row.alpha))
                    .to_matrix();
            CHECK((structured - make_dh_transform(convention, row, q)).cwiseAbs().maxCoeff() <= 1e-15);
        }
}

TEST_CASE("compute_frames equals the poses' 4x4 views, and a reused ChainPoses is rewritten",
          "[kinematics][structured]") {
    test::RandomStates random(912);
    ChainPoses reused;
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const Eigen::VectorXd q = random.configuration(robot);
        CAPTURE(robot.name, to_string(robot.convention), q.transpose());
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        std::vector<RigidTransform> M_0(robot.dof() + 1);
        const RigidTransform M_0_t = compute_frames(robot, q, M_0);
        for (int i = 0; i <= robot.dof(); ++i) CHECK(M_0[i].to_matrix() == poses.M_0[i]);
        CHECK(M_0_t.to_matrix() == poses.M_0_t);
        compute_forward_kinematics(robot, q, reused);
        REQUIRE(reused.M_0.size() == poses.M_0.size());
        for (int i = 0; i <= robot.dof(); ++i) {
            CHECK(reused.M_0[i] == poses.M_0[i]);
            CHECK(reused.M_prev[i] == poses.M_prev[i]);
        }
        CHECK(reused.M_0_t == poses.M_0_t);
        // The remembered twist cosines follow a changed robot.
        Robot bent = robot;
        bent.joints[0].dh.alpha += 0.3;
        const ChainPoses bent_poses = compute_forward_kinematics(bent, q);
        CHECK((bent_poses.M_prev[1] - make_dh_transform(bent.convention, bent.joints[0].dh, q[0]))
                  .cwiseAbs()
                  .maxCoeff() <= 1e-15);
    }
}
