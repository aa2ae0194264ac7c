// SPDX-License-Identifier: MIT
// The motion lessons 5, 6 and 7 share: from the initial configuration to the goal, with every
// joint synchronised. On the course robot (or with a goal pose) the goal configuration is the
// admissible inverse-kinematics solution the slowest joint reaches first; otherwise it is given.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "dynamics/power_balance.hpp"
#include "model/robot.hpp"
#include "simbody/simbody_twin.hpp"
#include "simulation/action_laws.hpp"
#include "simulation/forward_dynamics_integration.hpp"
#include "trajectory/sampling.hpp"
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
LessonMotion plan_lesson_motion(const Robot& robot, ProfileKind kind,
                                const Eigen::VectorXd& q_initial,
                                const std::optional<Eigen::Matrix4d>& goal,
                                const std::optional<Eigen::VectorXd>& q_final);

// q, q̇, q̈ of every joint of the plan at time t (s).
PlannedState evaluate_plan(const SynchronisedPlan& plan, double t);

// Lesson 5's check of a sampled motion on the Simbody twin driven along it: at every frame the
// largest |difference| of the TCP position (twin X_GT origin against M0t·P), the tool frame
// (X_GT against M0t), the TCP velocity (v_GT against Ṗ = W0t·P) and the angular velocity of the
// last link (w_GB of link n against ω of W0n).
struct TwinMotionGaps {
    double position = 0.0;          // m
    double frame = 0.0;             // entries of the 4x4 tool frame
    double velocity = 0.0;          // m/s
    double angular_velocity = 0.0;  // rad/s
};
TwinMotionGaps compare_motion_with_twin(const Robot& robot, const SimbodyTwin& twin,
                                        const SampledTrajectory& samples);

// Lesson 7's quantities of an integrated motion.
// The total energy of a frame is compute_total_energy (dynamics/power_balance.hpp).

// Each joint's largest |q_integrated - q_planned| over the integrated frames (rad or m).
Eigen::VectorXd compute_tracking_error(const SynchronisedPlan& plan,
                                       const IntegratedMotion& motion);

// The energy at the first frame E0 and the largest |E(t_k) - E0| over the frames, relative to E0.
struct EnergyDrift {
    double E0 = 0.0;
    double relative_drift = 0.0;
};
EnergyDrift compute_energy_drift(const Robot& robot, const IntegratedMotion& motion,
                                 bool with_rotors);

}  // namespace robomech
