// SPDX-License-Identifier: MIT
#include "dynamics/inverse_dynamics.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

#include "math/matrix_operators.hpp"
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

JointActions compute_inverse_dynamics(const Robot& robot, const ChainScrews& screws,
                                      const std::vector<Eigen::Matrix4d>& J_in_0,
                                      const std::vector<Eigen::Matrix4d>& H_in_0,
                                      const Eigen::VectorXd& qdd,
                                      const InverseDynamicsOptions& options) {
    const int n = robot.dof();
    if (static_cast<int>(J_in_0.size()) != n + 1 || static_cast<int>(H_in_0.size()) != n + 1 ||
        static_cast<int>(screws.L_in_0.size()) != n + 1 || qdd.size() != n)
        throw std::invalid_argument("compute_inverse_dynamics: arguments sized for another robot");
    const Eigen::Matrix4d Hg =
        options.gravity ? make_gravity_acceleration_matrix(robot.gravity_in_0) : Eigen::Matrix4d::Zero();
    JointActions actions;
    actions.phi = Eigen::VectorXd::Zero(n);
    actions.Phi_star.assign(n + 1, Eigen::Matrix4d::Zero());
    Eigen::Matrix4d Phi_star_next = options.external_on_last_link;  // Φ*n+1 + Φ̃n
    for (int i = n; i >= 1; --i) {
        const Eigen::Matrix4d& J_i = J_in_0[i];
        actions.Phi_star[i] = -skew(H_in_0[i] * J_i) + skew(Hg * J_i) + Phi_star_next;
        actions.phi[i - 1] = -pseudo_scalar_product(actions.Phi_star[i], screws.L_in_0[i]);
        if (options.armature) actions.phi[i - 1] += robot.joints[i - 1].armature * qdd[i - 1];
        Phi_star_next = actions.Phi_star[i];
    }
    return actions;
}

}  // namespace robomech
