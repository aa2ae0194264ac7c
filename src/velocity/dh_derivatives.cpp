// SPDX-License-Identifier: MIT
#include "velocity/dh_derivatives.hpp"

#include <cmath>

#include "math/units.hpp"
#include "model/dh.hpp"

namespace robomech {
namespace {

// ∂M/∂θ of the closed forms in model/dh.cpp. Every entry is A cos θ + B sin θ, whose derivative
// is the same expression taken at θ + 90°: so ∂²M/∂θ² is this function at θ + 90°.
Matrix4 d_by_dtheta(DhConvention convention, const DhRow& row, Real theta) {
    const Real ct = cos(theta), st = sin(theta);
    const Real ca = row.cos_alpha(), sa = row.sin_alpha();
    const Real a = row.a;
    Matrix4 D;
    if (convention == DhConvention::Standard) {
        // clang-format off
        D << -st, -ct * ca, ct * sa, -a * st,
             ct, -st * ca, st * sa, a * ct,
             0, 0, 0, 0,
             0, 0, 0, 0;
        // clang-format on
    } else {
        // clang-format off
        D << -st, -ct, 0, 0,
             ct * ca, -st * ca, 0, 0,
             ct * sa, -st * sa, 0, 0,
             0, 0, 0, 0;
        // clang-format on
    }
    return D;
}

Matrix4 d_by_dd(DhConvention convention, const DhRow& row) {
    Matrix4 D = Matrix4::Zero();
    if (convention == DhConvention::Standard) {
        D(2, 3) = 1.0;
    } else {
        D(1, 3) = -row.sin_alpha();
        D(2, 3) = row.cos_alpha();
    }
    return D;
}

}  // namespace

Matrix4 make_dh_transform_derivative(DhConvention convention, const DhRow& row, Real q) {
    if (row.type == JointType::Prismatic) return d_by_dd(convention, row);
    return d_by_dtheta(convention, row, joint_theta(row, q));
}

Matrix4 make_dh_transform_second_derivative(DhConvention convention, const DhRow& row, Real q) {
    if (row.type == JointType::Prismatic) return Matrix4::Zero();
    return d_by_dtheta(convention, row, joint_theta(row, q) + kPi / 2);
}

}  // namespace robomech
