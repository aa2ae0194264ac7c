// SPDX-License-Identifier: MIT
#include "dynamics/pseudo_inertia.hpp"

#include <stdexcept>
#include <string>

namespace robomech {
namespace {

Matrix3 tensor_from_second_moments(const Matrix3& S) { return S.trace() * Matrix3::Identity() - S; }

}  // namespace

PseudoInertiaMatrix make_link_pseudo_inertia(const Robot& robot, int i) {
    const int n = robot.dof();
    if (i < 1 || i > n)
        throw std::out_of_range("make_link_pseudo_inertia: link " + std::to_string(i) +
                                " outside 1.." + std::to_string(n));
    const PseudoInertiaMatrix J_link = to_pseudo_inertia(robot.links[i - 1].inertia);
    if (i < n) return J_link;
    const Real ratio = robot.payload.ratio;
    const PseudoInertiaMatrix J_payload = to_pseudo_inertia(robot.payload.full_load);
    return {J_link.S + ratio * J_payload.S, J_link.h + ratio * J_payload.h,
            J_link.m + ratio * J_payload.m};
}

LinkInertia from_pseudo_inertia(const PseudoInertiaMatrix& J) {
    LinkInertia inertia;
    inertia.mass = J.m;
    if (!(inertia.mass > 0.0))
        throw std::invalid_argument("from_pseudo_inertia: the mass J(4,4) must be > 0");
    inertia.com_in_link = J.h / inertia.mass;
    const Vector3& c = inertia.com_in_link;
    inertia.inertia_about_com = tensor_from_second_moments(J.S - inertia.mass * c * c.transpose());
    return inertia;
}

void compute_pseudo_inertias_in_0(const Robot& robot, const ChainPoses& poses,
                                  std::vector<PseudoInertiaMatrix>& J_0) {
    const int n = robot.dof();
    if (static_cast<int>(poses.M_0.size()) != n + 1)
        throw std::invalid_argument("compute_pseudo_inertias_in_0: poses of another chain");
    J_0.resize(n + 1);
    J_0[0] = PseudoInertiaMatrix();
    for (int i = 1; i <= n; ++i)
        J_0[i] = to_frame(poses.M_0[i], make_link_pseudo_inertia(robot, i));
}

std::vector<PseudoInertiaMatrix> compute_pseudo_inertias_in_0(const Robot& robot,
                                                              const ChainPoses& poses) {
    std::vector<PseudoInertiaMatrix> J_0;
    compute_pseudo_inertias_in_0(robot, poses, J_0);
    return J_0;
}

}  // namespace robomech
