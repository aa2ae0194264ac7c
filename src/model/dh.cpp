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

RigidTransform make_dh_transform(DhConvention convention, const DhRow& row, double ct, double st,
                                 double d) {
    const double ca = row.cos_alpha(), sa = row.sin_alpha(), a = row.a;
    RigidTransform M;
    if (convention == DhConvention::Standard) {
        M.R << ct, -st * ca, st * sa,  //
            st, ct * ca, -ct * sa,     //
            0.0, sa, ca;
        M.p << a * ct, a * st, d;
    } else {
        M.R << ct, -st, 0.0,        //
            st * ca, ct * ca, -sa,  //
            st * sa, ct * sa, ca;
        M.p << a, -d * sa, d * ca;
    }
    return M;
}

RigidTransform make_dh_transform(DhConvention convention, const DhRow& row, double q) {
    const double theta = joint_theta(row, q);
    return make_dh_transform(convention, row, std::cos(theta), std::sin(theta), joint_d(row, q));
}

RigidTransform compose_with_dh_transform(const RigidTransform& M, DhConvention convention,
                                         const DhRow& row, double ct, double st, double d) {
    const double ca = row.cos_alpha(), sa = row.sin_alpha();
    const auto x = M.R.col(0), y = M.R.col(1), z = M.R.col(2);
    RigidTransform out;
    if (convention == DhConvention::Standard) {
        const Eigen::Vector3d x1 = ct * x + st * y;  // R Rz(θ)
        const Eigen::Vector3d y1 = ct * y - st * x;
        out.R.col(0) = x1;
        out.R.col(1) = ca * y1 + sa * z;  // · Rx(α)
        out.R.col(2) = ca * z - sa * y1;
        out.p = M.p + row.a * x1 + d * z;
    } else {
        const Eigen::Vector3d y1 = ca * y + sa * z;  // R Rx(α)
        const Eigen::Vector3d z1 = ca * z - sa * y;
        out.R.col(0) = ct * x + st * y1;  // · Rz(θ)
        out.R.col(1) = ct * y1 - st * x;
        out.R.col(2) = z1;
        out.p = M.p + row.a * x + d * z1;
    }
    return out;
}

std::string to_string(JointType type) {
    return type == JointType::Revolute ? "revolute" : "prismatic";
}

std::string to_string(DhConvention convention) {
    return convention == DhConvention::Standard ? "standard" : "modified";
}

}  // namespace robomech
