// SPDX-License-Identifier: MIT
#include "velocity/jacobian.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace robomech {
namespace {

void check_frame(const ChainScrews& screws, int frame) {
    const int n = static_cast<int>(screws.L_0.size()) - 1;
    if (frame < 1 || frame > n)
        throw std::out_of_range("Jacobian of frame " + std::to_string(frame) + ": frames are 1.." +
                                std::to_string(n));
}

// The column [ω; X P] of a screw-like matrix X = (ω, v) at the point P.
Vector6 column_at(const MotionMatrix& X, const Vector3& P) {
    Vector6 column;
    column << X.omega, X.apply(P);
    return column;
}

}  // namespace

MatrixX compute_frame_jacobian(const ChainScrews& screws, int frame, const Vector3& P_0) {
    check_frame(screws, frame);
    const int n = static_cast<int>(screws.L_0.size()) - 1;
    MatrixX J = MatrixX::Zero(6, n);
    for (int i = 1; i <= frame; ++i) J.col(i - 1) = column_at(screws.L_0[i], P_0);
    return J;
}

MatrixX compute_tool_jacobian(const ChainPoses& poses, const ChainScrews& screws) {
    const int n = static_cast<int>(screws.L_0.size()) - 1;
    return compute_frame_jacobian(screws, n, poses.M_0_t.p);
}

MatrixX compute_tool_jacobian(const Robot& robot, const VectorX& q) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    return compute_tool_jacobian(poses, compute_screws(robot, poses));
}

MatrixX compute_frame_jacobian_derivative(const ChainScrews& screws,
                                          const ChainVelocities& velocities, int frame,
                                          const Vector3& P_0) {
    check_frame(screws, frame);
    const int n = static_cast<int>(screws.L_0.size()) - 1;
    const Vector3 P_dot_0 = velocities.W_0[frame].apply(P_0);
    MatrixX J_dot = MatrixX::Zero(6, n);
    for (int i = 1; i <= frame; ++i) {
        const MotionMatrix& L = screws.L_0[i];
        // The axis of joint i moves with link i-1 (standard) or link i (modified): both give
        // L̇0i = [W0,i-1, L0i], because L0i commutes with its own W(i-1,i) = L0i q̇i.
        J_dot.col(i - 1) = column_at(commutator(velocities.W_0[i - 1], L), P_0);
        J_dot.col(i - 1).tail<3>() += L.omega.cross(P_dot_0);
    }
    return J_dot;
}

MatrixX compute_tool_jacobian_derivative(const ChainPoses& poses, const ChainScrews& screws,
                                         const ChainVelocities& velocities) {
    const int n = static_cast<int>(screws.L_0.size()) - 1;
    return compute_frame_jacobian_derivative(screws, velocities, n, poses.M_0_t.p);
}

JacobianProperties compute_jacobian_properties(const MatrixX& J) {
    JacobianProperties properties;
    if (J.rows() == J.cols()) properties.determinant = J.partialPivLu().determinant();
    const Eigen::JacobiSVD<MatrixX> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    properties.singular_values = svd.singularValues();
    const Eigen::Index r = properties.singular_values.size();
    const Real largest = properties.singular_values[0];
    const Real smallest = properties.singular_values[r - 1];
    properties.condition_number =
        smallest > 0.0 ? largest / smallest : std::numeric_limits<Real>::infinity();
    properties.manipulability = properties.singular_values.prod();
    properties.weakest_joint_motion = svd.matrixV().col(r - 1);
    properties.weakest_twist = svd.matrixU().col(r - 1);
    return properties;
}

Matrix3 make_euler_rate_matrix(EulerConvention convention, const Vector3& angles) {
    // R1(φ) and R1(φ) R2(θ) are make_rotation_from_euler with the later angles set to zero.
    const Matrix3 R_1 = make_rotation_from_euler(convention, Vector3(angles[0], 0.0, 0.0));
    const Matrix3 R_12 = make_rotation_from_euler(convention, Vector3(angles[0], angles[1], 0.0));
    Matrix3 E;
    E.col(0) = make_euler_axis(convention, 0);
    E.col(1) = R_1 * make_euler_axis(convention, 1);
    E.col(2) = R_12 * make_euler_axis(convention, 2);
    return E;
}

AnalyticJacobian compute_analytic_jacobian(const MatrixX& J, const Matrix3& R_0_t,
                                           EulerConvention convention, double singular_tolerance) {
    if (J.rows() != 6) throw std::invalid_argument("compute_analytic_jacobian: J must have 6 rows");
    const EulerAngles euler = to_euler_angles(convention, R_0_t, singular_tolerance);
    AnalyticJacobian analytic;
    analytic.convention = convention;
    analytic.angles = euler.branch_1;
    analytic.E = make_euler_rate_matrix(convention, analytic.angles);
    analytic.E_determinant = analytic.E.determinant();
    analytic.singular = euler.singular;
    analytic.J_A = J;
    if (!analytic.singular) {
        analytic.J_A.topRows<3>() = analytic.E.partialPivLu().solve(J.topRows<3>());
    } else {
        Eigen::JacobiSVD<MatrixX> svd(MatrixX(analytic.E),
                                      Eigen::ComputeFullU | Eigen::ComputeFullV);
        svd.setThreshold(singular_tolerance);
        analytic.J_A.topRows<3>() = svd.solve(MatrixX(J.topRows<3>()));
    }
    return analytic;
}

}  // namespace robomech
