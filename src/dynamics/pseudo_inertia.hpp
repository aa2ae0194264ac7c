// SPDX-License-Identifier: MIT
// The pseudo-inertia matrix of a link (course notes Part 5, "Inertial matrix of a Rigid Body"):
//   J = ∫ [x y z 1]ᵀ [x y z 1] dm = [Jxx Jxy Jxz m·xG; Jxy Jyy Jyz m·yG; Jxz Jyz Jzz m·zG;
//                                     m·xG m·yG m·zG m]      (about the origin of the link frame)
// related to the inertia tensor about the same origin by Ixx = Jyy + Jzz (and cyclic),
// Ixy = -Jxy, so Jxx = (-Ixx + Iyy + Izz)/2. The inverse is exact, so the two round-trip.
// J is held as a PseudoInertiaMatrix (math/pseudo_inertia_matrix.hpp); to_matrix() prints it.
#pragma once

#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "math/real.hpp"
#include "model/robot.hpp"

namespace robomech {

// J in the link's own frame from mass, centre of mass and the inertia tensor about the centre
// of mass (parallel-axis shift to the frame origin included). Tests: pseudo_inertia_test.cpp.
// Inline: the dynamics converts every link on every call (the model keeps the mass properties
// as the robot file gives them, so that editing a link cannot leave a stale J behind).
inline PseudoInertiaMatrix to_pseudo_inertia(const LinkInertia& inertia) {
    // S = ½ tr(I) 1 - I + m c cᵀ, about the link frame's origin; written entry by entry over the
    // upper triangle and mirrored, so that J is exactly symmetric whatever round-off the tensor
    // carries: J enters trace products whose symmetry the dynamics tests check bit for bit.
    const Matrix3& I = inertia.inertia_about_com;
    const Vector3& c = inertia.com_in_link;
    PseudoInertiaMatrix J;
    J.m = inertia.mass;
    J.h = J.m * c;
    const Real half_trace = 0.5 * I.trace();
    for (int r = 0; r < 3; ++r)
        for (int k = r; k < 3; ++k) {
            const Real tensor = r == k ? I(r, r) - half_trace : 0.5 * (I(r, k) + I(k, r));
            J.S(r, k) = J.S(k, r) = J.h[r] * c[k] - tensor;
        }
    return J;
}

// J(i) of link i (1..n) as the dynamics sees it: the last link carries the payload at the
// robot's ratio. Pseudo-inertias of bodies given in one frame add (J = ∫ r̃ r̃ᵀ dm is linear in
// the mass), so J(n) = J(link n) + ratio · J(full payload), without combining centres of mass:
// the same matrix as make_link_pseudo_inertia(robot, n), in fewer products.
// Throws std::out_of_range outside 1..n.
PseudoInertiaMatrix make_link_pseudo_inertia(const Robot& robot, int i);

// Mass, centre of mass and inertia tensor about the centre of mass from J. J.m must be > 0.
LinkInertia from_pseudo_inertia(const PseudoInertiaMatrix& J);

// J0i = M0i J(i) M0iᵀ for every link i = 1..n (index 0, the fixed base, is zero); the last link
// carries the payload at the robot's ratio (make_link_inertia). kg, kg m, kg m². The second form
// reuses `J_0`'s storage.
std::vector<PseudoInertiaMatrix> compute_pseudo_inertias_in_0(const Robot& robot,
                                                              const ChainPoses& poses);
void compute_pseudo_inertias_in_0(const Robot& robot, const ChainPoses& poses,
                                  std::vector<PseudoInertiaMatrix>& J_0);

}  // namespace robomech
