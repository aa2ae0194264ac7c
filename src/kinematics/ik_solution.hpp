// SPDX-License-Identifier: MIT
// What every inverse-kinematics method returns per solution: the joint values, whether they lie
// inside the joint ranges (and which joint does not, by how much), and the pose error of the
// solution's forward kinematics against the goal. Shared by the closed form (Paul's method) and
// the numerical solver, and by the rule that picks one solution for a motion.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "math/real.hpp"
#include "model/robot.hpp"

namespace robomech {

struct JointViolation {
    int joint = 0;      // 1..n
    Real value = 0.0;   // rad or m
    Real excess = 0.0;  // how far outside the range (> 0), rad or m
};

struct IkSolution {
    VectorX q;                               // rad / m
    bool admissible = false;                 // every joint inside its range
    std::vector<JointViolation> violations;  // empty when admissible
    Real pose_error = 0.0;                   // max abs difference of FK(q)'s M0t and the goal
    bool singular = false;  // at a singularity: wrist, shoulder (q1 free) or full stretch
};

// Revolute joints outside their range are shifted by ±2π where that brings them inside;
// prismatic joints are left as they are.
VectorX wrap_into_ranges(const Robot& robot, const VectorX& q);

// Admissibility and violations of q against the joint ranges (a 1e-12 margin absorbs round-off
// at a limit), and the pose error against the goal.
IkSolution make_ik_solution(const Robot& robot, const VectorX& q, const Matrix4& M_0_t_goal,
                            bool singular);

// The admissible solution that the slowest joint reaches soonest from q_from: the smallest
// max_i |q_i - q_from,i| / v_max,i (the time a synchronised motion is bounded by), ties broken
// by the Euclidean distance. -1 when no solution is admissible.
int choose_nearest_admissible(const Robot& robot, const std::vector<IkSolution>& solutions,
                              const VectorX& q_from);

// "joint 2 (prismatic) would need q2 = 1.3500 m, 0.3500 m beyond its range [0, 1] m" for the
// person reading; revolute values in degrees.
std::string describe_violation(const Robot& robot, const JointViolation& violation);

// Throws InputError naming `what` when M is not a rigid transform (RᵀR = I and det R = 1 to
// 1e-9, bottom row 0 0 0 1) or has a non-finite entry.
void check_goal_pose(const Matrix4& M, const std::string& what);

}  // namespace robomech
