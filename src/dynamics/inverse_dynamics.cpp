// SPDX-License-Identifier: MIT
#include "dynamics/inverse_dynamics.hpp"

#include <stdexcept>

namespace robomech {

AccelerationMatrix make_gravity_acceleration_matrix(const Vector3& gravity_in_0) {
    return {Matrix3::Zero(), gravity_in_0};
}

ActionMatrix make_tcp_action_matrix(const ChainPoses& poses, const Vector3& force,
                                    const Vector3& moment) {
    return make_action_matrix(force, moment, poses.M_0_t.p);
}

void compute_inverse_dynamics(const Robot& robot, const ChainScrews& screws,
                              const std::vector<PseudoInertiaMatrix>& J_0,
                              const ChainAccelerations& accelerations, const VectorX& qdd,
                              const InverseDynamicsOptions& options, JointActions& actions) {
    const int n = robot.dof();
    if (static_cast<int>(J_0.size()) != n + 1 ||
        static_cast<int>(accelerations.H_0.size()) != n + 1 ||
        static_cast<int>(screws.L_0.size()) != n + 1 || qdd.size() != n)
        throw std::invalid_argument("compute_inverse_dynamics: arguments sized for another robot");
    const AccelerationMatrix H_g =
        make_gravity_acceleration_matrix(options.gravity ? robot.gravity_in_0 : Vector3::Zero());
    actions.phi.resize(n);
    actions.Phi_star_0.resize(n + 1);
    actions.Phi_star_0[0] = ActionMatrix();
    ActionMatrix Phi_star = options.external_on_last_link;  // Φ̃n, the action beyond link n
    for (int i = n; i >= 1; --i) {
        Phi_star = Phi_star + compute_link_action(accelerations.H_0[i], H_g, J_0[i]);
        actions.Phi_star_0[i] = Phi_star;
        actions.phi[i - 1] = -pseudo_scalar_product(Phi_star, screws.L_0[i]);
        if (options.armature) actions.phi[i - 1] += robot.joints[i - 1].armature * qdd[i - 1];
    }
}

JointActions compute_inverse_dynamics(const Robot& robot, const ChainScrews& screws,
                                      const std::vector<PseudoInertiaMatrix>& J_0,
                                      const ChainAccelerations& accelerations, const VectorX& qdd,
                                      const InverseDynamicsOptions& options) {
    JointActions actions;
    compute_inverse_dynamics(robot, screws, J_0, accelerations, qdd, options, actions);
    return actions;
}

}  // namespace robomech
