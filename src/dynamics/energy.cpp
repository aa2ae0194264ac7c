// SPDX-License-Identifier: MIT
#include "dynamics/energy.hpp"

#include <stdexcept>

#include "dynamics/pseudo_inertia.hpp"
#include "kinematics/chain_workspace.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/action_matrix.hpp"
#include "velocity/screw.hpp"

namespace robomech {

ChainEnergy compute_energy(const Robot& robot, const std::vector<Eigen::Matrix4d>& W_in_0,
                           const std::vector<Eigen::Matrix4d>& J_in_0) {
    const int n = robot.dof();
    ChainEnergy energy;
    energy.kinetic = Eigen::VectorXd::Zero(n);
    energy.potential = Eigen::VectorXd::Zero(n);
    for (int i = 1; i <= n; ++i) {
        const MotionMatrix W = MotionMatrix::from_matrix(W_in_0[i]);
        const PseudoInertiaMatrix J = PseudoInertiaMatrix::from_matrix(J_in_0[i]);
        energy.kinetic[i - 1] = 0.5 * pseudo_scalar_product(skew_product(W, J), W);
        // -trace{Hg J} with Hg = [0 g; 0 0]: -g · h.
        energy.potential[i - 1] = -robot.gravity_in_0.dot(J.h);
    }
    energy.kinetic_total = energy.kinetic.sum();
    energy.potential_total = energy.potential.sum();
    return energy;
}

double compute_kinetic_energy(const Robot& robot, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd) {
    const int n = robot.dof();
    if (qd.size() != n) throw std::invalid_argument("compute_kinetic_energy: qd has the wrong size");
    ChainWorkspace& w = chain_workspace(n);
    compute_frames(robot, q, w.M_0);
    compute_screws(robot, w.M_0, w.L_0);
    compute_pseudo_inertias_in_0(robot, w.M_0, w.J_0);
    MotionMatrix W;
    double energy = 0.0;
    for (int i = 1; i <= n; ++i) {
        W = W + w.L_0[i] * qd[i - 1];
        energy += pseudo_scalar_product(skew_product(W, w.J_0[i]), W);
    }
    return 0.5 * energy;
}

double compute_rotor_kinetic_energy(const Robot& robot, const Eigen::VectorXd& qd) {
    double energy = 0.0;
    for (int i = 0; i < robot.dof(); ++i) energy += 0.5 * robot.joints[i].armature * qd[i] * qd[i];
    return energy;
}

}  // namespace robomech
