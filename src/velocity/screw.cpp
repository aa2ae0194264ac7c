// SPDX-License-Identifier: MIT
#include "velocity/screw.hpp"

#include <stdexcept>
#include <string>

namespace robomech {

MotionMatrix make_screw_matrix(JointType type, const Vector3& u, const Vector3& P) {
    // A body turning about the axis moves its point at the origin with ω × (0 - P) = P × ω.
    if (type == JointType::Revolute) return {u, P.cross(u)};
    return {Vector3::Zero(), u};
}

MotionMatrix make_screw_matrix_in_own_frame(JointType type) {
    return make_screw_matrix(type, Vector3::UnitZ(), Vector3::Zero());
}

ScrewAxis to_screw_axis(const MotionMatrix& L) {
    ScrewAxis axis;
    if (L.omega.norm() > 0.5) {
        axis.type = JointType::Revolute;
        axis.direction = L.omega.normalized();
        // v = P × u, so u × v = P - u (u·P): the foot of the perpendicular from the origin.
        axis.point = axis.direction.cross(L.v);
    } else {
        axis.type = JointType::Prismatic;
        axis.direction = L.v.normalized();
        axis.point.setZero();
    }
    return axis;
}

int joint_axis_frame(DhConvention convention, int i) {
    return convention == DhConvention::Standard ? i - 1 : i;
}

void compute_screws(const Robot& robot, const ChainPoses& poses, ChainScrews& screws) {
    const int n = robot.dof();
    if (static_cast<int>(poses.M_0.size()) != n + 1)
        throw std::invalid_argument("compute_screws: the poses hold " +
                                    std::to_string(poses.M_0.size()) + " frames, the robot " +
                                    std::to_string(n + 1));
    screws.types.resize(n + 1, JointType::Revolute);
    screws.L_0.resize(n + 1);
    screws.L_0[0] = MotionMatrix();
    for (int i = 1; i <= n; ++i) {
        const JointType type = robot.joints[i - 1].dh.type;
        const RigidTransform& M_0_k = poses.M_0[joint_axis_frame(robot.convention, i)];
        screws.types[i] = type;
        screws.L_0[i] = make_screw_matrix(type, M_0_k.R.col(2), M_0_k.p);
    }
}

ChainScrews compute_screws(const Robot& robot, const ChainPoses& poses) {
    ChainScrews screws;
    compute_screws(robot, poses, screws);
    return screws;
}

}  // namespace robomech
