// SPDX-License-Identifier: MIT
#include "velocity/motion_fixtures.hpp"

#include "math/homogeneous.hpp"
#include "math/units.hpp"
#include "support/dense_oracles.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech::test {

using namespace dense;

Eigen::MatrixXd differentiate(const std::function<Eigen::MatrixXd(double)>& f, double h) {
    return (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h);
}

Eigen::MatrixXd differentiate_twice(const std::function<Eigen::MatrixXd(double)>& f, double h) {
    return (-f(-2 * h) + 16 * f(-h) - 30 * f(0) + 16 * f(h) - f(2 * h)) / (12 * h * h);
}

Eigen::VectorXd joint_path(const MotionState& s, double t) {
    return s.q + s.qd * t + 0.5 * s.qdd * t * t;
}

ChainMotion compute_chain_motion(const Robot& robot, const MotionState& s) {
    ChainMotion m;
    m.poses = compute_forward_kinematics(robot, s.q);
    m.screws = compute_screws(robot, m.poses);
    m.velocities = compute_velocities(m.screws, s.qd);
    m.accelerations = compute_accelerations(m.screws, m.velocities, s.qdd);
    return m;
}

DifferencedMotion difference_motion(const Robot& robot, const MotionState& s) {
    const ChainPoses now = compute_forward_kinematics(robot, s.q);
    DifferencedMotion motion;
    for (int i = 0; i <= robot.dof(); ++i) {
        const auto M_0_i = [&](double t) -> Eigen::MatrixXd {
            return compute_forward_kinematics(robot, joint_path(s, t)).M_0[i].to_matrix();
        };
        const Eigen::Matrix4d M_i_0 = now.M_0[i].inverse().to_matrix();
        motion.W_0.push_back(differentiate(M_0_i) * M_i_0);
        motion.H_0.push_back(differentiate_twice(M_0_i) * M_i_0);
    }
    return motion;
}

Eigen::MatrixXd difference_tool_jacobian(const Robot& robot, const Eigen::VectorXd& q) {
    const Eigen::Matrix4d M_0_t = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
    const Eigen::Matrix4d M_t_0 = invert_homogeneous(M_0_t);
    Eigen::MatrixXd J(6, robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
        const auto M = [&](double t) -> Eigen::MatrixXd {
            Eigen::VectorXd q_t = q;
            q_t[i] += t;
            return compute_forward_kinematics(robot, q_t).M_0_t.to_matrix();
        };
        const Eigen::Matrix4d W = differentiate(M) * M_t_0;  // ∂M0t/∂qi · M0t⁻¹
        J.col(i) << make_angular_velocity(W), make_point_velocity(W, M_0_t.topRightCorner<3, 1>());
    }
    return J;
}

Eigen::Matrix4d twin_velocity_matrix(const TwinBodyMotion& body) {
    return make_velocity_matrix(body.w_GB, body.v_GB, body.X_GB.topRightCorner<3, 1>()).to_matrix();
}

Eigen::Matrix4d twin_acceleration_matrix(const TwinBodyMotion& body) {
    return make_acceleration_matrix(body.b_GB, body.w_GB, body.a_GB,
                                    body.X_GB.topRightCorner<3, 1>())
        .to_matrix();
}

namespace {

Link plain_link() {
    Link link;
    link.inertia.mass = 1.0;
    link.inertia.inertia_about_com = 0.01 * Eigen::Matrix3d::Identity();
    return link;
}
}  // namespace

Robot one_joint(JointType type, double a) {
    Robot robot;
    robot.name = "one joint";
    Joint joint;
    joint.dh = {type, 0.0, 0.0, a, 0.0};
    joint.limits = type == JointType::Revolute ? JointLimits{-kPi, kPi, 2, 4, 4}
                                               : JointLimits{-0.5, 0.5, 0.5, 1, 1};
    robot.joints.push_back(joint);
    robot.links.push_back(plain_link());
    return robot;
}

Robot planar_2r(double l1, double l2) {
    Robot robot;
    robot.name = "planar 2R";
    for (const double length : {l1, l2}) {
        Joint joint;
        joint.dh = {JointType::Revolute, 0.0, 0.0, length, 0.0};
        joint.limits = {-kPi, kPi, 2, 4, 4};
        robot.joints.push_back(joint);
        robot.links.push_back(plain_link());
    }
    return robot;
}

}  // namespace robomech::test
