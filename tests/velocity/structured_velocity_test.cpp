// SPDX-License-Identifier: MIT
// The screws, the W/H recursion and the Jacobian on the structured matrices equal the course's
// 4x4 formulas written out densely here: L0i = M0k L(i) M0k⁻¹, W0i = W0,i-1 + L0i q̇i,
// H0i = H0,i-1 + L0i q̈i + W(i-1,i)² + 2 W0,i-1 W(i-1,i), J's columns [axial(L0i); L0i P].
#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/tolerances.hpp"
#include "model/dh.hpp"
#include "support/dense_oracles.hpp"
#include "support/random_states.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

using namespace robomech;
using robomech::kKinematicsTol;
using robomech::kMotionTol;
using namespace robomech::test::dense;

TEST_CASE("Screws, W, H and the Jacobian equal the course's dense 4x4 formulas",
          "[velocity][structured]") {
    test::RandomStates random(921);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const int n = robot.dof();
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::VectorXd qd = random.velocities(robot);
        const Eigen::VectorXd qdd = random.accelerations(robot);
        CAPTURE(robot.name, to_string(robot.convention), q.transpose(), qd.transpose());
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        const ChainScrews screws = compute_screws(robot, poses);
        const ChainVelocities velocities = compute_velocities(screws, qd);
        const ChainAccelerations accelerations = compute_accelerations(screws, velocities, qdd);

        Eigen::Matrix4d W_0_dense = Eigen::Matrix4d::Zero(), H_0_dense = Eigen::Matrix4d::Zero();
        Eigen::MatrixXd J_dense(6, n);
        for (int i = 1; i <= n; ++i) {
            const int k = joint_axis_frame(robot.convention, i);
            const Eigen::Matrix4d L =
                to_frame(poses.M_0[k].to_matrix(),
                         make_screw_matrix_in_own_frame(robot.joints[i - 1].dh.type).to_matrix());
            const Eigen::Matrix4d W_rel = L * qd[i - 1];
            const Eigen::Matrix4d H_rel = L * qdd[i - 1] + W_rel * W_rel;
            H_0_dense += H_rel + 2.0 * W_0_dense * W_rel;
            W_0_dense += W_rel;
            J_dense.col(i - 1) << make_angular_velocity(L), make_point_velocity(L, poses.M_0_t.p);
            CHECK((screws.L_0[i].to_matrix() - L).cwiseAbs().maxCoeff() <= kKinematicsTol);
            CHECK((velocities.W_0[i].to_matrix() - W_0_dense).cwiseAbs().maxCoeff() <= kMotionTol);
            CHECK((accelerations.H_im1_i_in_0[i].to_matrix() - H_rel).cwiseAbs().maxCoeff() <=
                  kMotionTol);
            CHECK((accelerations.H_0[i].to_matrix() - H_0_dense).cwiseAbs().maxCoeff() <=
                  kMotionTol);
        }
        CHECK((compute_tool_jacobian(robot, q) - J_dense).cwiseAbs().maxCoeff() <= kKinematicsTol);
    }
}
