// SPDX-License-Identifier: MIT
// Numerical inverse kinematics for any chain: damped least squares on the tool Jacobian
// (Levenberg-Marquardt), for robots whose structure has no closed form. Each step solves
//   Δq = Jᵀ (J Jᵀ + λ² 1)⁻¹ e,   e = (rotation error as a rotation vector, position error)
// in frame 0, keeps the joints inside their ranges, and adapts λ: smaller after a step that
// lowers the error, larger after one that does not. Tests: numerical_inverse_kinematics_test.cpp.
#pragma once

#include <Eigen/Core>
#include <string>

#include "kinematics/ik_solution.hpp"
#include "model/robot.hpp"

namespace robomech {

struct NumericalIkOptions {
    double tolerance = 1e-12;  // pose error (max abs entry of FK(q)'s M0t - goal) to stop at
    int max_iterations = 300;
    double initial_damping = 1e-2;  // λ
    bool respect_ranges = true;     // keep every step inside the joint ranges
    int restarts = 10;              // further descents from spread-out starts if one stalls
};

struct NumericalIkResult {
    IkSolution solution;  // the last iterate, with its admissibility and pose error
    bool converged = false;
    int iterations = 0;     // over all descents
    int restarts_used = 0;  // 0: the first descent from q_start converged (or none did)
    std::string reason;     // why it stopped: converged, iteration cap, stalled
};

// Starts from q_start (size n). Throws InputError for a goal that is not a rigid transform.
NumericalIkResult solve_numerical_inverse_kinematics(const Robot& robot,
                                                     const Eigen::Matrix4d& M_0_t_goal,
                                                     const Eigen::VectorXd& q_start,
                                                     const NumericalIkOptions& options = {});

}  // namespace robomech
