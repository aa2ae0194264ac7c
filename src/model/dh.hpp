// SPDX-License-Identifier: MIT
// The Denavit-Hartenberg matrix of one joint, M(i-1,i)(q_i): the pose of frame i in frame i-1.
// Course notes Part 1. Standard (distal, the course's):
//   M(i-1,i) = Rz(θi) Tz(di) Tx(ai) Rx(αi) = [cθ -sθcα sθsα a·cθ; sθ cθcα -cθsα a·sθ; 0 sα cα d; 0
//   0 0 1]
// Modified (Craig's, proximal):
//   M(i-1,i) = Rx(αi-1) Tx(ai-1) Rz(θi) Tz(di) = [cθ -sθ 0 a; sθcα cθcα -sα -d·sα; sθsα cθsα cα
//   d·cα; 0 0 0 1]
// with θi = q_i + θ (revolute) or di = q_i + d (prismatic). The one place the closed form is
// written: forward kinematics composes it (kinematics/forward_kinematics.cpp), the tests check it
// against the product of the elementary matrices (tests/model/dh_test.cpp).
#pragma once

#include <string>

#include "math/action_matrix.hpp"
#include "math/elementary_frame_change.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/real.hpp"
#include "math/rigid_transform.hpp"
#include "model/robot.hpp"

namespace robomech {

// θi and di of a row at joint value q: the variable one is q plus the constant part.
inline Real joint_theta(const DhRow& row, Real q) {
    return row.type == JointType::Revolute ? q + row.theta : row.theta;
}
inline Real joint_d(const DhRow& row, Real q) {
    return row.type == JointType::Prismatic ? q + row.d : row.d;
}

// cos θi, sin θi and di of a joint at its value: the numbers its M(i-1,i) is built from, kept by
// forward kinematics (ChainPoses::dh_values) for the recursions below.
struct DhJointValues {
    Real cos_theta = 1.0, sin_theta = 0.0, d = 0.0;  // d in m
};

// M(i-1,i) from cos θi, sin θi and di, written into M_im1_i: the closed form, used where θi's
// cosine and sine are already known. This and the next are inline and write into the caller's
// storage: forward kinematics runs them once per joint, and returning 12 numbers through a
// temporary cost more than their products (measured: 170 -> 133 ns for the course robot).
inline void make_dh_transform(DhConvention convention, const DhRow& row,
                              const DhJointValues& values, RigidTransform& M_im1_i) {
    const Real ct = values.cos_theta, st = values.sin_theta, d = values.d;
    const Real ca = row.cos_alpha(), sa = row.sin_alpha(), a = row.a;
    Matrix3& R = M_im1_i.R;
    if (convention == DhConvention::Standard) {
        R << ct, -st * ca, st * sa,  //
            st, ct * ca, -ct * sa,   //
            0.0, sa, ca;
        M_im1_i.p << a * ct, a * st, d;
    } else {
        R << ct, -st, 0.0,          //
            st * ca, ct * ca, -sa,  //
            st * sa, ct * sa, ca;
        M_im1_i.p << a, -d * sa, d * ca;
    }
}
// M(i-1,i) for the row at joint value q (rad or m).
RigidTransform make_dh_transform(DhConvention convention, const DhRow& row, Real q);

// M0,i = M0,i-1 · M(i-1,i), written into M_0_i (which must not be M_0_im1), as the product by
// its elementary rotations (standard: R0,i-1 Rz(θ) Rx(α), p + a x' + d z; modified:
// R0,i-1 Rx(α) Rz(θ), p + a x + d z''), which takes half the products of a general one.
// The forward-kinematics recursion's step; tests/model/dh_test.cpp checks it against the product.
inline void compose_with_dh_transform(const RigidTransform& M_0_im1, DhConvention convention,
                                      const DhRow& row, const DhJointValues& values,
                                      RigidTransform& M_0_i) {
    const Real ct = values.cos_theta, st = values.sin_theta, d = values.d;
    const Real ca = row.cos_alpha(), sa = row.sin_alpha();
    const Matrix3& R = M_0_im1.R;
    for (int r = 0; r < 3; ++r) {  // row by row: each row of R0,i is that row of R0,i-1 turned
        const Real x = R(r, 0), y = R(r, 1), z = R(r, 2);
        if (convention == DhConvention::Standard) {
            const Real x1 = ct * x + st * y, y1 = ct * y - st * x;  // R Rz(θ)
            M_0_i.R(r, 0) = x1;
            M_0_i.R(r, 1) = ca * y1 + sa * z;  // · Rx(α)
            M_0_i.R(r, 2) = ca * z - sa * y1;
            M_0_i.p[r] = M_0_im1.p[r] + row.a * x1 + d * z;
        } else {
            const Real y1 = ca * y + sa * z, z1 = ca * z - sa * y;  // R Rx(α)
            M_0_i.R(r, 0) = ct * x + st * y1;                       // · Rz(θ)
            M_0_i.R(r, 1) = ct * y1 - st * x;
            M_0_i.R(r, 2) = z1;
            M_0_i.p[r] = M_0_im1.p[r] + row.a * x + d * z1;
        }
    }
}

// X given in frame i, seen in frame i-1: M(i-1,i) X M(i-1,i)ᵀ for a pseudo-inertia (kg m², kg m,
// kg) or an action matrix (N m, N), applied as the row's four elementary matrices one at a time
// (math/elementary_frame_change.hpp): about a quarter of the products of a general change of
// frame. The mass matrix's recursion moves its composites and columns down the chain with it.
template <typename ChangingFrame>
ChangingFrame change_to_parent_frame(DhConvention convention, const DhRow& row,
                                     const DhJointValues& values, ChangingFrame X);
inline PseudoInertiaMatrix to_parent_frame(DhConvention convention, const DhRow& row,
                                           const DhJointValues& values,
                                           const PseudoInertiaMatrix& J_in_i) {
    return change_to_parent_frame(convention, row, values, J_in_i);
}
inline ActionMatrix to_parent_frame(DhConvention convention, const DhRow& row,
                                    const DhJointValues& values, const ActionMatrix& Phi_in_i) {
    return change_to_parent_frame(convention, row, values, Phi_in_i);
}

// Standard: M = Rz(θ) Tz(d) Tx(a) Rx(α); modified: M = Rx(α) Tx(a) Rz(θ) Tz(d). M X Mᵀ applies
// the rightmost factor first. Inline: the mass matrix runs it n²/2 times per call.
template <typename ChangingFrame>
ChangingFrame change_to_parent_frame(DhConvention convention, const DhRow& row,
                                     const DhJointValues& values, ChangingFrame X) {
    if (convention == DhConvention::Standard) {
        rotate_about_x(X, row.cos_alpha(), row.sin_alpha());
        translate_along(X, 0, row.a);
        translate_along(X, 2, values.d);
        rotate_about_z(X, values.cos_theta, values.sin_theta);
    } else {
        translate_along(X, 2, values.d);
        rotate_about_z(X, values.cos_theta, values.sin_theta);
        translate_along(X, 0, row.a);
        rotate_about_x(X, row.cos_alpha(), row.sin_alpha());
    }
    return X;
}

std::string to_string(JointType type);
std::string to_string(DhConvention convention);

}  // namespace robomech
