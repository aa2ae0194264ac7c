// SPDX-License-Identifier: MIT
#include "dynamics/energy.hpp"

#include <stdexcept>

#include "math/action_matrix.hpp"

namespace robomech {

ChainEnergy compute_energy(const Robot& robot, const ChainVelocities& velocities,
                           const std::vector<PseudoInertiaMatrix>& J_0) {
    const int n = robot.dof();
    if (static_cast<int>(velocities.W_0.size()) != n + 1 || static_cast<int>(J_0.size()) != n + 1)
        throw std::invalid_argument("compute_energy: arguments sized for another robot");
    ChainEnergy energy;
    energy.kinetic.resize(n);
    energy.potential.resize(n);
    for (int i = 1; i <= n; ++i) {
        const MotionMatrix& W = velocities.W_0[i];
        energy.kinetic[i - 1] = 0.5 * pseudo_scalar_product(skew_product(W, J_0[i]), W);
        // -trace{Hg J} with Hg = [0 g; 0 0]: -g · h.
        energy.potential[i - 1] = -robot.gravity_in_0.dot(J_0[i].h);
    }
    energy.kinetic_total = energy.kinetic.sum();
    energy.potential_total = energy.potential.sum();
    return energy;
}

Real compute_rotor_kinetic_energy(const Robot& robot, const VectorX& qd) {
    Real energy = 0.0;
    for (int i = 0; i < robot.dof(); ++i) energy += 0.5 * robot.joints[i].armature * qd[i] * qd[i];
    return energy;
}

}  // namespace robomech
