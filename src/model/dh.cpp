// SPDX-License-Identifier: MIT
#include "model/dh.hpp"

#include <cmath>

namespace robomech {

double joint_theta(const DhRow& row, double q) {
    return row.type == JointType::Revolute ? q + row.theta : row.theta;
}

double joint_d(const DhRow& row, double q) {
    return row.type == JointType::Prismatic ? q + row.d : row.d;
}

Eigen::Matrix4d make_dh_transform(DhConvention convention, const DhRow& row, double q) {
    const double theta = joint_theta(row, q);
    const double d = joint_d(row, q);
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = std::cos(row.alpha), sa = std::sin(row.alpha);
    const double a = row.a;
    Eigen::Matrix4d M;
    if (convention == DhConvention::Standard) {
        M << ct, -st * ca, st * sa, a * ct,
             st, ct * ca, -ct * sa, a * st,
             0, sa, ca, d,
             0, 0, 0, 1;
    } else {
        M << ct, -st, 0, a,
             st * ca, ct * ca, -sa, -d * sa,
             st * sa, ct * sa, ca, d * ca,
             0, 0, 0, 1;
    }
    return M;
}

std::string to_string(JointType type) {
    return type == JointType::Revolute ? "revolute" : "prismatic";
}

std::string to_string(DhConvention convention) {
    return convention == DhConvention::Standard ? "standard" : "modified";
}

}  // namespace robomech
