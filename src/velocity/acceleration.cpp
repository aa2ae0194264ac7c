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
    AccelerationMatrix H_0_i;
    for (int i = 1; i <= n; ++i) {
        const MotionMatrix L = MotionMatrix::from_matrix(screws.L_in_0[i]);
        const MotionMatrix W_rel = MotionMatrix::from_matrix(velocities.W_rel_in_0[i]);
        const MotionMatrix W_0_prev = MotionMatrix::from_matrix(velocities.W_0[i - 1]);
        const AccelerationMatrix H_rel =
            AccelerationMatrix::from_motion(L * qdd[i - 1]) + W_rel * W_rel;
        H_0_i = H_0_i + H_rel + (W_0_prev * 2.0) * W_rel;
        accelerations.H_rel_in_0[i] = H_rel.to_matrix();
        accelerations.H_0[i] = H_0_i.to_matrix();
    }
    return accelerations;
}

AccelerationMatrix make_acceleration_step(const AccelerationMatrix& H_0_prev,
                                          const MotionMatrix& W_0_prev, const MotionMatrix& L_0_i,
                                          double qd_i, double qdd_i) {
    const MotionMatrix W_rel = L_0_i * qd_i;
    AccelerationMatrix H = (W_rel + W_0_prev * 2.0) * W_rel;
    H.A += H_0_prev.A;
    H.A(0, 1) -= L_0_i.omega.z() * qdd_i;
    H.A(0, 2) += L_0_i.omega.y() * qdd_i;
    H.A(1, 0) += L_0_i.omega.z() * qdd_i;
    H.A(1, 2) -= L_0_i.omega.x() * qdd_i;
    H.A(2, 0) -= L_0_i.omega.y() * qdd_i;
    H.A(2, 1) += L_0_i.omega.x() * qdd_i;
    H.a += H_0_prev.a + L_0_i.v * qdd_i;
    return H;
}

void compute_motion(const std::vector<MotionMatrix>& L_0, const Eigen::VectorXd& qd,
                    const Eigen::VectorXd* qdd, std::vector<MotionMatrix>& W_0,
                    std::vector<AccelerationMatrix>& H_0) {
    const int n = static_cast<int>(qd.size());
    W_0[0] = MotionMatrix();
    H_0[0] = AccelerationMatrix();
    for (int i = 1; i <= n; ++i) {
        H_0[i] = make_acceleration_step(H_0[i - 1], W_0[i - 1], L_0[i], qd[i - 1],
                                        qdd ? (*qdd)[i - 1] : 0.0);
        W_0[i] = W_0[i - 1] + L_0[i] * qd[i - 1];
    }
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
