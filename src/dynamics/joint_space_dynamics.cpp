// SPDX-License-Identifier: MIT
#include "dynamics/joint_space_dynamics.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>

#include "dynamics/mass_matrix.hpp"
#include "dynamics/pseudo_inertia.hpp"

namespace robomech {
namespace {

// Poses, screws and pseudo-inertias at q: what every quantity below starts from.
void compute_chain(const Robot& robot, const VectorX& q, ChainDynamicsData& data) {
    compute_forward_kinematics(robot, q, data.poses);
    compute_screws(robot, data.poses, data.screws);
    compute_pseudo_inertias_in_0(robot, data.poses, data.J_0);
}

// The chain's velocities, accelerations and actions at (q̇, q̈), after compute_chain.
void compute_actions(const Robot& robot, const VectorX& qd, const VectorX& qdd,
                     const InverseDynamicsOptions& options, ChainDynamicsData& data) {
    compute_velocities(data.screws, qd, data.velocities);
    compute_accelerations(data.screws, data.velocities, qdd, data.accelerations);
    compute_inverse_dynamics(robot, data.screws, data.J_0, data.accelerations, qdd, options,
                             data.actions);
}

}  // namespace

const VectorX& compute_joint_actions(const Robot& robot, const VectorX& q, const VectorX& qd,
                                     const VectorX& qdd, const InverseDynamicsOptions& options,
                                     ChainDynamicsData& data) {
    check_joint_vector_size("compute_joint_actions", "qd", qd, robot.dof());
    check_joint_vector_size("compute_joint_actions", "qdd", qdd, robot.dof());
    compute_chain(robot, q, data);
    compute_actions(robot, qd, qdd, options, data);
    return data.actions.phi;
}

VectorX compute_joint_actions(const Robot& robot, const VectorX& q, const VectorX& qd,
                              const VectorX& qdd, const InverseDynamicsOptions& options) {
    ChainDynamicsData data;
    return compute_joint_actions(robot, q, qd, qdd, options, data);
}

const MatrixX& compute_mass_matrix(const Robot& robot, const VectorX& q, bool with_armature,
                                   ChainDynamicsData& data) {
    compute_forward_kinematics(robot, q, data.poses);  // M needs no pseudo-inertia in frame 0
    compute_screws(robot, data.poses, data.screws);
    compute_mass_matrix(robot, data.poses, data.screws, with_armature, data.M);
    return data.M;
}

MatrixX compute_mass_matrix(const Robot& robot, const VectorX& q, bool with_armature) {
    ChainDynamicsData data;
    return compute_mass_matrix(robot, q, with_armature, data);
}

Real compute_kinetic_energy(const Robot& robot, const VectorX& q, const VectorX& qd,
                            ChainDynamicsData& data) {
    check_joint_vector_size("compute_kinetic_energy", "qd", qd, robot.dof());
    compute_chain(robot, q, data);
    compute_velocities(data.screws, qd, data.velocities);
    return compute_energy(robot, data.velocities, data.J_0).kinetic_total;
}

Real compute_kinetic_energy(const Robot& robot, const VectorX& q, const VectorX& qd) {
    ChainDynamicsData data;
    return compute_kinetic_energy(robot, q, qd, data);
}

void compute_joint_space_dynamics(const Robot& robot, const VectorX& q, const VectorX& qd,
                                  const InverseDynamicsOptions& options, ChainDynamicsData& data) {
    const int n = robot.dof();
    check_joint_vector_size("compute_joint_space_dynamics", "qd", qd, n);
    compute_chain(robot, q, data);
    data.zero.setZero(n);
    compute_actions(robot, qd, data.zero, options, data);
    data.F = -data.actions.phi;
    compute_mass_matrix(robot, data.poses, data.screws, options.armature, data.M);
}

JointSpaceDynamics compute_joint_space_dynamics(const Robot& robot, const VectorX& q,
                                                const VectorX& qd,
                                                const InverseDynamicsOptions& options) {
    ChainDynamicsData data;
    compute_joint_space_dynamics(robot, q, qd, options, data);
    return {data.M, data.F};
}

ForceParts compute_force_parts(const Robot& robot, const VectorX& q, const VectorX& qd,
                               const InverseDynamicsOptions& options) {
    check_joint_vector_size("compute_force_parts", "qd", qd, robot.dof());
    const VectorX at_rest = VectorX::Zero(robot.dof());
    InverseDynamicsOptions alone;  // no external action, no armature (q̈ = 0 anyway)
    alone.gravity = false;
    ChainDynamicsData data;
    ForceParts parts;
    parts.velocity_products = -compute_joint_actions(robot, q, qd, at_rest, alone, data);
    alone.external_on_last_link = options.external_on_last_link;
    parts.external = -compute_joint_actions(robot, q, at_rest, at_rest, alone, data);
    alone.external_on_last_link = ActionMatrix{};
    alone.gravity = options.gravity;
    parts.weight = -compute_joint_actions(robot, q, at_rest, at_rest, alone, data);
    return parts;
}

VectorX compute_forward_dynamics(const Robot& robot, const VectorX& q, const VectorX& qd,
                                 const VectorX& phi, const InverseDynamicsOptions& options,
                                 ChainDynamicsData& data) {
    check_joint_vector_size("compute_forward_dynamics", "phi", phi, robot.dof());
    compute_joint_space_dynamics(robot, q, qd, options, data);
    Eigen::LLT<Eigen::Ref<MatrixX>> cholesky(data.M);
    if (cholesky.info() != Eigen::Success)
        throw std::runtime_error(
            "compute_forward_dynamics: the mass matrix is not positive definite");
    VectorX qdd = data.F + phi;
    cholesky.solveInPlace(qdd);
    return qdd;
}

VectorX compute_forward_dynamics(const Robot& robot, const VectorX& q, const VectorX& qd,
                                 const VectorX& phi, const InverseDynamicsOptions& options) {
    ChainDynamicsData data;
    return compute_forward_dynamics(robot, q, qd, phi, options, data);
}

}  // namespace robomech
