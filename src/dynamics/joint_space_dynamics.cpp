// SPDX-License-Identifier: MIT
#include "dynamics/joint_space_dynamics.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "dynamics/mass_matrix.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

Eigen::VectorXd compute_joint_actions(const Robot& robot, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                      const InverseDynamicsOptions& options) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const ChainScrews screws = compute_screw_matrices(robot, poses);
    const ChainVelocities velocities = compute_velocities(screws, qd);
    const ChainAccelerations accelerations = compute_accelerations(screws, velocities, qdd);
    return compute_inverse_dynamics(robot, screws, compute_pseudo_inertias_in_0(robot, poses),
                                    accelerations.H_0, qdd, options)
        .phi;
}

JointSpaceDynamics compute_joint_space_dynamics(const Robot& robot, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& qd,
                                                const InverseDynamicsOptions& options) {
    const int n = robot.dof();
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const ChainScrews screws = compute_screw_matrices(robot, poses);
    const std::vector<Eigen::Matrix4d> J_in_0 = compute_pseudo_inertias_in_0(robot, poses);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const ChainAccelerations accelerations =
        compute_accelerations(screws, compute_velocities(screws, qd), zero);
    JointSpaceDynamics dynamics;
    dynamics.M = compute_mass_matrix(robot, screws, J_in_0, options.armature);
    dynamics.F = -compute_inverse_dynamics(robot, screws, J_in_0, accelerations.H_0, zero, options).phi;
    return dynamics;
}

Eigen::VectorXd compute_forward_dynamics(const Robot& robot, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, const Eigen::VectorXd& phi,
                                         const InverseDynamicsOptions& options) {
    if (phi.size() != robot.dof())
        throw std::invalid_argument("compute_forward_dynamics: phi has the wrong size");
    const JointSpaceDynamics dynamics = compute_joint_space_dynamics(robot, q, qd, options);
    const Eigen::LLT<Eigen::MatrixXd> cholesky(dynamics.M);
    if (cholesky.info() != Eigen::Success)
        throw std::runtime_error("compute_forward_dynamics: the mass matrix is not positive definite");
    return cholesky.solve(dynamics.F + phi);
}

}  // namespace robomech
