// SPDX-License-Identifier: MIT
#include "velocity/singularities.hpp"

#include <Eigen/LU>
#include <stdexcept>
#include <string>

#include "velocity/jacobian.hpp"

namespace robomech {
namespace {

constexpr double kAxesMeetTolerance = 1e-9;  // m

}  // namespace

WristDecoupling compute_wrist_decoupling(const ChainScrews& screws) {
    WristDecoupling decoupling;
    if (screws.L_0.size() != 7) return decoupling;
    ScrewAxis axes[3];
    for (int k = 0; k < 3; ++k) {
        axes[k] = to_screw_axis(screws.L_0[4 + k]);
        if (screws.types[4 + k] != JointType::Revolute) return decoupling;
    }
    // The point nearest to the three axes, in least squares: Σ (I - u uᵀ)(W - P) = 0.
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d right = Eigen::Vector3d::Zero();
    for (const ScrewAxis& axis : axes) {
        const Eigen::Matrix3d projector =
            Eigen::Matrix3d::Identity() - axis.direction * axis.direction.transpose();
        normal += projector;
        right += projector * axis.point;
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
    if (!lu.isInvertible()) return decoupling;  // three parallel axes never meet in one point
    const Eigen::Vector3d W = lu.solve(right);
    for (const ScrewAxis& axis : axes) {
        const Eigen::Vector3d offset = W - axis.point;
        if ((offset - axis.direction * axis.direction.dot(offset)).norm() > kAxesMeetTolerance)
            return decoupling;
    }
    decoupling.spherical_wrist = true;
    decoupling.wrist_centre_0 = W;
    for (int k = 0; k < 3; ++k) {
        decoupling.C.col(k) = screws.L_0[1 + k].apply(W);
        decoupling.B.col(k) = axes[k].direction;
    }
    decoupling.arm_factor = decoupling.C.determinant();
    decoupling.wrist_factor = decoupling.B.determinant();
    return decoupling;
}

std::vector<double> compute_determinant_sweep(const Robot& robot, const Eigen::VectorXd& q,
                                              int joint, const std::vector<double>& values) {
    if (joint < 1 || joint > robot.dof())
        throw std::out_of_range("compute_determinant_sweep: joint " + std::to_string(joint) +
                                " outside 1.." + std::to_string(robot.dof()));
    std::vector<double> measures;
    Eigen::VectorXd q_swept = q;
    for (const double value : values) {
        q_swept[joint - 1] = value;
        const ChainPoses poses = compute_forward_kinematics(robot, q_swept);
        const JacobianProperties properties =
            compute_jacobian_properties(compute_tool_jacobian(poses, compute_screws(robot, poses)));
        measures.push_back(properties.determinant ? *properties.determinant
                                                  : properties.manipulability);
    }
    return measures;
}

}  // namespace robomech
