// SPDX-License-Identifier: MIT
#include "support/random_states.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "math/units.hpp"

namespace robomech::test {

double RandomStates::uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
}

Eigen::VectorXd RandomStates::uniform_vector(int n, double lo, double hi) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = uniform(lo, hi);
    return v;
}

Eigen::VectorXd RandomStates::configuration(const Robot& robot) {
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i)
        q[i] = uniform(robot.joints[i].limits.q_min, robot.joints[i].limits.q_max);
    return q;
}

Eigen::VectorXd RandomStates::velocities(const Robot& robot) {
    Eigen::VectorXd qd(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
        const double v = robot.joints[i].limits.v_max;
        qd[i] = uniform(-v, v);
    }
    return qd;
}

Eigen::VectorXd RandomStates::accelerations(const Robot& robot) {
    Eigen::VectorXd qdd(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
        const double a = robot.joints[i].limits.a_max;
        qdd[i] = uniform(-a, a);
    }
    return qdd;
}

Eigen::Matrix3d RandomStates::rotation() {
    std::normal_distribution<double> gauss(0.0, 1.0);
    Eigen::Quaterniond quat(gauss(engine_), gauss(engine_), gauss(engine_), gauss(engine_));
    quat.normalize();
    return quat.toRotationMatrix();
}

Eigen::Matrix3d RandomStates::inertia_about_com(double mass) {
    // A solid box of random sides has principal moments that satisfy the triangle inequality.
    const double x = uniform(0.02, 0.6), y = uniform(0.02, 0.6), z = uniform(0.02, 0.6);
    const Eigen::Vector3d principal =
        mass / 12.0 * Eigen::Vector3d(y * y + z * z, x * x + z * z, x * x + y * y);
    const Eigen::Matrix3d R = rotation();
    const Eigen::Matrix3d I = R * principal.asDiagonal() * R.transpose();
    return 0.5 * (I + I.transpose());
}

Robot RandomStates::chain(int n, DhConvention convention) {
    Robot robot;
    robot.name = "random chain of " + std::to_string(n);
    robot.source = "<random>";
    robot.convention = convention;
    constexpr double pi = kPi;
    for (int i = 0; i < n; ++i) {
        Joint joint;
        joint.name = "joint " + std::to_string(i + 1);
        joint.dh.type = uniform(0.0, 1.0) < 0.3 ? JointType::Prismatic : JointType::Revolute;
        joint.dh.theta = uniform(-pi, pi);
        joint.dh.d = uniform(-0.5, 0.5);
        joint.dh.a = uniform(-0.5, 0.5);
        joint.dh.set_alpha(uniform(-pi, pi));
        if (joint.dh.type == JointType::Revolute) {
            joint.limits = {-pi, pi, 2.0, 4.0, 4.0};
            joint.armature = uniform(0.0, 0.5);
        } else {
            joint.limits = {-0.3, 0.7, 0.5, 1.0, 1.0};
            joint.armature = uniform(0.0, 3.0);
        }
        robot.joints.push_back(joint);

        Link link;
        link.name = "link " + std::to_string(i + 1);
        link.inertia.mass = uniform(0.2, 20.0);
        link.inertia.com_in_link = uniform_vector(3, -0.4, 0.4);
        link.inertia.inertia_about_com = inertia_about_com(link.inertia.mass);
        robot.links.push_back(link);
    }
    robot.M_n_t = RigidTransform();
    robot.M_n_t.R = rotation();
    robot.M_n_t.p = uniform_vector(3, -0.2, 0.2);
    robot.payload.full_load.mass = uniform(0.1, 3.0);
    robot.payload.full_load.com_in_link = uniform_vector(3, -0.2, 0.2);
    robot.payload.full_load.inertia_about_com = inertia_about_com(robot.payload.full_load.mass);
    robot.payload.ratio = uniform(0.0, 1.0);
    const Eigen::Vector3d g = rotation() * Eigen::Vector3d(0.0, 0.0, -9.81);
    robot.gravity_in_0 = g;
    return robot;
}

std::vector<Robot> RandomStates::robots_under_test(const Robot& course_robot) {
    std::vector<Robot> robots = {course_robot};
    for (int n = 2; n <= 12; ++n) {
        robots.push_back(chain(n, DhConvention::Standard));
        robots.push_back(chain(n, DhConvention::Modified));
    }
    return robots;
}

Robot make_single_joint_robot(JointType type, double mass, const Eigen::Vector3d& com) {
    Robot robot;
    robot.name = std::string("single ") + (type == JointType::Revolute ? "revolute" : "prismatic");
    Joint joint;
    joint.dh.type = type;
    joint.limits = {-100, 100, 1, 1, 1};
    Link link;
    link.inertia.mass = mass;
    link.inertia.com_in_link = com;
    link.inertia.inertia_about_com = 0.01 * Eigen::Matrix3d::Identity();
    robot.joints = {joint};
    robot.links = {link};
    robot.payload.full_load.mass = 0.0;
    return robot;
}

}  // namespace robomech::test
