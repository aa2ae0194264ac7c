// SPDX-License-Identifier: MIT
#include "velocity/acceleration.hpp"

#include <stdexcept>
#include <string>

#include "model/dh.hpp"
#include "velocity/dh_derivatives.hpp"

namespace robomech {

void compute_accelerations(const ChainScrews& screws, const ChainVelocities& velocities,
                           const VectorX& qdd, ChainAccelerations& accelerations) {
    const int n = static_cast<int>(screws.L_0.size()) - 1;
    check_joint_vector_size("compute_accelerations", "qdd", qdd, n);
    if (static_cast<int>(velocities.W_0.size()) != n + 1)
        throw std::invalid_argument("compute_accelerations: velocities of another chain");
    accelerations.H_im1_i_in_0.resize(n + 1);
    accelerations.H_0.resize(n + 1);
    accelerations.H_im1_i_in_0[0] = AccelerationMatrix();
    accelerations.H_0[0] = AccelerationMatrix();
    for (int i = 1; i <= n; ++i) {
        const MotionMatrix& W_im1_i = velocities.W_im1_i_in_0[i];
        const MotionMatrix& W_0_im1 = velocities.W_0[i - 1];
        const AccelerationMatrix H_im1_i =
            AccelerationMatrix::from_motion(screws.L_0[i] * qdd[i - 1]) + W_im1_i * W_im1_i;
        accelerations.H_im1_i_in_0[i] = H_im1_i;
        accelerations.H_0[i] = accelerations.H_0[i - 1] + H_im1_i + (W_0_im1 * 2.0) * W_im1_i;
    }
}

ChainAccelerations compute_accelerations(const ChainScrews& screws,
                                         const ChainVelocities& velocities, const VectorX& qdd) {
    ChainAccelerations accelerations;
    compute_accelerations(screws, velocities, qdd, accelerations);
    return accelerations;
}

DhDerivativeRoute compute_motion_by_dh_derivatives(const Robot& robot, const ChainPoses& poses,
                                                   const VectorX& q, const VectorX& qd,
                                                   const VectorX& qdd) {
    const int n = robot.dof();
    const char* function = "compute_motion_by_dh_derivatives";
    check_joint_vector_size(function, "q", q, n);
    check_joint_vector_size(function, "qd", qd, n);
    check_joint_vector_size(function, "qdd", qdd, n);
    DhDerivativeRoute route;
    route.M_dot_im1_i.assign(n + 1, Matrix4::Zero());
    route.M_ddot_im1_i.assign(n + 1, Matrix4::Zero());
    std::vector<Matrix4> W_0(n + 1, Matrix4::Zero()), H_0 = W_0;
    ChainVelocities& v = route.velocities;
    ChainAccelerations& a = route.accelerations;
    v.W_im1_i_in_0.assign(n + 1, MotionMatrix());
    v.W_0.assign(n + 1, MotionMatrix());
    a.H_im1_i_in_0.assign(n + 1, AccelerationMatrix());
    a.H_0.assign(n + 1, AccelerationMatrix());
    for (int i = 1; i <= n; ++i) {
        const DhRow& row = robot.joints[i - 1].dh;
        const Matrix4 dM = make_dh_transform_derivative(robot.convention, row, q[i - 1]);
        const Matrix4 d2M = make_dh_transform_second_derivative(robot.convention, row, q[i - 1]);
        route.M_dot_im1_i[i] = dM * qd[i - 1];
        route.M_ddot_im1_i[i] = d2M * qd[i - 1] * qd[i - 1] + dM * qdd[i - 1];
        const Matrix4 M_0_im1 = poses.M_0[i - 1].to_matrix();
        const Matrix4 M_i_0 = poses.M_0[i].inverse().to_matrix();
        const Matrix4 W_im1_i = M_0_im1 * route.M_dot_im1_i[i] * M_i_0;
        const Matrix4 H_im1_i = M_0_im1 * route.M_ddot_im1_i[i] * M_i_0;
        W_0[i] = W_0[i - 1] + W_im1_i;
        H_0[i] = H_0[i - 1] + H_im1_i + 2.0 * W_0[i - 1] * W_im1_i;
        v.W_im1_i_in_0[i] = MotionMatrix::from_matrix(W_im1_i);
        v.W_0[i] = MotionMatrix::from_matrix(W_0[i]);
        a.H_im1_i_in_0[i] = AccelerationMatrix::from_matrix(H_im1_i);
        a.H_0[i] = AccelerationMatrix::from_matrix(H_0[i]);
    }
    return route;
}

Vector3 make_angular_acceleration(const AccelerationMatrix& H) { return make_axial_vector(H.A); }

AccelerationMatrix make_acceleration_matrix(const Vector3& alpha, const Vector3& omega,
                                            const Vector3& a_P, const Vector3& P) {
    const Matrix3 Omega = make_cross_product_matrix(omega);
    const Matrix3 rotation_block = make_cross_product_matrix(alpha) + Omega * Omega;
    return {rotation_block, a_P - rotation_block * P};
}

}  // namespace robomech
