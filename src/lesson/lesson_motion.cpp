// SPDX-License-Identifier: MIT
#include "lesson/lesson_motion.hpp"

#include "velocity/numerical_inverse_kinematics.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "math/input_error.hpp"

namespace robomech {

LessonMotion plan_lesson_motion(const Robot& robot, ProfileKind kind, const Eigen::VectorXd& q_initial,
                                const std::optional<Eigen::Matrix4d>& goal,
                                const std::optional<Eigen::VectorXd>& q_final) {
    LessonMotion motion;
    motion.q_initial = q_initial;
    if (q_final) {
        motion.q_final = *q_final;
        motion.q_final_origin = "given with --q-final";
    } else {
        if (!goal && !is_course_robot(robot))
            throw InputError("--q-final or --pose: the worked example's goal is for the course "
                             "robot; give the goal of '" + robot.name + "'");
        const Eigen::Matrix4d M_0_t_goal = goal ? *goal : worked_example_goal_pose();
        if (describe_paul_family_mismatch(robot).empty()) {
            const PaulIkResult ik = solve_paul_inverse_kinematics(robot, M_0_t_goal, q_initial);
            const int nearest = choose_nearest_admissible(robot, ik.solutions, q_initial);
            if (nearest < 0) {
                std::string reasons;
                for (const JointViolation& v : ik.solutions[0].violations)
                    reasons += "\n  " + describe_violation(robot, v);
                throw InputError("the goal pose cannot be reached inside the joint ranges:" + reasons);
            }
            motion.q_final = ik.solutions[nearest].q;
            motion.q_final_origin = "NS" + std::to_string(nearest + 1) +
                                    " of Paul's method, the admissible solution reached first";
        } else {
            const NumericalIkResult ik = solve_numerical_inverse_kinematics(robot, M_0_t_goal, q_initial);
            if (!ik.converged || !ik.solution.admissible)
                throw InputError("the numerical inverse kinematics found no admissible configuration "
                                 "for the goal pose (" + ik.reason + ")");
            motion.q_final = ik.solution.q;
            motion.q_final_origin = "numerical inverse kinematics from the initial configuration";
        }
    }
    motion.plan = plan_synchronised(robot, kind, motion.q_initial, motion.q_final);
    return motion;
}

PlannedState evaluate_plan(const SynchronisedPlan& plan, double t) {
    const int n = static_cast<int>(plan.joints.size());
    PlannedState state{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    for (int i = 0; i < n; ++i) {
        const ProfileState joint = evaluate_profile(plan.joints[i].profile, t);
        state.q[i] = joint.q;
        state.qd[i] = joint.qd;
        state.qdd[i] = joint.qdd;
    }
    return state;
}

}  // namespace robomech
