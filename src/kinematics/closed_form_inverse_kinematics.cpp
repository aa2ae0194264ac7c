// SPDX-License-Identifier: MIT
#include "kinematics/closed_form_inverse_kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "kinematics/forward_kinematics.hpp"
#include "kinematics/ik_subproblems.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"
#include "model/dh.hpp"
#include "model/dh_convention_change.hpp"

namespace robomech {
namespace {

double wrap_angle(double angle) { return std::remainder(angle, 2 * kPi); }

Eigen::Matrix3d make_z_rotation(double angle) {
    return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

double z_angle_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// M0k for the first k joints at q (k <= q.size()).
RigidTransform compose_first_joints(const Robot& robot, const Eigen::VectorXd& q, int k) {
    RigidTransform M;
    for (int i = 0; i < k; ++i)
        M = M * make_dh_transform(robot.convention, robot.joints[i].dh, q[i]);
    return M;
}

struct WristAngles {
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    bool singular = false;
};

// q4, q5, q6 from R36 for any wrist whose three axes meet. The chain's rotation is
// R36 = B0 Rz(q4) B1 Rz(q5) B2 Rz(q6) B3 (DhFactors), so X = B0ᵀ R36 B3ᵀ = Rz(q4) B1 Rz(q5) B2
// Rz(q6). Axis 6 (a = B2 z) is left alone by q6 and axis 4 by q4: zᵀ X z = bᵀ Rz(q5) a with b = B1ᵀ
// z, one equation a cos q5 + b sin q5 = c with two branches. Then q4 turns B1 Rz(q5) a onto X z,
// and q6 is what remains. When axes 4 and 6 line up (the wrist singularity) only q4 ± q6 is
// defined: q4 keeps its current value.
std::vector<WristAngles> solve_wrist_orientation(const Robot& robot, const Eigen::Matrix3d& R_3_6,
                                                 double q4_current) {
    std::array<DhFactors, 3> f;
    for (int i = 0; i < 3; ++i) f[i] = split_dh_row(robot.convention, robot.joints[3 + i].dh);
    const Eigen::Matrix3d B0 = f[0].pre.R, B1 = (f[0].post * f[1].pre).R,
                          B2 = (f[1].post * f[2].pre).R, B3 = f[2].post.R;
    const Eigen::Matrix3d X = B0.transpose() * R_3_6 * B3.transpose();
    const Eigen::Vector3d a = B2.col(2), b = B1.row(2).transpose(), x = X.col(2);
    const CosineSineSolutions q5_branches = solve_cosine_sine_equation(
        b.x() * a.x() + b.y() * a.y(), b.y() * a.x() - b.x() * a.y(), X(2, 2) - b.z() * a.z());
    std::vector<WristAngles> out;
    for (const double q5_first : q5_branches.x) {
        WristAngles angles;
        const Eigen::Vector3d y = B1 * make_z_rotation(q5_first) * a;
        // Axes 4 and 6 in line: X z along z (then y, which q4 turns onto X z, is along z too).
        angles.singular = x.head<2>().norm() <= kWristSingularTolerance;
        const double q4 =
            angles.singular ? q4_current : std::atan2(x.y(), x.x()) - std::atan2(y.y(), y.x());
        // q5 again, now from a vector rather than a cosine: exact also near the singularity.
        const Eigen::Vector3d z = B1.transpose() * make_z_rotation(q4).transpose() * x;
        const double q5 = std::atan2(z.y(), z.x()) - std::atan2(a.y(), a.x());
        const Eigen::Matrix3d rest =
            (make_z_rotation(q4) * B1 * make_z_rotation(q5) * B2).transpose() * X;
        angles.q = Eigen::Vector3d(q4, q5, z_angle_of(rest));
        out.push_back(angles);
    }
    return out;
}

std::string wrist_branch_name(const WristAngles& wrist, std::size_t k, std::size_t count) {
    if (wrist.singular) return "wrist singular";
    return count == 1 ? "wrist (double root)" : (k == 0 ? "wrist +" : "wrist -");
}

void solve_spherical_wrist(const Robot& robot, const Eigen::VectorXd& q_current,
                           ClosedFormIkResult* result) {
    ClosedFormSteps& steps = result->steps;
    const WristCentreInFrames centre = locate_wrist_centre(robot);
    steps.wrist_centre_in_n = centre.in_n;
    steps.wrist_centre = RigidTransform::from_matrix(steps.M_0_n).apply(centre.in_n);
    const ArmPositionResult arm =
        solve_arm_position(robot, centre.in_3, steps.wrist_centre, q_current.head<3>());
    steps.polynomial = arm.polynomial;
    if (!arm.failure.empty()) {
        result->failure = arm.failure;
        return;
    }
    const Eigen::Matrix3d R_0_6 = steps.M_0_n.topLeftCorner<3, 3>();
    for (std::size_t k = 0; k < arm.solutions.size(); ++k) {
        const ArmPositionSolution& solution = arm.solutions[k];
        ClosedFormArmBranch branch{solution.q, compose_first_joints(robot, solution.q, 3).R};
        branch.R_3_6 = branch.R_0_3.transpose() * R_0_6;
        branch.shoulder_singular = solution.shoulder_singular;
        branch.full_stretch = solution.full_stretch;
        steps.arm.push_back(branch);
        result->shoulder_singular |= solution.shoulder_singular;
        result->full_stretch |= solution.full_stretch;
        const std::vector<WristAngles> wrist =
            solve_wrist_orientation(robot, branch.R_3_6, q_current[3]);
        for (std::size_t j = 0; j < wrist.size(); ++j) {
            Eigen::VectorXd q(6);
            q << solution.q, wrist[j].q;
            result->wrist_singular |= wrist[j].singular;
            const bool singular =
                wrist[j].singular || solution.shoulder_singular || solution.full_stretch;
            keep_distinct_solution(robot, q, steps.M_0_t, singular,
                                   "arm " + std::to_string(k + 1) + ", " +
                                       wrist_branch_name(wrist[j], j, wrist.size()),
                                   result);
        }
    }
    if (result->solutions.empty())
        result->failure =
            "the wrist cannot turn to the orientation the arm leaves it (R36): its axes reach "
            "no such rotation";
}

// SCARA: the arm places a point on joint 4's axis (R-R-P-R) or the tool point (R-R-P); joint 4
// takes what turn is left.
void solve_scara(const Robot& robot, const Eigen::VectorXd& q_current, ClosedFormIkResult* result) {
    ClosedFormSteps& steps = result->steps;
    const bool has_wrist = robot.dof() == 4;
    DhFactors f4;
    if (has_wrist) f4 = split_dh_row(robot.convention, robot.joints[3].dh);
    const Eigen::Vector3d point_in_3 = has_wrist ? f4.pre.p : robot.M_n_t.p;
    steps.wrist_centre_in_n = has_wrist ? f4.post.inverse().p : robot.M_n_t.p;
    steps.wrist_centre = RigidTransform::from_matrix(steps.M_0_n).apply(steps.wrist_centre_in_n);
    const ArmPositionResult arm =
        solve_arm_position(robot, point_in_3, steps.wrist_centre, q_current.head<3>());
    steps.polynomial = arm.polynomial;
    result->failure = arm.failure;
    const Eigen::Matrix3d R_0_n = steps.M_0_n.topLeftCorner<3, 3>();
    for (std::size_t k = 0; k < arm.solutions.size(); ++k) {
        const ArmPositionSolution& solution = arm.solutions[k];
        ClosedFormArmBranch branch{solution.q, compose_first_joints(robot, solution.q, 3).R};
        branch.R_3_6 = branch.R_0_3.transpose() * R_0_n;
        branch.shoulder_singular = solution.shoulder_singular;
        branch.full_stretch = solution.full_stretch;
        steps.arm.push_back(branch);
        result->shoulder_singular |= solution.shoulder_singular;
        result->full_stretch |= solution.full_stretch;
        Eigen::VectorXd q(robot.dof());
        q.head<3>() = solution.q;
        if (has_wrist)
            q[3] =
                z_angle_of((branch.R_0_3 * f4.pre.R).transpose() * R_0_n * f4.post.R.transpose());
        keep_distinct_solution(robot, q, steps.M_0_t,
                               solution.shoulder_singular || solution.full_stretch,
                               "elbow " + std::to_string(k + 1), result);
    }
    if (result->solutions.empty() && result->failure.empty())
        result->failure =
            "the goal's orientation is not one the SCARA can take (its tool only turns about "
            "the vertical axis)";
}

// The course robot keeps Paul's method: its four solutions as Paul lists them.
void solve_course_robot(const Robot& robot, const Eigen::VectorXd& q_current,
                        ClosedFormIkResult* result) {
    const PaulIkResult paul = solve_paul_inverse_kinematics(robot, result->steps.M_0_t, q_current);
    result->steps.wrist_centre = paul.steps.wrist_centre;
    result->steps.wrist_centre_in_n =
        RigidTransform::from_matrix(paul.steps.M_0_n).inverse().apply(paul.steps.wrist_centre);
    for (const PaulArmBranch& arm : paul.steps.arm) {
        ClosedFormArmBranch branch{arm.q_arm, arm.R_0_3, arm.R_3_6};
        branch.shoulder_singular = paul.on_base_axis;
        result->steps.arm.push_back(branch);
    }
    result->solutions = paul.solutions;
    result->branches = {"+r, wrist 1", "+r, wrist 2", "-r, wrist 1", "-r, wrist 2"};
    result->wrist_singular = paul.wrist_singular;
    result->shoulder_singular = paul.on_base_axis;
}

}  // namespace

bool keep_distinct_solution(const Robot& robot, const Eigen::VectorXd& q_raw,
                            const Eigen::Matrix4d& M_0_t_goal, bool singular,
                            const std::string& branch, ClosedFormIkResult* result) {
    Eigen::VectorXd q = q_raw;
    for (int i = 0; i < robot.dof(); ++i)
        if (robot.joints[i].dh.type == JointType::Revolute) q[i] = wrap_angle(q[i]);
    const IkSolution solution =
        make_ik_solution(robot, wrap_into_ranges(robot, q), M_0_t_goal, singular);
    if (!(solution.pose_error <= kClosedFormAcceptPoseError)) return false;
    for (const IkSolution& kept : result->solutions) {
        double gap = 0.0;
        for (int i = 0; i < robot.dof(); ++i) {
            const double d = kept.q[i] - solution.q[i];
            gap = std::max(
                gap, std::abs(robot.joints[i].dh.type == JointType::Revolute ? wrap_angle(d) : d));
        }
        if (gap <= 1e-9) return false;
    }
    result->solutions.push_back(solution);
    result->branches.push_back(branch);
    return true;
}

namespace {

// A modified-DH arm of the UR family, solved as the same robot in standard DH (the closed form
// is written for that): the joint values are the same in both tables, so the solutions are the
// standard table's q, each checked again on the robot as written; the goal goes to the standard
// table's frame 0 and the arm's frames 3 come back from the robot as written.
void solve_three_parallel_axes_in_standard_dh(const Robot& robot, const Eigen::VectorXd& q_current,
                                              ClosedFormIkResult* result) {
    const ConventionChange change = change_dh_convention(robot, DhConvention::Standard);
    ClosedFormIkResult in_standard;
    in_standard.family = result->family;
    in_standard.steps.M_0_t = change.M_old_0_new_0.inverse().to_matrix() * result->steps.M_0_t;
    in_standard.steps.M_0_n = in_standard.steps.M_0_t * change.robot.M_n_t.inverse().to_matrix();
    solve_three_parallel_axes(change.robot, in_standard.steps.M_0_t, q_current, &in_standard);
    for (std::size_t k = 0; k < in_standard.solutions.size(); ++k) {
        const IkSolution& solution = in_standard.solutions[k];
        keep_distinct_solution(robot, solution.q, result->steps.M_0_t, solution.singular,
                               in_standard.branches[k], result);
    }
    ClosedFormSteps& steps = result->steps;
    steps.wrist_centre = change.M_old_0_new_0.apply(in_standard.steps.wrist_centre);
    steps.wrist_centre_in_n = in_standard.steps.wrist_centre_in_n;  // frame n is the same
    const Eigen::Matrix3d R_0_6 = steps.M_0_n.topLeftCorner<3, 3>();
    for (ClosedFormArmBranch branch : in_standard.steps.arm) {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.dof());
        q.head<3>() = branch.q_arm;
        branch.R_0_3 = compute_forward_kinematics(robot, q).M_0[3].R;
        branch.R_3_6 = branch.R_0_3.transpose() * R_0_6;
        steps.arm.push_back(branch);
    }
    result->wrist_singular = in_standard.wrist_singular;
    result->shoulder_singular = in_standard.shoulder_singular;
    result->full_stretch = in_standard.full_stretch;
    result->failure = in_standard.failure;
    result->family.reason += " (solved in the same robot's standard DH table, the same q)";
}

}  // namespace

ClosedFormIkResult solve_closed_form_inverse_kinematics(const Robot& robot,
                                                        const Eigen::Matrix4d& M_0_t_goal,
                                                        const Eigen::VectorXd& q_current) {
    ClosedFormIkResult result;
    result.family = detect_ik_family(robot);
    if (result.family.family == IkFamily::None)
        throw InputError("no closed-form inverse kinematics for '" + robot.name +
                         "': " + result.family.reason);
    check_goal_pose(M_0_t_goal, "goal pose");
    if (q_current.size() != robot.dof())
        throw InputError("current configuration: expected " + std::to_string(robot.dof()) +
                         " values, got " + std::to_string(q_current.size()));
    result.steps.M_0_t = M_0_t_goal;
    result.steps.M_0_n = M_0_t_goal * robot.M_n_t.inverse().to_matrix();
    switch (result.family.family) {
        case IkFamily::CourseRobot:
            solve_course_robot(robot, q_current, &result);
            break;
        case IkFamily::SphericalWrist:
            solve_spherical_wrist(robot, q_current, &result);
            break;
        case IkFamily::ThreeParallelAxes:
            if (robot.convention == DhConvention::Standard)
                solve_three_parallel_axes(robot, M_0_t_goal, q_current, &result);
            else
                solve_three_parallel_axes_in_standard_dh(robot, q_current, &result);
            break;
        case IkFamily::Scara:
            solve_scara(robot, q_current, &result);
            break;
        case IkFamily::None:
            break;
    }
    return result;
}

}  // namespace robomech
