// SPDX-License-Identifier: MIT
#include "dynamics/mass_matrix.hpp"

#include <stdexcept>

#include "math/action_matrix.hpp"

namespace robomech {

void compute_composite_pseudo_inertias(const std::vector<PseudoInertiaMatrix>& J_0,
                                       CompositePseudoInertias& composites) {
    std::vector<PseudoInertiaMatrix>& J_hat = composites.J_hat;
    const int n = static_cast<int>(J_0.size()) - 1;
    J_hat.resize(n + 2);
    J_hat[0] = PseudoInertiaMatrix();
    J_hat[n + 1] = PseudoInertiaMatrix();
    for (int h = n; h >= 1; --h) J_hat[h] = J_hat[h + 1] + J_0[h];
}

CompositePseudoInertias compute_composite_pseudo_inertias(
    const std::vector<PseudoInertiaMatrix>& J_0) {
    CompositePseudoInertias composites;
    compute_composite_pseudo_inertias(J_0, composites);
    return composites;
}

void compute_mass_matrix(const Robot& robot, const ChainScrews& screws,
                         const CompositePseudoInertias& composites, bool with_armature,
                         Eigen::MatrixXd& M) {
    const std::vector<PseudoInertiaMatrix>& J_hat = composites.J_hat;
    const int n = robot.dof();
    if (static_cast<int>(screws.L_0.size()) != n + 1 || static_cast<int>(J_hat.size()) != n + 2)
        throw std::invalid_argument("compute_mass_matrix: arguments sized for another robot");
    M.resize(n, n);
    for (int j = n; j >= 1; --j) {
        const ActionMatrix column = skew_product(screws.L_0[j], J_hat[j]);  // skew{L0j Ĵj}
        for (int i = 1; i <= j; ++i) {
            const double m_ij = pseudo_scalar_product(column, screws.L_0[i]);
            M(i - 1, j - 1) = m_ij;
            M(j - 1, i - 1) = m_ij;
        }
        if (with_armature) M(j - 1, j - 1) += robot.joints[j - 1].armature;
    }
}

Eigen::MatrixXd compute_mass_matrix(const Robot& robot, const ChainScrews& screws,
                                    const CompositePseudoInertias& composites, bool with_armature) {
    Eigen::MatrixXd M;
    compute_mass_matrix(robot, screws, composites, with_armature, M);
    return M;
}

}  // namespace robomech
