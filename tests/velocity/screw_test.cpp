// SPDX-License-Identifier: MIT
#include "velocity/screw.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"
#include "math/homogeneous.hpp"
#include "math/tolerances.hpp"
#include "support/dense_oracles.hpp"
#include "support/random_states.hpp"
#include "velocity/motion_fixtures.hpp"

using namespace robomech;
using robomech::kFiniteDifferenceTol;
using robomech::kKinematicsTol;
using namespace robomech::test::dense;
using robomech::test::max_abs;
using namespace robomech::test::dense;

TEST_CASE("Screw matrices in the joint's own frame, by hand", "[screw]") {
    Eigen::Matrix4d revolute = Eigen::Matrix4d::Zero();
    revolute(0, 1) = -1;
    revolute(1, 0) = 1;
    Eigen::Matrix4d prismatic = Eigen::Matrix4d::Zero();
    prismatic(2, 3) = 1;
    CHECK(make_screw_matrix_in_own_frame(JointType::Revolute).to_matrix() == revolute);
    CHECK(make_screw_matrix_in_own_frame(JointType::Prismatic).to_matrix() == prismatic);
}

TEST_CASE("A revolute axis through P moves the body point at the origin with P x u", "[screw]") {
    // Axis along y through P = (2, 0, 0): turning at 1 rad/s, the point at the origin moves with
    // ω × (0 - P) = (0, 1, 0) × (-2, 0, 0) = (0, 0, 2).
    const MotionMatrix L_structured =
        make_screw_matrix(JointType::Revolute, Eigen::Vector3d::UnitY(), Eigen::Vector3d(2, 0, 0));
    const Eigen::Matrix4d L = L_structured.to_matrix();
    CHECK(max_abs(L.topRightCorner<3, 1>() - Eigen::Vector3d(0, 0, 2)) == 0.0);
    CHECK(max_abs(L * Eigen::Vector4d(2, 5, 0, 1)) == 0.0);  // points on the axis stand still
    const ScrewAxis axis = to_screw_axis(L_structured);
    CHECK(axis.type == JointType::Revolute);
    CHECK(max_abs(axis.direction - Eigen::Vector3d::UnitY()) < 1e-15);
    CHECK(max_abs(axis.point - Eigen::Vector3d(2, 0, 0)) < 1e-15);
}

TEST_CASE("Planar 2R: L01 about z0 at the origin, L02 about z1 at the elbow", "[screw]") {
    const Robot robot = test::planar_2r(0.5, 0.3);
    Eigen::VectorXd q(2);
    q << 0.7, -1.1;
    const ChainScrews screws = compute_screws(robot, compute_forward_kinematics(robot, q));
    const Eigen::Vector3d elbow(0.5 * std::cos(0.7), 0.5 * std::sin(0.7), 0);
    CHECK(max_abs(screws.L_0[1].to_matrix() -
                  make_screw_matrix_in_own_frame(JointType::Revolute).to_matrix()) == 0.0);
    CHECK(max_abs(
              screws.L_0[2].to_matrix() -
              make_screw_matrix(JointType::Revolute, Eigen::Vector3d::UnitZ(), elbow).to_matrix()) <
          kKinematicsTol);
}

TEST_CASE("L0i is the axis of joint i: the z axis of frame i-1 (standard) or i (modified)",
          "[screw]") {
    test::RandomStates random(401);
    for (int n = 1; n <= 12; ++n)
        for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
            const Robot robot = random.chain(n, convention);
            for (int k = 0; k < 5; ++k) {
                const Eigen::VectorXd q = random.configuration(robot);
                const ChainPoses poses = compute_forward_kinematics(robot, q);
                const ChainScrews screws = compute_screws(robot, poses);
                CAPTURE(n, convention == DhConvention::Standard, q);
                for (int i = 1; i <= n; ++i) {
                    const Eigen::Matrix4d M =
                        poses.M_0[joint_axis_frame(convention, i)].to_matrix();
                    const Eigen::Matrix4d expected =
                        make_screw_matrix(robot.joints[i - 1].dh.type, M.block<3, 1>(0, 2),
                                          M.block<3, 1>(0, 3))
                            .to_matrix();
                    CHECK(max_abs(screws.L_0[i].to_matrix() - expected) < kKinematicsTol);
                    CHECK(screws.types[i] == robot.joints[i - 1].dh.type);
                }
            }
        }
}

TEST_CASE("L0i = ∂M0n/∂qi · M0n⁻¹ by finite differences, both conventions", "[screw]") {
    test::RandomStates random(402);
    for (int n = 1; n <= 12; ++n)
        for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
            const Robot robot = random.chain(n, convention);
            const Eigen::VectorXd q = random.configuration(robot);
            const ChainPoses poses = compute_forward_kinematics(robot, q);
            const ChainScrews screws = compute_screws(robot, poses);
            for (int i = 1; i <= n; ++i) {
                const auto M_0_n = [&](double t) -> Eigen::MatrixXd {
                    Eigen::VectorXd q_t = q;
                    q_t[i - 1] += t;
                    return compute_forward_kinematics(robot, q_t).M_0[n].to_matrix();
                };
                const Eigen::Matrix4d L_fd =
                    test::differentiate(M_0_n) * invert_homogeneous(poses.M_0[n].to_matrix());
                CAPTURE(n, i, convention == DhConvention::Standard, q);
                CHECK(max_abs(screws.L_0[i].to_matrix() - L_fd) < kFiniteDifferenceTol);
            }
        }
}

TEST_CASE("The course's change of frame L(2) = M21 L(1) M12 agrees with going through frame 0",
          "[screw][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(403);
    for (int k = 0; k < 50; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        const ChainScrews screws = compute_screws(robot, poses);
        for (int i = 1; i <= 6; ++i) {
            // Joint i's screw seen from frame 1 and from frame 2.
            const Eigen::Matrix4d L_in_1 =
                to_frame(invert_homogeneous(poses.M_0[1].to_matrix()), screws.L_0[i].to_matrix());
            const Eigen::Matrix4d L_in_2 =
                to_frame(invert_homogeneous(poses.M_0[2].to_matrix()), screws.L_0[i].to_matrix());
            const Eigen::Matrix4d M_2_1 = compute_relative_pose(poses, 2, 1).to_matrix();
            CAPTURE(q, i);
            CHECK(max_abs(to_frame(M_2_1, L_in_1) - L_in_2) < kKinematicsTol);
        }
    }
}

TEST_CASE("make_axial_vector undoes make_cross_product_matrix and ignores a symmetric part",
          "[screw]") {
    const Eigen::Vector3d u(0.3, -1.2, 2.5);
    CHECK(max_abs(make_axial_vector(make_cross_product_matrix(u)) - u) == 0.0);
    const Eigen::Vector3d x(-0.4, 0.9, 0.1);
    CHECK(max_abs(make_cross_product_matrix(u) * x - u.cross(x)) < 1e-15);
    CHECK(max_abs(make_axial_vector(make_cross_product_matrix(u) + Eigen::Matrix3d::Ones()) - u) <
          1e-15);
}

TEST_CASE("compute_screw_matrices refuses poses of another robot", "[screw]") {
    const Robot robot = test::planar_2r(1, 1);
    const ChainPoses poses = compute_forward_kinematics(test::one_joint(JointType::Revolute, 1),
                                                        Eigen::VectorXd::Zero(1));
    CHECK_THROWS_AS(compute_screws(robot, poses), std::invalid_argument);
}
