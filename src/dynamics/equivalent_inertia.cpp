// SPDX-License-Identifier: MIT
#include "dynamics/equivalent_inertia.hpp"

#include "dynamics/pseudo_inertia.hpp"
#include "velocity/screw.hpp"

namespace robomech {

Eigen::VectorXd compute_equivalent_inertias(const Robot& robot, const ChainPoses& poses,
                                            bool with_armature) {
    const int n = robot.dof();
    Eigen::VectorXd inertia = Eigen::VectorXd::Zero(n);
    for (int i = 1; i <= n; ++i) {
        // The frame whose z axis is joint i's axis (i-1 standard, i modified).
        const int a = joint_axis_frame(robot.convention, i);
        for (int k = i; k <= n; ++k) {
            const PseudoInertiaMatrix I_ak =
                to_frame(compute_relative_pose(poses, a, k), make_link_pseudo_inertia(robot, k));
            inertia[i - 1] += robot.joints[i - 1].dh.type == JointType::Revolute
                                  ? I_ak.S(0, 0) + I_ak.S(1, 1)
                                  : I_ak.m;
        }
        if (with_armature) inertia[i - 1] += robot.joints[i - 1].armature;
    }
    return inertia;
}

}  // namespace robomech
