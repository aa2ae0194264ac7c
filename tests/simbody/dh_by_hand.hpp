// SPDX-License-Identifier: MIT
// The DH link transform written out by hand with plain Eigen (no Simbody, no robomech
// kinematics), so the bridge's mobilizer frames and the twin's bodies have a reference:
//   standard  M(i-1,i) = Rz(θ) Tz(d) Tx(a) Rx(α)
//   modified  M(i-1,i) = Rx(α) Tx(a) Rz(θ) Tz(d)
// with θ = q + θ0 for a revolute joint and d = q + d0 for a prismatic one.
#pragma once

#include <Eigen/Geometry>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "model/robot.hpp"

namespace robomech::test {

inline Eigen::Matrix4d rotation_about(const Eigen::Vector3d& axis, double angle) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    return M;
}

inline Eigen::Matrix4d translation_by(const Eigen::Vector3d& p) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.topRightCorner<3, 1>() = p;
    return M;
}

inline Eigen::Matrix4d dh_by_hand(const DhRow& row, DhConvention convention, double q) {
    const bool revolute = row.type == JointType::Revolute;
    const double theta = revolute ? q + row.theta : row.theta;
    const double d = revolute ? row.d : q + row.d;
    const Eigen::Matrix4d Rz = rotation_about(Eigen::Vector3d::UnitZ(), theta);
    const Eigen::Matrix4d Tz = translation_by(d * Eigen::Vector3d::UnitZ());
    const Eigen::Matrix4d Tx = translation_by(row.a * Eigen::Vector3d::UnitX());
    const Eigen::Matrix4d Rx = rotation_about(Eigen::Vector3d::UnitX(), row.alpha());
    return convention == DhConvention::Standard ? Eigen::Matrix4d(Rz * Tz * Tx * Rx)
                                                : Eigen::Matrix4d(Rx * Tx * Rz * Tz);
}

// The pose of every DH frame 0..n in frame 0 at q, by the product of the rows.
inline std::vector<Eigen::Matrix4d> dh_chain_by_hand(const Robot& robot, const Eigen::VectorXd& q) {
    std::vector<Eigen::Matrix4d> poses{Eigen::Matrix4d::Identity()};
    for (int i = 0; i < robot.dof(); ++i)
        poses.push_back(poses.back() * dh_by_hand(robot.joints[i].dh, robot.convention, q[i]));
    return poses;
}

// A vector on one line with every digit, for CAPTURE.
inline std::string to_text(const Eigen::VectorXd& v) {
    std::ostringstream out;
    out << std::setprecision(17) << "[";
    for (int i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
    out << "]";
    return out.str();
}

}  // namespace robomech::test
