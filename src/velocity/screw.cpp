// SPDX-License-Identifier: MIT
#include "velocity/screw.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "math/homogeneous.hpp"

namespace robomech {

Eigen::Matrix3d make_cross_product_matrix(const Eigen::Vector3d& u) {
    Eigen::Matrix3d A;
    // clang-format off
    A << 0, -u.z(), u.y(),
         u.z(), 0, -u.x(),
         -u.y(), u.x(), 0;
    // clang-format on
    return A;
}

Eigen::Vector3d make_axial_vector(const Eigen::Matrix3d& A) {
    return 0.5 * Eigen::Vector3d(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
}

Eigen::Matrix4d make_screw_matrix_in_own_frame(JointType type) {
    return make_screw_matrix(type, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
}

Eigen::Matrix4d make_screw_matrix(JointType type, const Eigen::Vector3d& u,
                                  const Eigen::Vector3d& P) {
    Eigen::Matrix4d L = Eigen::Matrix4d::Zero();
    if (type == JointType::Revolute) {
        // A body turning about the axis moves its point at the origin with ω × (0 - P) = P × ω.
        L.topLeftCorner<3, 3>() = make_cross_product_matrix(u);
        L.topRightCorner<3, 1>() = P.cross(u);
    } else {
        L.topRightCorner<3, 1>() = u;
    }
    return L;
}

Eigen::Matrix4d to_frame(const Eigen::Matrix4d& M_a_b, const Eigen::Matrix4d& X_in_b) {
    return M_a_b * X_in_b * invert_homogeneous(M_a_b);
}

ScrewAxis to_screw_axis(const Eigen::Matrix4d& L) {
    ScrewAxis axis;
    const Eigen::Vector3d u = make_axial_vector(L.topLeftCorner<3, 3>());
    const Eigen::Vector3d v = L.topRightCorner<3, 1>();
    if (u.norm() > 0.5) {
        axis.type = JointType::Revolute;
        axis.direction = u.normalized();
        // v = P × u, so u × v = P - u (u·P): the foot of the perpendicular from the origin.
        axis.point = axis.direction.cross(v);
    } else {
        axis.type = JointType::Prismatic;
        axis.direction = v.normalized();
        axis.point.setZero();
    }
    return axis;
}

int joint_axis_frame(DhConvention convention, int i) {
    return convention == DhConvention::Standard ? i - 1 : i;
}

MotionMatrix make_joint_screw(JointType type, const RigidTransform& M_0_k) {
    const Eigen::Vector3d z = M_0_k.R.col(2);
    if (type == JointType::Revolute) return {z, M_0_k.p.cross(z)};
    return {Eigen::Vector3d::Zero(), z};
}

void compute_screws(const Robot& robot, const std::vector<RigidTransform>& M_0,
                    std::vector<MotionMatrix>& L_0) {
    for (int i = 1; i <= robot.dof(); ++i)
        L_0[i] = make_joint_screw(robot.joints[i - 1].dh.type,
                                  M_0[joint_axis_frame(robot.convention, i)]);
}

ChainScrews compute_screw_matrices(const Robot& robot, const ChainPoses& poses) {
    const int n = robot.dof();
    if (static_cast<int>(poses.M_0.size()) != n + 1)
        throw std::invalid_argument("compute_screw_matrices: the poses hold " +
                                    std::to_string(poses.M_0.size()) + " frames, the robot " +
                                    std::to_string(n + 1));
    ChainScrews screws;
    screws.types.assign(n + 1, JointType::Revolute);
    screws.L_in_0.assign(n + 1, Eigen::Matrix4d::Zero());
    for (int i = 1; i <= n; ++i) {
        const JointType type = robot.joints[i - 1].dh.type;
        screws.types[i] = type;
        const Eigen::Matrix4d& M_0_k = poses.M_0[joint_axis_frame(robot.convention, i)];
        screws.L_in_0[i] = make_joint_screw(type, RigidTransform::from_matrix(M_0_k)).to_matrix();
    }
    return screws;
}

}  // namespace robomech
