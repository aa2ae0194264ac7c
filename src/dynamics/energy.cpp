// SPDX-License-Identifier: MIT
#include "dynamics/energy.hpp"

#include "dynamics/inverse_dynamics.hpp"

namespace robomech {

ChainEnergy compute_energy(const Robot& robot, const std::vector<Eigen::Matrix4d>& W_in_0,
                           const std::vector<Eigen::Matrix4d>& J_in_0) {
    const int n = robot.dof();
    const Eigen::Matrix4d Hg = make_gravity_acceleration_matrix(robot.gravity_in_0);
    ChainEnergy energy;
    energy.kinetic = Eigen::VectorXd::Zero(n);
    energy.potential = Eigen::VectorXd::Zero(n);
    for (int i = 1; i <= n; ++i) {
        energy.kinetic[i - 1] = 0.5 * (W_in_0[i] * J_in_0[i] * W_in_0[i].transpose()).trace();
        energy.potential[i - 1] = -(Hg * J_in_0[i]).trace();
    }
    energy.kinetic_total = energy.kinetic.sum();
    energy.potential_total = energy.potential.sum();
    return energy;
}

double compute_rotor_kinetic_energy(const Robot& robot, const Eigen::VectorXd& qd) {
    double energy = 0.0;
    for (int i = 0; i < robot.dof(); ++i) energy += 0.5 * robot.joints[i].armature * qd[i] * qd[i];
    return energy;
}

}  // namespace robomech
