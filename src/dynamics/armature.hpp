// SPDX-License-Identifier: MIT
// The motors' rotors (course notes Part 5, the motors' inertia): a motor geared to joint i spins
// its rotor with the joint, and what the joint feels of it is the reflected rotor inertia
// armature_i (kg m² for a revolute joint, kg for a prismatic one). It adds to the equation of
// motion on the diagonal only:
//   M_motors(q) = M(q) + diag(armature_1 .. armature_n)
//   φ_motors    = φ + diag(armature) q̈        (armature_i · q̈i in joint i)
// and its kinetic energy is ½ q̇ᵀ diag(armature) q̇ (compute_rotor_kinetic_energy in
// dynamics/energy.hpp). The links-only quantities are what the Simbody twin models; these
// functions give the part the motors add.
#pragma once

#include "math/real.hpp"
#include "model/robot.hpp"

namespace robomech {

// armature_i for i = 1..n (stored at [i-1]).
VectorX compute_armature_diagonal(const Robot& robot);

// diag(armature_1 .. armature_n), n x n: what the motors add to M(q).
MatrixX compute_armature_matrix(const Robot& robot);

// armature_i · q̈i (N m or N): what the motors add to φ. qdd in rad/s² or m/s².
// Tests: tests/dynamics/armature_test.cpp.
VectorX compute_armature_actions(const Robot& robot, const VectorX& qdd);

}  // namespace robomech
