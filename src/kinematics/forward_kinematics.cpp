// SPDX-License-Identifier: MIT
#include "kinematics/forward_kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/dh.hpp"

namespace robomech {

void compute_forward_kinematics(const Robot& robot, const VectorX& q, ChainPoses& poses) {
    const int n = robot.dof();
    check_joint_vector_size("compute_forward_kinematics", "q", q, n);
    poses.M_im1_i.resize(n + 1);
    poses.M_0.resize(n + 1);
    poses.dh_values.resize(n + 1);
    poses.M_im1_i[0] = RigidTransform();
    poses.M_0[0] = RigidTransform();
    for (int i = 1; i <= n; ++i) {
        const DhRow& row = robot.joints[i - 1].dh;
        const Real theta = joint_theta(row, q[i - 1]), d = joint_d(row, q[i - 1]);
        const DhJointValues values{cos(theta), sin(theta), d};  // once for both
        poses.dh_values[i] = values;
        make_dh_transform(robot.convention, row, values, poses.M_im1_i[i]);
        compose_with_dh_transform(poses.M_0[i - 1], robot.convention, row, values, poses.M_0[i]);
    }
    poses.M_0_t = poses.M_0[n] * robot.M_n_t;
}

ChainPoses compute_forward_kinematics(const Robot& robot, const VectorX& q) {
    ChainPoses poses;
    compute_forward_kinematics(robot, q, poses);
    return poses;
}

RigidTransform compute_relative_pose(const ChainPoses& poses, int i, int j) {
    const int last = static_cast<int>(poses.M_0.size()) - 1;
    if (i < 0 || j < 0 || i > last || j > last)
        throw std::out_of_range("compute_relative_pose: frames must be in 0.." +
                                std::to_string(last));
    return poses.M_0[i].inverse() * poses.M_0[j];
}

}  // namespace robomech
