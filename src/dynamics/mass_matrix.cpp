// SPDX-License-Identifier: MIT
#include "dynamics/mass_matrix.hpp"

#include <stdexcept>

#include "dynamics/pseudo_inertia.hpp"
#include "math/action_matrix.hpp"
#include "model/dh.hpp"

namespace robomech {
namespace {

// Φ = skew{L J} for the joint's screw along z through the origin of the frame J is given in:
// skew_product(make_screw_matrix_in_own_frame(type), J) with its zero products left out.
ActionMatrix compute_column_action(JointType type, const PseudoInertiaMatrix& J) {
    if (type == JointType::Revolute)  // C = tr(S) z - S z, F = z × h
        return {Vector3(-J.S(0, 2), -J.S(1, 2), J.S(0, 0) + J.S(1, 1)),
                Vector3(-J.h[1], J.h[0], 0.0)};
    return {Vector3(J.h[1], -J.h[0], 0.0), Vector3(0.0, 0.0, J.m)};  // h × z, m z
}

// Φ • L for the screw along z: C·z (revolute) or F·z (prismatic).
Real pseudo_scalar_product_with_z_screw(const ActionMatrix& Phi, JointType type) {
    return type == JointType::Revolute ? Phi.C[2] : Phi.F[2];
}

}  // namespace

CompositePseudoInertias compute_composite_pseudo_inertias(
    const std::vector<PseudoInertiaMatrix>& J_0) {
    const int n = static_cast<int>(J_0.size()) - 1;
    CompositePseudoInertias composites;
    composites.J_hat.resize(n + 2);
    for (int h = n; h >= 1; --h) composites.J_hat[h] = composites.J_hat[h + 1] + J_0[h];
    return composites;
}

void compute_mass_matrix(const Robot& robot, const ChainPoses& poses, const ChainScrews& screws,
                         bool with_armature, MatrixX& M) {
    const int n = robot.dof();
    if (static_cast<int>(poses.dh_values.size()) != n + 1 ||
        static_cast<int>(screws.L_0.size()) != n + 1)
        throw std::invalid_argument("compute_mass_matrix: poses of another chain");
    const DhConvention convention = robot.convention;
    const bool standard = convention == DhConvention::Standard;
    // The DH step from the axis frame of joint k + 1 to that of joint k: joint k's (standard:
    // frame k to k - 1) or joint k + 1's (modified: frame k + 1 to k).
    const auto step_down = [&](int k, auto X) {
        const int joint = standard ? k : k + 1;
        return to_parent_frame(convention, robot.joints[joint - 1].dh, poses.dh_values[joint], X);
    };
    M.resize(n, n);
    PseudoInertiaMatrix J_hat;  // links i..n, in the frame of joint i's axis
    for (int i = n; i >= 1; --i) {
        const PseudoInertiaMatrix J_i = make_link_pseudo_inertia(robot, i);
        if (standard)
            J_hat = step_down(i, J_hat + J_i);  // frame i, then i - 1
        else
            J_hat = (i == n ? J_hat : step_down(i, J_hat)) + J_i;  // frame i + 1, then i
        const JointType type_i = robot.joints[i - 1].dh.type;
        const ActionMatrix Phi_i = compute_column_action(type_i, J_hat);  // skew{L_i Ĵi}
        M(i - 1, i - 1) = pseudo_scalar_product_with_z_screw(Phi_i, type_i);
        // The column in frame 0, where every L0k is at hand: six products per entry.
        const ActionMatrix Phi_i_in_0 = to_frame(poses.M_0[joint_axis_frame(convention, i)], Phi_i);
        for (int k = 1; k < i; ++k) {
            const Real m_ki = pseudo_scalar_product(Phi_i_in_0, screws.L_0[k]);
            M(k - 1, i - 1) = m_ki;
            M(i - 1, k - 1) = m_ki;
        }
        if (with_armature) M(i - 1, i - 1) += robot.joints[i - 1].armature;
    }
}

MatrixX compute_mass_matrix(const Robot& robot, const ChainPoses& poses, const ChainScrews& screws,
                            bool with_armature) {
    MatrixX M;
    compute_mass_matrix(robot, poses, screws, with_armature, M);
    return M;
}

}  // namespace robomech
