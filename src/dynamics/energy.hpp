// SPDX-License-Identifier: MIT
// Energies with the matrix method (course notes Part 5): the kinetic energy of link i
//   Ei = ½ trace{W0i J0i W0iᵀ} = ½ skew{W0i J0i} • W0i
// from its velocity matrix and pseudo-inertia in frame 0, and its potential energy in gravity
//   Ui = -trace{Hg J0i} = -m_i g · c_i      (zero at the origin of frame 0).
// J, m: kg; W: 1/s and m/s; energies in J.
#pragma once

#include <vector>

#include "math/pseudo_inertia_matrix.hpp"
#include "math/real.hpp"
#include "model/robot.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

struct ChainEnergy {
    VectorX kinetic;    // Ei, i = 1..n stored at [i-1]
    VectorX potential;  // Ui
    Real kinetic_total = 0.0;
    Real potential_total = 0.0;
};

// From the chain's velocities (compute_velocities) and pseudo-inertias in frame 0
// (compute_pseudo_inertias_in_0). No rotor energy (compute_rotor_kinetic_energy). The one energy
// loop of the library. Tests: tests/dynamics/structured_dynamics_test.cpp, the Simbody
// cross-check in tests/dynamics/joint_space_dynamics_test.cpp.
ChainEnergy compute_energy(const Robot& robot, const ChainVelocities& velocities,
                           const std::vector<PseudoInertiaMatrix>& J_0);

// The motors' rotors: ½ Σ armature_i q̇i² (J), the kinetic energy the armature adds to M(q).
Real compute_rotor_kinetic_energy(const Robot& robot, const VectorX& qd);

}  // namespace robomech
