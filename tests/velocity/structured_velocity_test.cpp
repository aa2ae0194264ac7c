// SPDX-License-Identifier: MIT
// The structured screws, motion recursion and Jacobian from the joint state equal the course's
// 4x4 route: L0i = M0k L(i) M0k⁻¹, W and H by Legnani's recursion, J's columns from L0i.
#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "model/dh.hpp"
#include "support/random_states.hpp"
#include "support/tolerances.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

using namespace robomech;
using robomech::test::kKinematicsTol;
using robomech::test::kMotionTol;

TEST_CASE("Structured screws, W, H and the Jacobian equal the 4x4 route", "[velocity][structured]") {
    test::RandomStates random(921);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const int n = robot.dof();
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::VectorXd qd = random.velocities(robot);
        const Eigen::VectorXd qdd = random.accelerations(robot);
        CAPTURE(robot.name, to_string(robot.convention), q.transpose(), qd.transpose());
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        const ChainScrews screws = compute_screw_matrices(robot, poses);
        const ChainVelocities velocities = compute_velocities(screws, qd);
        const ChainAccelerations accelerations = compute_accelerations(screws, velocities, qdd);

        std::vector<RigidTransform> M_0(n + 1);
        std::vector<MotionMatrix> L_0(n + 1), W_0(n + 1);
        std::vector<AccelerationMatrix> H_0(n + 1);
        compute_frames(robot, q, M_0);
        compute_screws(robot, M_0, L_0);
        compute_motion(L_0, qd, &qdd, W_0, H_0);
        for (int i = 1; i <= n; ++i) {
            const int k = joint_axis_frame(robot.convention, i);
            const Eigen::Matrix4d dense_L =
                to_frame(poses.M_0[k], make_screw_matrix_in_own_frame(robot.joints[i - 1].dh.type));
            CHECK((L_0[i].to_matrix() - dense_L).cwiseAbs().maxCoeff() <= kKinematicsTol);
            CHECK((W_0[i].to_matrix() - velocities.W_0[i]).cwiseAbs().maxCoeff() <= kMotionTol);
            CHECK((H_0[i].to_matrix() - accelerations.H_0[i]).cwiseAbs().maxCoeff() <= kMotionTol);
            // The course's H(i-1,i) = L0i q̈i + W(i-1,i)², densely.
            const Eigen::Matrix4d& W_rel = velocities.W_rel_in_0[i];
            CHECK((accelerations.H_rel_in_0[i] - (dense_L * qdd[i - 1] + W_rel * W_rel))
                      .cwiseAbs()
                      .maxCoeff() <= kMotionTol);
        }
        const Eigen::MatrixXd J = compute_tool_jacobian(robot, q);
        CHECK((J - compute_tool_jacobian(poses, screws)).cwiseAbs().maxCoeff() <= kKinematicsTol);
    }
}
