// SPDX-License-Identifier: MIT
#include "dynamics/joint_space_dynamics.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>

#include "dynamics/mass_matrix.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "kinematics/chain_workspace.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"

namespace robomech {
namespace {

void check_size(const Eigen::VectorXd& x, int n, const char* function, const char* name) {
    if (x.size() != n)
        throw std::invalid_argument(std::string(function) + ": " + name + " has " +
                                    std::to_string(x.size()) + " values, the robot has " +
                                    std::to_string(n) + " joints");
}

Eigen::Vector3d gravity(const Robot& robot, const InverseDynamicsOptions& options) {
    return options.gravity ? robot.gravity_in_0 : Eigen::Vector3d::Zero();
}

// Frames, screws and pseudo-inertias of the chain at q, into the workspace.
ChainWorkspace& compute_chain(const Robot& robot, const Eigen::VectorXd& q) {
    ChainWorkspace& w = chain_workspace(robot.dof());
    compute_frames(robot, q, w.M_0);
    compute_screws(robot, w.M_0, w.L_0);
    compute_pseudo_inertias_in_0(robot, w.M_0, w.J_0);
    return w;
}

// M and F = -φ(q, q̇, 0) into `M` and `F` (already sized n).
void compute_M_and_F(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     const InverseDynamicsOptions& options, Eigen::MatrixXd& M,
                     Eigen::VectorXd& F) {
    ChainWorkspace& w = compute_chain(robot, q);
    compute_motion(w.L_0, qd, nullptr, w.W_0, w.H_0);
    compute_joint_actions(w.L_0, w.J_0, w.H_0, gravity(robot, options),
                          ActionMatrix::from_matrix(options.external_on_last_link), F);
    F = -F;
    compute_mass_matrix(w.L_0, w.J_0, w.J_hat, M);
    if (options.armature)
        for (int i = 0; i < robot.dof(); ++i) M(i, i) += robot.joints[i].armature;
}

}  // namespace

Eigen::VectorXd compute_joint_actions(const Robot& robot, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                      const InverseDynamicsOptions& options) {
    const int n = robot.dof();
    check_size(qd, n, "compute_joint_actions", "qd");
    check_size(qdd, n, "compute_joint_actions", "qdd");
    ChainWorkspace& w = compute_chain(robot, q);
    compute_motion(w.L_0, qd, &qdd, w.W_0, w.H_0);
    Eigen::VectorXd phi(n);
    compute_joint_actions(w.L_0, w.J_0, w.H_0, gravity(robot, options),
                          ActionMatrix::from_matrix(options.external_on_last_link), phi);
    if (options.armature)
        for (int i = 0; i < n; ++i) phi[i] += robot.joints[i].armature * qdd[i];
    return phi;
}

JointSpaceDynamics compute_joint_space_dynamics(const Robot& robot, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& qd,
                                                const InverseDynamicsOptions& options) {
    const int n = robot.dof();
    check_size(qd, n, "compute_joint_space_dynamics", "qd");
    JointSpaceDynamics dynamics;
    dynamics.M.resize(n, n);
    dynamics.F.resize(n);
    compute_M_and_F(robot, q, qd, options, dynamics.M, dynamics.F);
    return dynamics;
}

Eigen::VectorXd compute_forward_dynamics(const Robot& robot, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, const Eigen::VectorXd& phi,
                                         const InverseDynamicsOptions& options) {
    const int n = robot.dof();
    if (phi.size() != n)
        throw std::invalid_argument("compute_forward_dynamics: phi has the wrong size");
    check_size(qd, n, "compute_forward_dynamics", "qd");
    // M and the right-hand side live in this thread's scratch; the factorisation runs in place
    // (LLT on a Ref), so the only allocation is the returned q̈.
    thread_local Eigen::MatrixXd M;
    thread_local Eigen::VectorXd F;
    M.resize(n, n);
    F.resize(n);
    compute_M_and_F(robot, q, qd, options, M, F);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> cholesky(M);
    if (cholesky.info() != Eigen::Success)
        throw std::runtime_error("compute_forward_dynamics: the mass matrix is not positive definite");
    Eigen::VectorXd qdd = F + phi;
    cholesky.solveInPlace(qdd);
    return qdd;
}

}  // namespace robomech
