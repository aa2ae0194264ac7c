// SPDX-License-Identifier: MIT
// Lesson 3's matrices in symbols: the Jacobian's columns as the notes build them, at the TCP P
// (frame 0, rows ω then Ṗ as velocity/jacobian.hpp):
//   revolute joint i:  [ z(i-1) ; z(i-1) × (P - O(i-1)) ]      prismatic joint i:  [ 0 ; z(i-1) ]
// with z(i-1) and O(i-1) the axis and origin of frame i-1 (the third and fourth columns of
// M0,i-1; in Craig's modified convention joint i moves about z(i), so frame i's), and det J
// factored, from which the singular configurations are read (the course
// robot's depends on w and q5 alone). Also the relative poses M_ij = M0i⁻¹ M0j the inverse
// kinematics reads (R03⁻¹, R36). Tests: tests/symbolic/symbolic_jacobian_test.cpp.
#pragma once

#include <ginac/ginac.h>

#include "model/robot.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace robomech::symbolic {

// M_ij = M0i⁻¹ M0j (0 <= i, j <= n), with M0i⁻¹ = [R0iᵀ, -R0iᵀ p0i] (a rigid inverse: no
// division appears). Throws std::out_of_range for a frame outside 0..n.
GiNaC::matrix compute_symbolic_relative_pose(const Robot& robot, const SymbolicChainPoses& poses,
                                             int i, int j);

// The rotation block of a pose (3 x 3).
GiNaC::matrix rotation_of(const GiNaC::matrix& pose);

// 6 x n at the TCP, frame 0, column by column as above.
GiNaC::matrix compute_symbolic_jacobian(const Robot& robot, const SymbolicChainPoses& poses);

// det J for a square J (n = 6), factored (factor_trig). Its cost grows quickly with the size of
// the entries: seconds for a robot whose twists are multiples of 90° and whose lengths are
// exact decimals (the course robot's, the textbook robots'), far more for a general one.
// Throws std::invalid_argument unless J is 6 x 6.
GiNaC::ex compute_symbolic_jacobian_determinant(const Robot& robot, const GiNaC::matrix& J_0,
                                                const ChainSymbols& symbols);

// e factored as a polynomial in the Ci, Si and the named quantities, each factor simplified
// with Ci² + Si² = 1 (symbolic/trig_simplify.hpp). GiNaC factors over the rationals only: when
// a coefficient is a floating-point number (a twist that is no multiple of 90°), e comes back
// simplified but not factored.
GiNaC::ex factor_trig(const Robot& robot, const GiNaC::ex& e, const ChainSymbols& symbols);

}  // namespace robomech::symbolic
