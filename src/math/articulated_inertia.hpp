// SPDX-License-Identifier: MIT
// The articulated inertia I^A of the links i..n hanging from joint i: the 6x6 symmetric operator
// that takes a motion matrix X = (ω, v) of link i to the action matrix (C, F) those links ask
// for it, in the course's pseudo-scalar pairing Φ•X = C·ω + F·v. One rigid link gives
//   skew{X J} = I(J) X,   I(J) = [tr S 1 - S, [h]×; -[h]×, m 1]     (J = [S h; hᵀ m])
// (math/action_matrix.hpp's skew_product); the links beyond a joint add to it only through a
// rank-one update I^A - U Uᵀ / D, U = I^A L, so I^A holds 21 numbers and is NOT a pseudo-inertia
// (10 numbers). Featherstone's articulated-body inertia written in the course's matrices.
#pragma once

#include "math/action_matrix.hpp"
#include "math/cross_product.hpp"
#include "math/motion_matrix.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/real.hpp"

namespace robomech {

struct ArticulatedInertia {
    // Rows (C, F), columns (ω, v): kg m² | kg m over kg m | kg. The operator is symmetric, so
    // only its upper triangle (r <= c, 21 numbers) is kept and updated; the entries below the
    // diagonal stay zero. to_matrix() is the full 6x6.
    Matrix6 upper = Matrix6::Zero();

    // I(J) of one rigid body: what skew_product(X, J) computes for every X.
    static ArticulatedInertia from_pseudo_inertia(const PseudoInertiaMatrix& J) {
        ArticulatedInertia inertia;
        inertia.add_rigid_body(J);
        return inertia;
    }
    // I += I(J): a rigid link joined to the links beyond it. tr S 1 - S and m 1 on the diagonal
    // blocks, [h]× above them (its mirror -[h]× = [h]×ᵀ below is not kept).
    void add_rigid_body(const PseudoInertiaMatrix& J) {
        const Real trace = J.S.trace();
        for (int r = 0; r < 3; ++r)
            for (int c = r; c < 3; ++c) upper(r, c) += (r == c ? trace : 0.0) - J.S(r, c);
        upper.topRightCorner<3, 3>() += make_cross_product_matrix(J.h);
        for (int k = 3; k < 6; ++k) upper(k, k) += J.m;
    }
    // I -= U Uᵀ / D: what is left of I when joint i, of D = L•U, moves freely (U = I L).
    void subtract_rank_one(const ActionMatrix& U, Real D) {
        const Vector6 u = stack(U.C, U.F);
        const Vector6 u_over_D = u * (1.0 / D);
        for (int r = 0; r < 6; ++r)
            for (int c = r; c < 6; ++c) upper(r, c) -= u_over_D[r] * u[c];
    }
    // The action (C, F) = I (ω, v): row r takes I(r, c) from the kept triangle, I(c, r) for c < r.
    ActionMatrix apply(const MotionMatrix& X) const {
        const Vector6 x = stack(X.omega, X.v);
        Vector6 y;
        for (int r = 0; r < 6; ++r) {
            Real y_r = 0.0;
            for (int c = 0; c < 6; ++c) y_r += (c < r ? upper(c, r) : upper(r, c)) * x[c];
            y[r] = y_r;
        }
        return {y.head<3>(), y.tail<3>()};
    }
    Matrix6 to_matrix() const { return upper.selfadjointView<Eigen::Upper>(); }

private:
    static Vector6 stack(const Vector3& top, const Vector3& bottom) {
        Vector6 x;
        x << top, bottom;
        return x;
    }
};

}  // namespace robomech
