// SPDX-License-Identifier: MIT
#include "dynamics/mass_matrix.hpp"

#include <algorithm>

namespace robomech {

std::vector<Eigen::Matrix4d> compute_composite_pseudo_inertias(const std::vector<Eigen::Matrix4d>& J_in_0) {
    const int n = static_cast<int>(J_in_0.size()) - 1;
    std::vector<Eigen::Matrix4d> J_hat(n + 2, Eigen::Matrix4d::Zero());
    for (int h = n; h >= 1; --h) J_hat[h] = J_hat[h + 1] + J_in_0[h];
    J_hat.pop_back();
    return J_hat;
}

Eigen::MatrixXd compute_mass_matrix(const Robot& robot, const ChainScrews& screws,
                                    const std::vector<Eigen::Matrix4d>& J_in_0, bool with_armature) {
    const int n = robot.dof();
    const std::vector<Eigen::Matrix4d> J_hat = compute_composite_pseudo_inertias(J_in_0);
    Eigen::MatrixXd M(n, n);
    for (int i = 1; i <= n; ++i)
        for (int j = i; j <= n; ++j) {
            const int h = std::max(i, j);
            const double m_ij = (screws.L_in_0[i] * J_hat[h] * screws.L_in_0[j].transpose()).trace();
            M(i - 1, j - 1) = m_ij;
            M(j - 1, i - 1) = m_ij;
        }
    if (with_armature)
        for (int i = 0; i < n; ++i) M(i, i) += robot.joints[i].armature;
    return M;
}

}  // namespace robomech
