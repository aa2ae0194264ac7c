// SPDX-License-Identifier: MIT
// Energies with the matrix method (course notes Part 5): the kinetic energy of link i
//   Ei = ½ trace{W0i J0i W0iᵀ} = ½ skew{W0i J0i} • W0i
// from its velocity matrix and pseudo-inertia in frame 0, and its potential energy in gravity
//   Ui = -trace{Hg J0i} = -m_i g · c_i      (zero at the origin of frame 0).
// J, m: kg; W: 1/s and m/s; energies in J.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/robot.hpp"

namespace robomech {

struct ChainEnergy {
    Eigen::VectorXd kinetic;    // Ei, i = 1..n stored at [i-1]
    Eigen::VectorXd potential;  // Ui
    double kinetic_total = 0.0;
    double potential_total = 0.0;
};

// W_in_0[i] = W0i (i = 0..n), J_in_0 from compute_pseudo_inertias_in_0.
ChainEnergy compute_energy(const Robot& robot, const std::vector<Eigen::Matrix4d>& W_in_0,
                           const std::vector<Eigen::Matrix4d>& J_in_0);

// Σ Ei of the links (J) from the joint values and rates alone (rad, rad/s or m, m/s; size n):
// frames, screws, velocities and pseudo-inertias in one pass, in this thread's workspace.
// No rotor energy (compute_rotor_kinetic_energy).
double compute_kinetic_energy(const Robot& robot, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd);

// The motors' rotors: ½ Σ armature_i q̇i² (J), the kinetic energy the armature adds to M(q).
double compute_rotor_kinetic_energy(const Robot& robot, const Eigen::VectorXd& qd);

}  // namespace robomech
