// SPDX-License-Identifier: MIT
#include "bench/mjcf_model.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cstdio>

#include "model/dh.hpp"

namespace robomech::bench {
namespace {

std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

std::string numbers(std::initializer_list<double> values) {
    std::string text;
    for (const double x : values) text += (text.empty() ? "" : " ") + number(x);
    return text;
}

// pos="x y z" quat="w x y z" of a homogeneous transform.
std::string placement(const Eigen::Matrix4d& M) {
    const Eigen::Quaterniond r(Eigen::Matrix3d(M.topLeftCorner<3, 3>()));
    return "pos=\"" + numbers({M(0, 3), M(1, 3), M(2, 3)}) + "\" quat=\"" +
           numbers({r.w(), r.x(), r.y(), r.z()}) + "\"";
}

// The inertial element of a link whose frame is `M_body_link` in the body.
std::string inertial(const LinkInertia& inertia, const Eigen::Matrix4d& M_body_link) {
    const Eigen::Matrix3d R = M_body_link.topLeftCorner<3, 3>();
    const Eigen::Vector3d com = R * inertia.com_in_link + M_body_link.topRightCorner<3, 1>();
    const Eigen::Matrix3d I = R * inertia.inertia_about_com * R.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(0.5 * (I + I.transpose()));
    Eigen::Matrix3d axes = principal.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
    Eigen::Matrix4d M_body_principal = Eigen::Matrix4d::Identity();
    M_body_principal.topLeftCorner<3, 3>() = axes;
    M_body_principal.topRightCorner<3, 1>() = com;
    const Eigen::Vector3d& moments = principal.eigenvalues();
    return "<inertial " + placement(M_body_principal) + " mass=\"" + number(inertia.mass) +
           "\" diaginertia=\"" + numbers({moments.x(), moments.y(), moments.z()}) + "\"/>";
}

}  // namespace

std::string make_mjcf(const Robot& robot) {
    const int n = robot.dof();
    const bool standard = robot.convention == DhConvention::Standard;
    const Eigen::Vector3d& g = robot.gravity_in_0;
    std::string xml =
        "<mujoco model=\"robomech\">\n"
        "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
        "  <option gravity=\"" +
        numbers({g.x(), g.y(), g.z()}) +
        "\">\n"
        "    <flag contact=\"disable\" limit=\"disable\" energy=\"enable\"/>\n"
        "  </option>\n"
        "  <worldbody>\n";
    Eigen::Matrix4d M_prev_at_zero = Eigen::Matrix4d::Identity();  // M(i-2,i-1)(0), standard
    for (int i = 1; i <= n; ++i) {
        const Joint& joint = robot.joints[i - 1];
        const Eigen::Matrix4d M_at_zero =
            make_dh_transform(robot.convention, joint.dh, 0.0).to_matrix();
        const std::string indent(2 * i + 2, ' ');
        xml += indent + "<body name=\"link" + std::to_string(i) + "\" " +
               placement(standard ? M_prev_at_zero : M_at_zero) + ">\n";
        xml += indent + "  <joint name=\"joint" + std::to_string(i) + "\" type=\"" +
               (joint.dh.type == JointType::Revolute ? "hinge" : "slide") +
               "\" pos=\"0 0 0\" axis=\"0 0 1\" limited=\"false\"/>\n";
        const Eigen::Matrix4d M_body_link = standard ? M_at_zero : Eigen::Matrix4d::Identity();
        xml += indent + "  " + inertial(make_link_inertia(robot, i), M_body_link) + "\n";
        if (i == n)
            xml += indent + "  <site name=\"" + kMjcfToolSite + "\" " +
                   placement(M_body_link * robot.M_n_t.to_matrix()) + "/>\n";
        M_prev_at_zero = M_at_zero;
    }
    for (int i = n; i >= 1; --i) xml += std::string(2 * i + 2, ' ') + "</body>\n";
    xml += "  </worldbody>\n</mujoco>\n";
    return xml;
}

}  // namespace robomech::bench
