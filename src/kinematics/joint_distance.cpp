// SPDX-License-Identifier: MIT
#include "kinematics/joint_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "math/units.hpp"

namespace robomech {

Eigen::VectorXd compute_joint_difference(const Robot& robot, const Eigen::VectorXd& q_a,
                                         const Eigen::VectorXd& q_b) {
    const int n = robot.dof();
    if (q_a.size() != n || q_b.size() != n)
        throw std::invalid_argument("compute_joint_difference: configurations of size " +
                                    std::to_string(q_a.size()) + " and " +
                                    std::to_string(q_b.size()) + " for a robot of " +
                                    std::to_string(n) + " joints");
    Eigen::VectorXd difference = q_a - q_b;
    for (int i = 0; i < n; ++i)
        if (robot.joints[i].dh.type == JointType::Revolute)
            difference[i] = std::remainder(difference[i], 2 * kPi);
    return difference;
}

double compute_joint_distance(const Robot& robot, const Eigen::VectorXd& q_a,
                              const Eigen::VectorXd& q_b) {
    const Eigen::VectorXd difference = compute_joint_difference(robot, q_a, q_b);
    return difference.size() == 0 ? 0.0 : difference.cwiseAbs().maxCoeff();
}

double compute_distance_to_nearest_solution(const Robot& robot,
                                            const std::vector<IkSolution>& solutions,
                                            const Eigen::VectorXd& q) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const IkSolution& solution : solutions)
        nearest = std::min(nearest, compute_joint_distance(robot, solution.q, q));
    return nearest;
}

}  // namespace robomech
