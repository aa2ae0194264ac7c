// SPDX-License-Identifier: MIT
// Lessons 3 and 4's velocity matrices in symbols, Legnani's recursion as the notes use it (all in
// frame 0, velocity/velocity.hpp and velocity/acceleration.hpp hold the numeric one):
//   L0i = M0a · L(i) · M0a⁻¹   (a the frame whose z axis is joint i's: i-1 standard, i modified)
//   W(i-1,i) = L0i q̇i,   W0i = W0,i-1 + W(i-1,i)
// with the joint rates q̇1..q̇n as symbols, and the Coriolis term 2 W0,i-1 W(i-1,i) of the
// acceleration recursion H0i = H0,i-1 + L0i q̈i + (L0i q̇i)² + 2 W0,i-1 W(i-1,i).
// Tests: tests/symbolic/symbolic_velocity_test.cpp (against the numeric recursion at random
// states).
#pragma once

#include <ginac/ginac.h>

#include <Eigen/Core>
#include <vector>

#include "model/robot.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace robomech::symbolic {

// Indexed by joint number like SymbolicChainPoses: entry i for joint i (1..n), entry 0 zero.
struct SymbolicChainVelocities {
    std::vector<GiNaC::symbol> qd;            // q̇1..q̇n, named qd1..qdn (rad/s or m/s)
    std::vector<GiNaC::matrix> L_0;           // L0i, 4 x 4
    std::vector<GiNaC::matrix> W_im1_i_in_0;  // W(i-1,i) = L0i q̇i
    std::vector<GiNaC::matrix> W_0;           // W0i
};

// The screw matrix of a joint about (along) the z axis of its own frame: [[z]× 0; 0 0] for a
// revolute joint, [0 z; 0 0] for a prismatic one (velocity/screw.hpp's numbers).
GiNaC::matrix make_symbolic_screw_in_own_frame(JointType type);

// L0i, W(i-1,i) and W0i of every joint, each entry simplified (Ci² + Si² = 1).
SymbolicChainVelocities compute_symbolic_velocities(const Robot& robot,
                                                    const SymbolicChainPoses& poses);

// 2 W0,i-1 W(i-1,i), the Coriolis term joint i adds to H0i (1 <= i <= n), simplified. Throws
// std::out_of_range for a joint outside 1..n.
GiNaC::matrix compute_symbolic_coriolis_term(const Robot& robot, const SymbolicChainPoses& poses,
                                             const SymbolicChainVelocities& velocities, int i);

// The rates' values, for evaluate (symbolic/evaluate.hpp): qd_k -> qd[k].
GiNaC::exmap make_rate_values(const SymbolicChainVelocities& velocities, const Eigen::VectorXd& qd);

}  // namespace robomech::symbolic
