// SPDX-License-Identifier: MIT
#include "velocity/acceleration.hpp"

#include <stdexcept>
#include <string>

#include "math/homogeneous.hpp"
#include "model/dh.hpp"
#include "velocity/dh_derivatives.hpp"

namespace robomech {
namespace {

void check_size(const Eigen::VectorXd& x, int n, const char* function, const char* name) {
    if (x.size() != n)
        throw std::invalid_argument(std::string(function) + ": " + name + " has " +
                                    std::to_string(x.size()) + " values, the robot has " +
                                    std::to_string(n) + " joints");
}

}  // namespace

ChainAccelerations compute_accelerations(const ChainScrews& screws,
                                         const ChainVelocities& velocities,
                                         const Eigen::VectorXd& qdd) {
    const int n = static_cast<int>(screws.L_in_0.size()) - 1;
    check_size(qdd, n, "compute_accelerations", "qdd");
    if (static_cast<int>(velocities.W_0.size()) != n + 1)
        throw std::invalid_argument("compute_accelerations: velocities of another chain");
    ChainAccelerations accelerations;
    accelerations.H_rel_in_0.assign(n + 1, Eigen::Matrix4d::Zero());
    accelerations.H_0.assign(n + 1, Eigen::Matrix4d::Zero());
    for (int i = 1; i <= n; ++i) {
        const Eigen::Matrix4d& W_rel = velocities.W_rel_in_0[i];
        accelerations.H_rel_in_0[i] = screws.L_in_0[i] * qdd[i - 1] + W_rel * W_rel;
        accelerations.H_0[i] = accelerations.H_0[i - 1] + accelerations.H_rel_in_0[i] +
                               2.0 * velocities.W_0[i - 1] * W_rel;
    }
    return accelerations;
}

DhDerivativeRoute compute_motion_by_dh_derivatives(const Robot& robot, const ChainPoses& poses,
                                                   const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& qd,
                                                   const Eigen::VectorXd& qdd) {
    const int n = robot.dof();
    const char* function = "compute_motion_by_dh_derivatives";
    check_size(q, n, function, "q");
    check_size(qd, n, function, "qd");
    check_size(qdd, n, function, "qdd");
    DhDerivativeRoute route;
    route.M_dot_prev.assign(n + 1, Eigen::Matrix4d::Zero());
    route.M_ddot_prev.assign(n + 1, Eigen::Matrix4d::Zero());
    ChainVelocities& v = route.velocities;
    ChainAccelerations& a = route.accelerations;
    v.W_rel_in_0.assign(n + 1, Eigen::Matrix4d::Zero());
    v.W_0.assign(n + 1, Eigen::Matrix4d::Zero());
    a.H_rel_in_0.assign(n + 1, Eigen::Matrix4d::Zero());
    a.H_0.assign(n + 1, Eigen::Matrix4d::Zero());
    for (int i = 1; i <= n; ++i) {
        const DhRow& row = robot.joints[i - 1].dh;
        const Eigen::Matrix4d dM = make_dh_transform_derivative(robot.convention, row, q[i - 1]);
        const Eigen::Matrix4d d2M =
            make_dh_transform_second_derivative(robot.convention, row, q[i - 1]);
        route.M_dot_prev[i] = dM * qd[i - 1];
        route.M_ddot_prev[i] = d2M * qd[i - 1] * qd[i - 1] + dM * qdd[i - 1];
        const Eigen::Matrix4d& M_0_prev = poses.M_0[i - 1];
        const Eigen::Matrix4d M_i_0 = invert_homogeneous(poses.M_0[i]);
        v.W_rel_in_0[i] = M_0_prev * route.M_dot_prev[i] * M_i_0;
        v.W_0[i] = v.W_0[i - 1] + v.W_rel_in_0[i];
        a.H_rel_in_0[i] = M_0_prev * route.M_ddot_prev[i] * M_i_0;
        a.H_0[i] = a.H_0[i - 1] + a.H_rel_in_0[i] + 2.0 * v.W_0[i - 1] * v.W_rel_in_0[i];
    }
    return route;
}

Eigen::Vector3d make_angular_acceleration(const Eigen::Matrix4d& H, const Eigen::Matrix4d& W) {
    const Eigen::Matrix3d Omega = W.topLeftCorner<3, 3>();
    return make_axial_vector(H.topLeftCorner<3, 3>() - Omega * Omega);
}

Eigen::Vector3d make_point_acceleration(const Eigen::Matrix4d& H, const Eigen::Vector3d& P) {
    return H.topLeftCorner<3, 3>() * P + H.topRightCorner<3, 1>();
}

Eigen::Vector3d make_origin_acceleration(const Eigen::Matrix4d& H_0_i,
                                         const Eigen::Matrix4d& M_0_i) {
    return make_point_acceleration(H_0_i, M_0_i.topRightCorner<3, 1>());
}

Eigen::Matrix4d make_acceleration_matrix(const Eigen::Vector3d& alpha, const Eigen::Vector3d& omega,
                                         const Eigen::Vector3d& a_P, const Eigen::Vector3d& P) {
    const Eigen::Matrix3d Omega = make_cross_product_matrix(omega);
    const Eigen::Matrix3d rotation_block = make_cross_product_matrix(alpha) + Omega * Omega;
    Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
    H.topLeftCorner<3, 3>() = rotation_block;
    H.topRightCorner<3, 1>() = a_P - rotation_block * P;
    return H;
}

}  // namespace robomech
