// SPDX-License-Identifier: MIT
// An action matrix of the course notes (Part 5) in symbols: the weight's action on a link,
//   Φg,i = skew{Hg J0i},  J0i = M0i J(i) M0iᵀ,  Hg = [0 g; 0 0],  skew{X} = X - Xᵀ,
// which is [[C]× F; -Fᵀ 0] with F = m g and C = c × m g (c the centre of mass in frame 0): the
// term the inverse dynamics adds for gravity at each link (dynamics/inverse_dynamics.hpp). J(i)
// may be the named one (m, xG, ... of symbolic_dynamics.hpp) or the robot's numbers.
// Tests: tests/symbolic/symbolic_actions_test.cpp (against the numeric skew_product).
#pragma once

#include <ginac/ginac.h>

#include <Eigen/Core>

#include "model/robot.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace robomech::symbolic {

// Hg = [0 0 0 gx; 0 0 0 gy; 0 0 0 gz; 0 0 0 0], g in frame 0 (m/s², exact decimals).
GiNaC::matrix make_symbolic_gravity_acceleration_matrix(const Eigen::Vector3d& gravity_in_0);

// skew{X} = X - Xᵀ of a 4x4 matrix.
GiNaC::matrix make_skew_part(const GiNaC::matrix& X);

// Φg,i = skew{Hg M0i J M0iᵀ} for link i (1..n) of the chain, each entry simplified.
// Throws std::invalid_argument when i is outside 1..n.
// The gravity is the robot's (Robot::gravity_in_0).
GiNaC::matrix compute_symbolic_gravity_action(const Robot& robot, const SymbolicChainPoses& poses,
                                              int i, const GiNaC::matrix& J);

}  // namespace robomech::symbolic
