// SPDX-License-Identifier: MIT
// The course's velocity-type and acceleration-type matrices in the few numbers they hold:
//   screw L and velocity W:  [[ω]× v; 0 0]   -> MotionMatrix (ω, v): 6 numbers, not 16
//   acceleration H = Ẇ + W²: [A a; 0 0]      -> AccelerationMatrix (A, a): 12 numbers
// with ω in rad/s (1 for a unit screw), v the velocity of the body point at the frame's origin.
// Their products only multiply the non-zero blocks: for W1 = (ω1, v1), W2 = (ω2, v2)
//   W1 W2 = [[ω1]×[ω2]×, ω1 × v2; 0 0],   [ω1]×[ω2]× = ω2 ω1ᵀ - (ω1·ω2) 1.
// to_matrix() is the 4x4 view. Course notes Part 3. Tests: tests/math/structured_matrices_test.cpp.
#pragma once

#include <Eigen/Geometry>

#include "math/cross_product.hpp"
#include "math/real.hpp"
#include "math/rigid_transform.hpp"

namespace robomech {

struct MotionMatrix {
    Vector3 omega = Vector3::Zero();  // the skew 3x3 block [ω]×
    Vector3 v = Vector3::Zero();      // the last column

    // The antisymmetric part of the 3x3 block (so round-off in a symmetric part is ignored).
    static MotionMatrix from_matrix(const Matrix4& X) {
        return {make_axial_vector(X.topLeftCorner<3, 3>()), X.topRightCorner<3, 1>()};
    }
    Matrix4 to_matrix() const {
        Matrix4 X = Matrix4::Zero();
        X.topLeftCorner<3, 3>() = make_cross_product_matrix(omega);
        X.topRightCorner<3, 1>() = v;
        return X;
    }
    // X · [x; 1] = ω × x + v: the velocity of the body point at x.
    Vector3 apply(const Vector3& x) const { return omega.cross(x) + v; }
};

inline MotionMatrix operator+(const MotionMatrix& a, const MotionMatrix& b) {
    return {a.omega + b.omega, a.v + b.v};
}
inline MotionMatrix operator-(const MotionMatrix& a, const MotionMatrix& b) {
    return {a.omega - b.omega, a.v - b.v};
}
inline MotionMatrix operator*(const MotionMatrix& a, Real s) { return {a.omega * s, a.v * s}; }

// M X M⁻¹: a motion matrix given in frame b, expressed in frame a (M = M_a_b):
// ω' = R ω, v' = R v - ω' × p.
inline MotionMatrix to_frame(const RigidTransform& M_a_b, const MotionMatrix& X_in_b) {
    const Vector3 omega = M_a_b.R * X_in_b.omega;
    return {omega, M_a_b.R * X_in_b.v - omega.cross(M_a_b.p)};
}

// The commutator X Y - Y X of two motion matrices, again a motion matrix:
// (ωx × ωy, ωx × vy - ωy × vx). How a screw carried by a moving link changes: L̇ = W L - L W.
inline MotionMatrix commutator(const MotionMatrix& x, const MotionMatrix& y) {
    return {x.omega.cross(y.omega), x.omega.cross(y.v) - y.omega.cross(x.v)};
}

struct AccelerationMatrix {
    Matrix3 A = Matrix3::Zero();  // [α]× + [ω]×² for a body's H
    Vector3 a = Vector3::Zero();  // the last column

    static AccelerationMatrix from_matrix(const Matrix4& H) {
        return {H.topLeftCorner<3, 3>(), H.topRightCorner<3, 1>()};
    }
    static AccelerationMatrix from_motion(const MotionMatrix& X) {
        return {make_cross_product_matrix(X.omega), X.v};
    }
    Matrix4 to_matrix() const {
        Matrix4 H = Matrix4::Zero();
        H.topLeftCorner<3, 3>() = A;
        H.topRightCorner<3, 1>() = a;
        return H;
    }
    Vector3 apply(const Vector3& x) const { return A * x + a; }
};

inline AccelerationMatrix operator+(const AccelerationMatrix& x, const AccelerationMatrix& y) {
    return {x.A + y.A, x.a + y.a};
}
inline AccelerationMatrix operator-(const AccelerationMatrix& x, const AccelerationMatrix& y) {
    return {x.A - y.A, x.a - y.a};
}

// W1 W2 for two motion matrices: [[ω1]×[ω2]×, ω1 × v2; 0 0].
inline AccelerationMatrix operator*(const MotionMatrix& w1, const MotionMatrix& w2) {
    AccelerationMatrix H;
    H.A.noalias() = w2.omega * w1.omega.transpose();
    H.A.diagonal().array() -= w1.omega.dot(w2.omega);
    H.a = w1.omega.cross(w2.v);
    return H;
}

// M H M⁻¹: an acceleration matrix given in frame b, expressed in frame a (M = M_a_b):
// A' = R A Rᵀ, a' = R a - A' p.
inline AccelerationMatrix to_frame(const RigidTransform& M_a_b, const AccelerationMatrix& H_in_b) {
    const Matrix3 A = M_a_b.R * H_in_b.A * M_a_b.R.transpose();
    return {A, M_a_b.R * H_in_b.a - A * M_a_b.p};
}

}  // namespace robomech
