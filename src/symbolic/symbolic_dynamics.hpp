// SPDX-License-Identifier: MIT
// Lessons 6 and 7's matrices in symbols (course notes Part 5): the pseudo-inertia of a link in
// terms of its mass, centre of mass and inertia tensor,
//   J = [Jxx Jxy Jxz m·xG; Jxy Jyy Jyz m·yG; Jxz Jyz Jzz m·zG; m·xG m·yG m·zG m],
//   Jxx = (-Ixx + Iyy + Izz)/2 + m·xG²,  Jxy = -Ixy + m·xG·yG  (and cyclic; about the frame origin)
// and the equation of motion M(q) q̈ = F(q, q̇) + φ in closed form, from the course's
//   m_ij = trace{L0i Ĵh L0jᵀ},  h = max(i, j),  Ĵh = Σ_(k ≥ h) M0k J(k) M0kᵀ,
//   F = -c(q, q̇) - g(q),  c_i = Σ_jk Γ_ijk q̇j q̇k,  Γ_ijk = ½(∂m_ij/∂qk + ∂m_ik/∂qj - ∂m_jk/∂qi),
//   g_i = ∂U/∂qi,  U = -Σ_k m_k g·c_k (the weight's potential, c_k the centre of mass in frame 0)
// — the velocity products c by Christoffel symbols of M, a route independent of the numeric
// library's recursion of action matrices, which the tests hold it to.
// Tests: tests/symbolic/symbolic_dynamics_test.cpp.
#pragma once

#include <ginac/ginac.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace robomech::symbolic {

// A link's mass properties as named symbols: m, xG, yG, zG, Ixx, Iyy, Izz, Ixy, Ixz, Iyz (the
// tensor about the centre of mass, axes of the link frame; Ixy = -∫xy dm as in model/robot.hpp),
// each with a suffix ("m2", "xG2", ...), and J built from them.
struct NamedPseudoInertia {
    GiNaC::symbol m, xG, yG, zG, Ixx, Iyy, Izz, Ixy, Ixz, Iyz;
    GiNaC::matrix J;
    // Each symbol with a link's number, to evaluate J for that link.
    GiNaC::exmap values_of(const LinkInertia& inertia) const;
};
NamedPseudoInertia make_named_pseudo_inertia(const std::string& suffix);

// J of one link with the robot's numbers (exact decimals, symbolic_chain.hpp).
GiNaC::matrix make_pseudo_inertia(const LinkInertia& inertia);

struct SymbolicJointSpaceDynamics {
    std::vector<GiNaC::symbol> qd;  // q̇1..q̇n (rad/s or m/s)
    GiNaC::matrix M;                // n x n
    GiNaC::matrix c;                // n x 1, the velocity products
    GiNaC::matrix g;                // n x 1, the weight's share: ∂U/∂q
    GiNaC::matrix F;                // -c - g
};

// From the chain's symbolic poses, the robot's links (the last one with the payload at the
// robot's ratio) and, with_armature, the motors' armature on M's diagonal. The cost grows fast
// with n: a second or so for the course robot, kMaxSymbolicDynamicsJoints at most.
// Throws std::invalid_argument beyond it.
SymbolicJointSpaceDynamics compute_symbolic_joint_space_dynamics(const Robot& robot,
                                                                 const SymbolicChainPoses& poses,
                                                                 bool with_armature = false);
constexpr int kMaxSymbolicDynamicsJoints = 6;

// The rates' values, to evaluate c and F (symbolic/evaluate.hpp takes the q).
GiNaC::exmap make_rate_values(const SymbolicJointSpaceDynamics& dynamics,
                              const Eigen::VectorXd& qd);

}  // namespace robomech::symbolic
