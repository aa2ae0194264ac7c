// SPDX-License-Identifier: MIT
#include "dynamics/mass_matrix.hpp"

#include <stdexcept>
#include <string>

#include "dynamics/pseudo_inertia.hpp"
#include "kinematics/chain_workspace.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/action_matrix.hpp"

namespace robomech {
namespace {

void add_armature(const Robot& robot, Eigen::MatrixXd& M) {
    for (int i = 0; i < robot.dof(); ++i) M(i, i) += robot.joints[i].armature;
}

}  // namespace

std::vector<Eigen::Matrix4d> compute_composite_pseudo_inertias(const std::vector<Eigen::Matrix4d>& J_in_0) {
    const int n = static_cast<int>(J_in_0.size()) - 1;
    std::vector<Eigen::Matrix4d> J_hat(n + 2, Eigen::Matrix4d::Zero());
    for (int h = n; h >= 1; --h) J_hat[h] = J_hat[h + 1] + J_in_0[h];
    J_hat.pop_back();
    return J_hat;
}

void compute_mass_matrix(const std::vector<MotionMatrix>& L_0,
                         const std::vector<PseudoInertiaMatrix>& J_0,
                         std::vector<PseudoInertiaMatrix>& J_hat, Eigen::MatrixXd& M) {
    const int n = static_cast<int>(M.rows());
    J_hat[n + 1] = PseudoInertiaMatrix();
    for (int j = n; j >= 1; --j) {
        J_hat[j] = J_hat[j + 1] + J_0[j];
        const ActionMatrix column = skew_product(L_0[j], J_hat[j]);  // skew{L0j Ĵj}
        for (int i = 1; i <= j; ++i) {
            const double m_ij = pseudo_scalar_product(column, L_0[i]);
            M(i - 1, j - 1) = m_ij;
            M(j - 1, i - 1) = m_ij;
        }
    }
}

Eigen::MatrixXd compute_mass_matrix(const Robot& robot, const ChainScrews& screws,
                                    const std::vector<Eigen::Matrix4d>& J_in_0, bool with_armature) {
    const int n = robot.dof();
    if (static_cast<int>(screws.L_in_0.size()) != n + 1 || static_cast<int>(J_in_0.size()) != n + 1)
        throw std::invalid_argument("compute_mass_matrix: arguments sized for another robot");
    std::vector<MotionMatrix> L_0(n + 1);
    std::vector<PseudoInertiaMatrix> J_0(n + 1), J_hat(n + 2);
    for (int i = 1; i <= n; ++i) {
        L_0[i] = MotionMatrix::from_matrix(screws.L_in_0[i]);
        J_0[i] = PseudoInertiaMatrix::from_matrix(J_in_0[i]);
    }
    Eigen::MatrixXd M(n, n);
    compute_mass_matrix(L_0, J_0, J_hat, M);
    if (with_armature) add_armature(robot, M);
    return M;
}

Eigen::MatrixXd compute_mass_matrix(const Robot& robot, const Eigen::VectorXd& q,
                                    bool with_armature) {
    const int n = robot.dof();
    ChainWorkspace& w = chain_workspace(n);
    compute_frames(robot, q, w.M_0);
    compute_screws(robot, w.M_0, w.L_0);
    compute_pseudo_inertias_in_0(robot, w.M_0, w.J_0);
    Eigen::MatrixXd M(n, n);
    compute_mass_matrix(w.L_0, w.J_0, w.J_hat, M);
    if (with_armature) add_armature(robot, M);
    return M;
}

}  // namespace robomech
