// SPDX-License-Identifier: MIT
// The change of frame X' = M X Mᵀ of a pseudo-inertia J = [S h; hᵀ m] and of an action matrix
// Φ = [[C]× F; -Fᵀ 0] when M is one elementary matrix of a DH step: a rotation about x or z by
// an angle of cosine c and sine s, or a translation along x or z. A DH matrix is the product of
// four of them (model/dh.hpp), and applying them one at a time touches only the entries each
// one moves: a rotation about z mixes the x and y rows and columns of S (12 products, against
// 45 for a general R S Rᵀ), a translation t along x adds t(h e_xᵀ + e_x hᵀ) + m t² e_x e_xᵀ.
//   rotation R: S' = R S Rᵀ, h' = R h;  C' = R C, F' = R F
//   translation p: S' = S + h pᵀ + p hᵀ + m p pᵀ, h' = h + m p;  C' = C + p × F, F' = F
// Tests: tests/math/structured_matrices_test.cpp checks each against to_frame and the dense
// product.
#pragma once

#include "math/action_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"

namespace robomech {

// Rotation about an axis: (u, w) are the two axes it turns, u → c u + s w, w → -s u + c w
// (x, y for a rotation about z; y, z for one about x).
inline void rotate_in_plane(Vector3& x, int u, int w, Real c, Real s) {
    const Real xu = x[u], xw = x[w];
    x[u] = c * xu - s * xw;
    x[w] = s * xu + c * xw;
}

inline void rotate_in_plane(PseudoInertiaMatrix& J, int u, int w, int axis, Real c, Real s) {
    Matrix3& S = J.S;
    const Real cc = c * c, ss = s * s, cs = c * s;
    const Real Suu = S(u, u), Sww = S(w, w), Suw = S(u, w);
    const Real twice = 2.0 * cs * Suw;
    S(u, u) = cc * Suu - twice + ss * Sww;
    S(w, w) = ss * Suu + twice + cc * Sww;
    S(u, w) = S(w, u) = cs * (Suu - Sww) + (cc - ss) * Suw;
    const Real Sua = S(u, axis), Swa = S(w, axis);
    S(u, axis) = S(axis, u) = c * Sua - s * Swa;
    S(w, axis) = S(axis, w) = s * Sua + c * Swa;
    rotate_in_plane(J.h, u, w, c, s);
}

inline void rotate_in_plane(ActionMatrix& Phi, int u, int w, Real c, Real s) {
    rotate_in_plane(Phi.C, u, w, c, s);
    rotate_in_plane(Phi.F, u, w, c, s);
}

inline void rotate_about_z(PseudoInertiaMatrix& J, Real c, Real s) {
    rotate_in_plane(J, 0, 1, 2, c, s);
}
inline void rotate_about_x(PseudoInertiaMatrix& J, Real c, Real s) {
    rotate_in_plane(J, 1, 2, 0, c, s);
}
inline void rotate_about_z(ActionMatrix& Phi, Real c, Real s) { rotate_in_plane(Phi, 0, 1, c, s); }
inline void rotate_about_x(ActionMatrix& Phi, Real c, Real s) { rotate_in_plane(Phi, 1, 2, c, s); }

// Translation by t along axis k (0 = x, 2 = z).
inline void translate_along(PseudoInertiaMatrix& J, int k, Real t) {
    if (t == 0.0) return;
    for (int r = 0; r < 3; ++r)
        if (r != k) J.S(r, k) = J.S(k, r) = J.S(r, k) + t * J.h[r];
    J.S(k, k) += t * (2.0 * J.h[k] + J.m * t);
    J.h[k] += J.m * t;
}

inline void translate_along(ActionMatrix& Phi, int k, Real t) {
    if (t == 0.0) return;
    // C += t e_k × F.
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    Phi.C[i] -= t * Phi.F[j];
    Phi.C[j] += t * Phi.F[i];
}

}  // namespace robomech
