// SPDX-License-Identifier: MIT
// How far apart two configurations of the same robot are, joint by joint: a revolute joint's
// angle and the same angle ± 2π are one posture, so its difference is taken modulo 2π; a
// prismatic joint's is taken as it is. Used to tell whether two inverse-kinematics methods found
// the same solution. Tests: tests/kinematics/joint_distance_test.cpp.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/ik_solution.hpp"
#include "model/robot.hpp"

namespace robomech {

// q_a - q_b per joint, the revolute entries wrapped into [-π, π] (rad; prismatic in m).
// Throws std::invalid_argument when a size differs from the robot's n.
Eigen::VectorXd compute_joint_difference(const Robot& robot, const Eigen::VectorXd& q_a,
                                         const Eigen::VectorXd& q_b);

// The largest |entry| of compute_joint_difference: rad and m side by side, a "same posture?"
// measure rather than a physical distance.
double compute_joint_distance(const Robot& robot, const Eigen::VectorXd& q_a,
                              const Eigen::VectorXd& q_b);

// The smallest compute_joint_distance from q to the solutions' joint values; +infinity when
// there are none.
double compute_distance_to_nearest_solution(const Robot& robot,
                                            const std::vector<IkSolution>& solutions,
                                            const Eigen::VectorXd& q);

}  // namespace robomech
