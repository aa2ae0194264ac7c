// SPDX-License-Identifier: MIT
#include "velocity/velocity.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace robomech {

ChainVelocities compute_velocities(const ChainScrews& screws, const Eigen::VectorXd& qd) {
    const int n = static_cast<int>(screws.L_in_0.size()) - 1;
    if (qd.size() != n)
        throw std::invalid_argument("compute_velocities: qd has " + std::to_string(qd.size()) +
                                    " values, the robot has " + std::to_string(n) + " joints");
    ChainVelocities velocities;
    velocities.W_rel_in_0.assign(n + 1, Eigen::Matrix4d::Zero());
    velocities.W_0.assign(n + 1, Eigen::Matrix4d::Zero());
    for (int i = 1; i <= n; ++i) {
        velocities.W_rel_in_0[i] = screws.L_in_0[i] * qd[i - 1];
        velocities.W_0[i] = velocities.W_0[i - 1] + velocities.W_rel_in_0[i];
    }
    return velocities;
}

Eigen::Vector3d make_angular_velocity(const Eigen::Matrix4d& W) {
    return make_axial_vector(W.topLeftCorner<3, 3>());
}

Eigen::Vector3d make_point_velocity(const Eigen::Matrix4d& W, const Eigen::Vector3d& P) {
    return W.topLeftCorner<3, 3>() * P + W.topRightCorner<3, 1>();
}

Eigen::Vector3d make_origin_velocity(const Eigen::Matrix4d& W_0_i, const Eigen::Matrix4d& M_0_i) {
    return make_point_velocity(W_0_i, M_0_i.topRightCorner<3, 1>());
}

Eigen::Matrix4d make_velocity_matrix(const Eigen::Vector3d& omega, const Eigen::Vector3d& v_P,
                                     const Eigen::Vector3d& P) {
    Eigen::Matrix4d W = Eigen::Matrix4d::Zero();
    W.topLeftCorner<3, 3>() = make_cross_product_matrix(omega);
    W.topRightCorner<3, 1>() = v_P - omega.cross(P);
    return W;
}

}  // namespace robomech
