// SPDX-License-Identifier: MIT
#include "dynamics/inverse_dynamics.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

#include "velocity/screw.hpp"

namespace robomech {

Eigen::Matrix4d make_gravity_acceleration_matrix(const Eigen::Vector3d& gravity_in_0) {
    Eigen::Matrix4d Hg = Eigen::Matrix4d::Zero();
    Hg.topRightCorner<3, 1>() = gravity_in_0;
    return Hg;
}

Eigen::Matrix4d make_action_matrix(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                                   const Eigen::Vector3d& point) {
    Eigen::Matrix4d Phi = Eigen::Matrix4d::Zero();
    Phi.topLeftCorner<3, 3>() = make_cross_product_matrix(moment + point.cross(force));
    Phi.topRightCorner<3, 1>() = force;
    Phi.bottomLeftCorner<1, 3>() = -force.transpose();
    return Phi;
}

Eigen::Matrix4d make_tcp_action_matrix(const Robot& robot, const Eigen::VectorXd& q,
                                       const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
    std::vector<RigidTransform> M_0(robot.dof() + 1);
    return make_action_matrix(force, moment, compute_frames(robot, q, M_0).p);
}

JointActions compute_inverse_dynamics(const Robot& robot, const ChainScrews& screws,
                                      const std::vector<Eigen::Matrix4d>& J_in_0,
                                      const std::vector<Eigen::Matrix4d>& H_in_0,
                                      const Eigen::VectorXd& qdd,
                                      const InverseDynamicsOptions& options) {
    const int n = robot.dof();
    if (static_cast<int>(J_in_0.size()) != n + 1 || static_cast<int>(H_in_0.size()) != n + 1 ||
        static_cast<int>(screws.L_in_0.size()) != n + 1 || qdd.size() != n)
        throw std::invalid_argument("compute_inverse_dynamics: arguments sized for another robot");
    const Eigen::Vector3d g = options.gravity ? robot.gravity_in_0 : Eigen::Vector3d::Zero();
    JointActions actions;
    actions.phi = Eigen::VectorXd::Zero(n);
    actions.Phi_star.assign(n + 1, Eigen::Matrix4d::Zero());
    ActionMatrix Phi_star = ActionMatrix::from_matrix(options.external_on_last_link);  // Φ̃n
    for (int i = n; i >= 1; --i) {
        Phi_star = make_action_step(Phi_star, AccelerationMatrix::from_matrix(H_in_0[i]), g,
                                    PseudoInertiaMatrix::from_matrix(J_in_0[i]));
        actions.Phi_star[i] = Phi_star.to_matrix();
        actions.phi[i - 1] =
            -pseudo_scalar_product(Phi_star, MotionMatrix::from_matrix(screws.L_in_0[i]));
        if (options.armature) actions.phi[i - 1] += robot.joints[i - 1].armature * qdd[i - 1];
    }
    return actions;
}

ActionMatrix make_action_step(const ActionMatrix& Phi_star_next, const AccelerationMatrix& H_0_i,
                              const Eigen::Vector3d& g, const PseudoInertiaMatrix& J_0_i) {
    AccelerationMatrix H_minus_Hg = H_0_i;
    H_minus_Hg.a -= g;
    return Phi_star_next - skew_product(H_minus_Hg, J_0_i);
}

void compute_joint_actions(const std::vector<MotionMatrix>& L_0,
                           const std::vector<PseudoInertiaMatrix>& J_0,
                           const std::vector<AccelerationMatrix>& H_0, const Eigen::Vector3d& g,
                           const ActionMatrix& external_on_last_link, Eigen::VectorXd& phi) {
    ActionMatrix Phi_star = external_on_last_link;
    for (int i = static_cast<int>(phi.size()); i >= 1; --i) {
        Phi_star = make_action_step(Phi_star, H_0[i], g, J_0[i]);
        phi[i - 1] = -pseudo_scalar_product(Phi_star, L_0[i]);
    }
}

}  // namespace robomech
