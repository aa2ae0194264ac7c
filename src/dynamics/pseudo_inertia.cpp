// SPDX-License-Identifier: MIT
#include "dynamics/pseudo_inertia.hpp"

#include <stdexcept>

namespace robomech {
namespace {

// Second moments ∫ r rᵀ dm from an inertia tensor ∫ (|r|² 1 - r rᵀ) dm about the same point.
Eigen::Matrix3d second_moments_from_tensor(const Eigen::Matrix3d& I) {
    return 0.5 * I.trace() * Eigen::Matrix3d::Identity() - I;
}

Eigen::Matrix3d tensor_from_second_moments(const Eigen::Matrix3d& S) {
    return S.trace() * Eigen::Matrix3d::Identity() - S;
}

}  // namespace

PseudoInertiaMatrix to_pseudo_inertia_matrix(const LinkInertia& inertia) {
    const double m = inertia.mass;
    const Eigen::Vector3d& c = inertia.com_in_link;
    const Eigen::Matrix3d second_moments =
        second_moments_from_tensor(inertia.inertia_about_com) + m * (c * c.transpose());
    // Exactly symmetric, whatever round-off the tensor carries: J enters trace products whose
    // symmetry the dynamics tests check bit for bit.
    return {0.5 * (second_moments + second_moments.transpose()), m * c, m};
}

Eigen::Matrix4d to_pseudo_inertia(const LinkInertia& inertia) {
    return to_pseudo_inertia_matrix(inertia).to_matrix();
}

LinkInertia from_pseudo_inertia(const Eigen::Matrix4d& J) {
    LinkInertia inertia;
    inertia.mass = J(3, 3);
    if (!(inertia.mass > 0.0))
        throw std::invalid_argument("from_pseudo_inertia: the mass J(4,4) must be > 0");
    inertia.com_in_link = J.topRightCorner<3, 1>() / inertia.mass;
    const Eigen::Vector3d& c = inertia.com_in_link;
    const Eigen::Matrix3d about_com =
        J.topLeftCorner<3, 3>() - inertia.mass * c * c.transpose();
    inertia.inertia_about_com = tensor_from_second_moments(about_com);
    return inertia;
}

Eigen::Matrix4d to_frame_pseudo_inertia(const Eigen::Matrix4d& M_a_b, const Eigen::Matrix4d& J_in_b) {
    const Eigen::Matrix4d J = M_a_b * J_in_b * M_a_b.transpose();
    return 0.5 * (J + J.transpose());  // exactly symmetric, as in to_pseudo_inertia
}

std::vector<Eigen::Matrix4d> compute_pseudo_inertias_in_0(const Robot& robot, const ChainPoses& poses) {
    std::vector<Eigen::Matrix4d> J_in_0(robot.dof() + 1, Eigen::Matrix4d::Zero());
    for (int i = 1; i <= robot.dof(); ++i)
        J_in_0[i] = to_frame(RigidTransform::from_matrix(poses.M_0[i]),
                             to_pseudo_inertia_matrix(make_link_inertia(robot, i)))
                        .to_matrix();
    return J_in_0;
}

void compute_pseudo_inertias_in_0(const Robot& robot, const std::vector<RigidTransform>& M_0,
                                  std::vector<PseudoInertiaMatrix>& J_0) {
    const int n = robot.dof();
    for (int i = 1; i < n; ++i)
        J_0[i] = to_frame(M_0[i], to_pseudo_inertia_matrix(robot.links[i - 1].inertia));
    J_0[n] = to_frame(M_0[n], to_pseudo_inertia_matrix(make_last_link_with_payload(robot)));
}

}  // namespace robomech
