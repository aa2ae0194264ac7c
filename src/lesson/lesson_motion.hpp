// SPDX-License-Identifier: MIT
// The motion lessons 5, 6 and 7 share: from the initial configuration to the goal, with every
// joint synchronised. On the course robot (or with a goal pose) the goal configuration is the
// admissible inverse-kinematics solution the slowest joint reaches first; otherwise it is given.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "model/robot.hpp"
#include "simulation/action_laws.hpp"
#include "trajectory/synchronise.hpp"

namespace robomech {

struct LessonMotion {
    Eigen::VectorXd q_initial;
    Eigen::VectorXd q_final;
    std::string q_final_origin;  // how q_final was chosen, for the narration
    SynchronisedPlan plan;
};

// goal: the tool pose to reach (its nearest admissible IK solution is q_final); q_final: the
// goal configuration directly. With neither, the worked example's goal on the course robot.
// Throws InputError when no admissible solution exists or nothing defines the goal.
LessonMotion plan_lesson_motion(const Robot& robot, ProfileKind kind, const Eigen::VectorXd& q_initial,
                                const std::optional<Eigen::Matrix4d>& goal,
                                const std::optional<Eigen::VectorXd>& q_final);

// q, q̇, q̈ of every joint of the plan at time t (s).
PlannedState evaluate_plan(const SynchronisedPlan& plan, double t);

}  // namespace robomech
