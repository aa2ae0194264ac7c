// SPDX-License-Identifier: MIT
// The action matrix Φ = [[C]× F; -Fᵀ 0] (course notes Part 5) in its 6 numbers: the moment C
// about the origin of the frame and the force F. The dynamics builds it as skew{X J} of a
// velocity- or acceleration-type X = [A a; 0 0] and a pseudo-inertia J = [S h; hᵀ m]:
//   X J = [A S + a hᵀ, A h + m a; 0 0],  skew{X J} = X J - (X J)ᵀ = [[C]× F; -Fᵀ 0]
// with F = A h + m a and [C]× the antisymmetric part's double of A S + a hᵀ; and the
// pseudo-scalar product of Φ with a screw L = [[ω]× v; 0 0] is Φ•L = C·ω + F·v.
// to_matrix() is the 4x4 view. Tests: tests/math/structured_matrices_test.cpp.
#pragma once

#include <Eigen/Geometry>

#include "math/cross_product.hpp"
#include "math/motion_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/real.hpp"
#include "math/rigid_transform.hpp"

namespace robomech {

struct ActionMatrix {
    Vector3 C = Vector3::Zero();  // N m, about the frame's origin
    Vector3 F = Vector3::Zero();  // N

    static ActionMatrix from_matrix(const Matrix4& Phi) {
        return {make_axial_vector(Phi.topLeftCorner<3, 3>()), Phi.topRightCorner<3, 1>()};
    }
    Matrix4 to_matrix() const {
        Matrix4 Phi = Matrix4::Zero();
        Phi.topLeftCorner<3, 3>() = make_cross_product_matrix(C);
        Phi.topRightCorner<3, 1>() = F;
        Phi.bottomLeftCorner<1, 3>() = -F.transpose();
        return Phi;
    }
};

inline ActionMatrix operator+(const ActionMatrix& a, const ActionMatrix& b) {
    return {a.C + b.C, a.F + b.F};
}
inline ActionMatrix operator-(const ActionMatrix& a, const ActionMatrix& b) {
    return {a.C - b.C, a.F - b.F};
}
inline ActionMatrix operator-(const ActionMatrix& a) { return {-a.C, -a.F}; }
inline ActionMatrix operator*(const ActionMatrix& a, Real s) { return {a.C * s, a.F * s}; }

// The action of a force F (N) applied at the point P (m) with a moment C (N m), all in one frame:
// Φ = [[C + P × F]× F; -Fᵀ 0] (the moment taken about the frame's origin).
inline ActionMatrix make_action_matrix(const Vector3& force, const Vector3& moment,
                                       const Vector3& point) {
    return {moment + point.cross(force), force};
}

// Φ_a = M_a_b Φ_b M_a_bᵀ: the same action seen in frame a, F_a = R F_b, C_a = R C_b + p × F_a
// (the moment moved to frame a's origin).
inline ActionMatrix to_frame(const RigidTransform& M_a_b, const ActionMatrix& Phi_b) {
    const Vector3 F = M_a_b.R * Phi_b.F;
    return {M_a_b.R * Phi_b.C + M_a_b.p.cross(F), F};
}

// skew{H J} of an acceleration-type matrix H = [A a; 0 0].
inline ActionMatrix skew_product(const AccelerationMatrix& H, const PseudoInertiaMatrix& J) {
    // Only the off-diagonal entries of X = A S + a hᵀ enter its antisymmetric part.
    const auto x = [&](int r, int c) { return H.A.row(r).dot(J.S.col(c)) + H.a[r] * J.h[c]; };
    return {Vector3(x(2, 1) - x(1, 2), x(0, 2) - x(2, 0), x(1, 0) - x(0, 1)),
            H.A * J.h + J.m * H.a};
}

// skew{W J} of a velocity-type matrix W = [[ω]× v; 0 0] (a screw or a velocity).
inline ActionMatrix skew_product(const MotionMatrix& W, const PseudoInertiaMatrix& J) {
    // X = [ω]× S + v hᵀ, and for a symmetric S: [ω]× S + S [ω]× = [(tr S 1 - S) ω]×,
    // v hᵀ - h vᵀ = [h × v]×.
    return {J.S.trace() * W.omega - J.S * W.omega + J.h.cross(W.v), W.omega.cross(J.h) + J.m * W.v};
}

// Φ•L, the course's pseudo-scalar product with a velocity-type matrix.
inline Real pseudo_scalar_product(const ActionMatrix& Phi, const MotionMatrix& L) {
    return Phi.C.dot(L.omega) + Phi.F.dot(L.v);
}

}  // namespace robomech
