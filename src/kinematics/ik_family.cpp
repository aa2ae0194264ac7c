// SPDX-License-Identifier: MIT
#include "kinematics/ik_family.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <optional>

#include "kinematics/arm_position_inverse_kinematics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "model/dh_convention_change.hpp"

namespace robomech {
namespace {

bool are_parallel(const JointAxis& a, const JointAxis& b) {
    return a.direction.cross(b.direction).norm() <= kAxisParallelTolerance;
}

// The size the meeting tolerance is relative to: the longest DH constant, at least 1 m.
double robot_size(const Robot& robot) {
    double size = 1.0;
    for (const Joint& joint : robot.joints)
        size = std::max({size, std::abs(joint.dh.a), std::abs(joint.dh.d)});
    return size;
}

// The point where two non-parallel axes meet, if they do.
std::optional<Eigen::Vector3d> meeting_point(const JointAxis& a, const JointAxis& b,
                                             double tolerance) {
    const Eigen::Vector3d n = a.direction.cross(b.direction);
    if (n.norm() <= kAxisParallelTolerance) return std::nullopt;
    const Eigen::Vector3d gap = b.point - a.point;
    if (std::abs(gap.dot(n.normalized())) > tolerance) return std::nullopt;
    // a.point + s a.direction = b.point + u b.direction, solved in the plane of the two.
    const double s = gap.cross(b.direction).dot(n) / n.squaredNorm();
    return a.point + s * a.direction;
}

double distance_to_axis(const JointAxis& axis, const Eigen::Vector3d& x) {
    return (x - axis.point).cross(axis.direction).norm();
}

Eigen::VectorXd generic_configuration(const Robot& robot, double seed) {
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i)
        q[i] = (robot.joints[i].dh.type == JointType::Revolute ? 1.0 : 0.1) *
               std::sin(seed * (i + 1) + 0.4);
    return q;
}

std::string joint_types(const Robot& robot) {
    std::string types;
    for (const Joint& joint : robot.joints)
        types += (types.empty() ? "" : "-") +
                 std::string(joint.dh.type == JointType::Revolute ? "R" : "P");
    return types;
}

// Whether joints 1-3 move a point of link 3 in three independent directions (at one of two
// unremarkable configurations); a degenerate arm has no isolated solutions to list.
bool arm_moves_point_freely(const Robot& robot, const Eigen::Vector3d& point_in_3) {
    for (const double seed : {0.73, 1.91}) {
        const Eigen::VectorXd q = generic_configuration(robot, seed);
        Eigen::Matrix3d J;
        for (int i = 0; i < 3; ++i) {
            Eigen::Vector3d dq = q.head<3>();
            const double h = 1e-6;
            dq[i] += h;
            Eigen::Vector3d dq_minus = q.head<3>();
            dq_minus[i] -= h;
            J.col(i) = (place_arm_point(robot, point_in_3, dq) -
                        place_arm_point(robot, point_in_3, dq_minus)) /
                       (2 * h);
        }
        const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(J).singularValues();
        if (s[2] > 1e-6 * std::max(s[0], 1e-300)) return true;
    }
    return false;
}

// Empty when joints 4-6 form a spherical wrist and joints 1-3 can place its centre.
std::string describe_spherical_wrist_mismatch(const Robot& robot) {
    if (robot.dof() != 6) return "it has " + std::to_string(robot.dof()) + " joints, not 6";
    for (int i = 3; i < 6; ++i)
        if (robot.joints[i].dh.type != JointType::Revolute)
            return "joint " + std::to_string(i + 1) + " is prismatic";
    const std::vector<JointAxis> axes = compute_joint_axes(robot, Eigen::VectorXd::Zero(6));
    const double tolerance = kAxisMeetingTolerance * robot_size(robot);
    const std::optional<Eigen::Vector3d> centre = meeting_point(axes[3], axes[4], tolerance);
    if (!centre) return "the axes of joints 4 and 5 do not meet";
    if (distance_to_axis(axes[5], *centre) > tolerance)
        return "the axis of joint 6 does not pass where joints 4 and 5 meet";
    if (are_parallel(axes[4], axes[5])) return "the axes of joints 5 and 6 are parallel";
    if (!arm_moves_point_freely(robot, locate_wrist_centre(robot).in_3))
        return "joints 1-3 cannot move the wrist centre in three independent directions";
    return "";
}

// Empty when the robot is a 6R arm with axes 2, 3, 4 parallel (in either convention), with
// what the UR solution needs: axis 1 across them, a2, a3 ≠ 0, axes 5 and 6 meeting and neither
// parallel to its neighbour.
std::string describe_three_parallel_mismatch(const Robot& robot) {
    if (robot.dof() != 6 || joint_types(robot) != "R-R-R-R-R-R")
        return "it is not a 6R arm (" + joint_types(robot) + ")";
    const std::vector<JointAxis> axes = compute_joint_axes(robot, Eigen::VectorXd::Zero(6));
    if (!are_parallel(axes[1], axes[2]) || !are_parallel(axes[2], axes[3]))
        return "joints 2-4 are not parallel";
    // The closed form is written for standard DH; a modified table is the same robot in it.
    if (robot.convention != DhConvention::Standard)
        return describe_three_parallel_mismatch(
            change_dh_convention(robot, DhConvention::Standard).robot);
    if (are_parallel(axes[0], axes[1])) return "joint 1 is parallel to joints 2-4";
    if (are_parallel(axes[3], axes[4])) return "joint 5 is parallel to joints 2-4";
    if (are_parallel(axes[4], axes[5])) return "joints 5 and 6 are parallel";
    if (!meeting_point(axes[4], axes[5], kAxisMeetingTolerance * robot_size(robot)))
        return "the axes of joints 5 and 6 do not meet (a5 ≠ 0)";
    if (robot.joints[1].dh.a == 0.0 || robot.joints[2].dh.a == 0.0)
        return "a2 or a3 is 0: the parallel joints do not form a two-link planar arm";
    return "";
}

// Empty when the robot is R-R-P or R-R-P-R with every axis parallel.
std::string describe_scara_mismatch(const Robot& robot) {
    const std::string types = joint_types(robot);
    if (types != "R-R-P" && types != "R-R-P-R")
        return "its joints are " + types + ", not R-R-P or R-R-P-R";
    const std::vector<JointAxis> axes =
        compute_joint_axes(robot, Eigen::VectorXd::Zero(robot.dof()));
    for (int i = 1; i < robot.dof(); ++i)
        if (!are_parallel(axes[0], axes[i]))
            return "joint " + std::to_string(i + 1) + " is not parallel to joint 1";
    if (distance_to_axis(axes[0], axes[1].point) <= kAxisMeetingTolerance * robot_size(robot))
        return "joints 1 and 2 turn about the same line";
    return "";
}

}  // namespace

std::vector<JointAxis> compute_joint_axes(const Robot& robot, const Eigen::VectorXd& q) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    std::vector<JointAxis> axes;
    for (int i = 0; i < robot.dof(); ++i) {
        const RigidTransform before =
            poses.M_0[i] * split_dh_row(robot.convention, robot.joints[i].dh).pre;
        axes.push_back({before.p, before.R.col(2)});
    }
    return axes;
}

WristCentreInFrames locate_wrist_centre(const Robot& robot) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.dof());
    const std::vector<JointAxis> axes = compute_joint_axes(robot, zero);
    const Eigen::Vector3d centre = meeting_point(axes[3], axes[4], 1e300).value_or(axes[3].point);
    const ChainPoses poses = compute_forward_kinematics(robot, zero);
    return {poses.M_0[3].inverse().apply(centre), poses.M_0[6].inverse().apply(centre)};
}

IkFamilyMatch detect_ik_family(const Robot& robot) {
    const std::string paul = describe_paul_family_mismatch(robot);
    if (paul.empty())
        return {IkFamily::CourseRobot, "closed form (Paul)",
                "the course robot's family: R-P-P arm and spherical wrist (Paul's method)"};
    const std::string spherical = describe_spherical_wrist_mismatch(robot);
    if (spherical.empty())
        return {
            IkFamily::SphericalWrist, "closed form: spherical wrist",
            "joints 4-6 intersect at one point: spherical wrist (" + joint_types(robot) + " arm)"};
    const std::string parallel = describe_three_parallel_mismatch(robot);
    if (parallel.empty())
        return {IkFamily::ThreeParallelAxes, "closed form: three parallel axes",
                "joints 2-4 parallel, joints 5 and 6 meeting: the UR family"};
    const std::string scara = describe_scara_mismatch(robot);
    if (scara.empty())
        return {IkFamily::Scara, "closed form: SCARA",
                joint_types(robot) + " with every axis parallel: a SCARA"};
    return {IkFamily::None, "numerical (damped least squares)",
            "no closed-form family: not a spherical wrist (" + spherical +
                "); not three parallel axes (" + parallel + "); not a SCARA (" + scara + ")"};
}

}  // namespace robomech
