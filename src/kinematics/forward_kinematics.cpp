// SPDX-License-Identifier: MIT
#include "kinematics/forward_kinematics.hpp"

#include <stdexcept>
#include <string>

#include "math/homogeneous.hpp"
#include "model/dh.hpp"

namespace robomech {

ChainPoses compute_forward_kinematics(const Robot& robot, const Eigen::VectorXd& q) {
    const int n = robot.dof();
    if (q.size() != n)
        throw std::invalid_argument("compute_forward_kinematics: q has " +
                                    std::to_string(q.size()) + " values, the robot has " +
                                    std::to_string(n) + " joints");
    ChainPoses poses;
    poses.M_prev.assign(n + 1, Eigen::Matrix4d::Identity());
    poses.M_0.assign(n + 1, Eigen::Matrix4d::Identity());
    for (int i = 1; i <= n; ++i) {
        poses.M_prev[i] = make_dh_transform(robot.convention, robot.joints[i - 1].dh, q[i - 1]);
        poses.M_0[i] = poses.M_0[i - 1] * poses.M_prev[i];
    }
    poses.M_0_t = poses.M_0[n] * robot.M_n_t;
    return poses;
}

Eigen::Matrix4d compute_relative_pose(const ChainPoses& poses, int i, int j) {
    const int last = static_cast<int>(poses.M_0.size()) - 1;
    if (i < 0 || j < 0 || i > last || j > last)
        throw std::out_of_range("compute_relative_pose: frames must be in 0.." +
                                std::to_string(last));
    return invert_homogeneous(poses.M_0[i]) * poses.M_0[j];
}

}  // namespace robomech
