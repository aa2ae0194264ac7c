// SPDX-License-Identifier: MIT
// The same robot written in the other DH convention: the same joints with the same joint values,
// the same tool and base in space, each link's mass and visuals where they were. A textbook that
// tabulates an arm in Craig's (modified) DH and a solver written for the standard convention
// meet here (kinematics/closed_form_inverse_kinematics.cpp solves a modified-DH UR this way).
//
// The two products regroup the same elementary matrices (Rx and Tx commute, both along x):
//   modified  Rx(α0)Tx(a0) · [Rz(θ1)Tz(d1) · Tx(a1)Rx(α1)] · ... · [Rz(θn)Tz(dn)]
//   standard  [Rz(θ1)Tz(d1)Tx(a1)Rx(α1)] · ... · [Rz(θn)Tz(dn)Tx(an)Rx(αn)]
// where modified row i + 1 holds (a_i, α_i). So, modified -> standard: standard row i takes
// θi, di from modified row i and (a, α) from modified row i + 1, the last row (a, α) = (0, 0),
// and Rx(α0)Tx(a0) moves into frame 0's place on the base (M_b_0). Standard -> modified: modified
// row i takes (a, α) from standard row i - 1, row 1 (0, 0), and Tx(an)Rx(αn) moves into the tool
// (M_n_t). In both, link i's frame moves by the constant Q_i = Tx(a_i)Rx(α_i) (standard frame i =
// modified frame i · Q_i), and its mass properties and meshes are expressed in the new frame.
// Tests: tests/model/dh_convention_change_test.cpp.
#pragma once

#include "math/rigid_transform.hpp"
#include "model/robot.hpp"

namespace robomech {

struct ConventionChange {
    Robot robot;  // in the target convention
    // The new frame 0 in the old one (modified -> standard: Rx(α0)Tx(a0); else the identity):
    // a pose M_old_0_t in the old frame 0 is M_old_0_new_0⁻¹ · M_old_0_t in the new.
    RigidTransform M_old_0_new_0;
};

// `robot` unchanged (M_old_0_new_0 the identity) when it is in `target` already.
ConventionChange change_dh_convention(const Robot& robot, DhConvention target);

}  // namespace robomech
