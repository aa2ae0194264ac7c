// SPDX-License-Identifier: MIT
#include "kinematics/paul_inverse_kinematics.hpp"

#include <cmath>

#include "math/euler_angles.hpp"
#include "math/homogeneous.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"
#include "model/dh.hpp"

namespace robomech {
namespace {

constexpr double kStructureTolerance = 1e-12;

bool is_zero(Real value) { return abs(value) <= kStructureTolerance; }
bool is_unit(Real value) { return abs(abs(value) - 1.0) <= kStructureTolerance; }

Matrix3 rotation_of(const Matrix4& M) { return M.topLeftCorner<3, 3>(); }

}  // namespace

std::string describe_paul_family_mismatch(const Robot& robot) {
    if (robot.convention != DhConvention::Standard)
        return "the closed form is written for the standard DH convention";
    if (robot.dof() != 6)
        return "the family has 6 joints, this robot has " + std::to_string(robot.dof());
    const JointType expected[6] = {JointType::Revolute, JointType::Prismatic, JointType::Prismatic,
                                   JointType::Revolute, JointType::Revolute,  JointType::Revolute};
    for (int i = 0; i < 6; ++i)
        if (robot.joints[i].dh.type != expected[i])
            return "joint " + std::to_string(i + 1) + " is " + to_string(robot.joints[i].dh.type) +
                   "; the family is R-P-P-R-R-R";
    const auto& j = robot.joints;
    for (int i = 0; i < 6; ++i)
        if (!is_zero(j[i].dh.a)) return "a" + std::to_string(i + 1) + " is not 0";
    if (!is_zero(sin(j[0].dh.alpha()))) return "joint 2 is not parallel to joint 1 (α1 ≠ 0, 180°)";
    if (!is_unit(sin(j[1].dh.alpha())))
        return "joint 3 is not perpendicular to joint 2 (α2 ≠ ±90°)";
    if (!is_zero(j[3].dh.d) || !is_zero(j[4].dh.d))
        return "the wrist is not spherical (d4 or d5 ≠ 0)";
    if (!is_unit(sin(j[3].dh.alpha())) || !is_unit(sin(j[4].dh.alpha())))
        return "the wrist is not spherical (α4 or α5 ≠ ±90°)";
    return "";
}

PaulIkResult solve_paul_inverse_kinematics(const Robot& robot, const Matrix4& M_0_t_goal,
                                           const VectorX& q_current) {
    const std::string mismatch = describe_paul_family_mismatch(robot);
    if (!mismatch.empty())
        throw InputError("Paul's closed form does not apply to '" + robot.name + "': " + mismatch);
    check_goal_pose(M_0_t_goal, "goal pose");
    if (q_current.size() != 6) throw InputError("current configuration: expected 6 values");
    const auto& joints = robot.joints;
    const DhConvention standard = DhConvention::Standard;

    PaulIkResult result;
    PaulSteps& steps = result.steps;
    steps.M_0_t = M_0_t_goal;
    steps.M_0_n = M_0_t_goal * robot.M_n_t.inverse().to_matrix();

    // Step 1: the wrist centre, where joints 4, 5 and 6 meet (frame 5's origin; d6 sits on Z5).
    const Matrix3 R_0_6 = rotation_of(steps.M_0_n);
    const Vector3 z_5 = R_0_6 * rotation_of(make_Rx(-joints[5].dh.alpha())).col(2);
    steps.wrist_centre = steps.M_0_n.topRightCorner<3, 1>() - joints[5].dh.d * z_5;
    const Vector3& p_w = steps.wrist_centre;
    steps.radius = hypot(p_w.x(), p_w.y());
    steps.height = p_w.z();
    result.on_base_axis = steps.radius < kBaseAxisTolerance;

    // Step 2: q1, q2, q3. With the arm at q = 0 the carriage sits at height z_at_zero on Z0 and
    // joint 3 slides along the horizontal direction of azimuth azimuth_at_zero; joint 1 turns it.
    const RigidTransform M_0_2_at_zero = make_dh_transform(standard, joints[0].dh, 0.0) *
                                         make_dh_transform(standard, joints[1].dh, 0.0);
    const Real z_at_zero = M_0_2_at_zero.p.z();
    const Real lift_direction = joints[0].dh.cos_alpha();  // Z1 = ±Z0
    const Real azimuth_at_zero = atan2(M_0_2_at_zero.R(1, 2), M_0_2_at_zero.R(0, 2));
    const Real q2 = lift_direction * (steps.height - z_at_zero);
    const Real azimuth =
        result.on_base_axis ? q_current[0] + azimuth_at_zero : atan2(p_w.y(), p_w.x());

    // The wrist's twists: R36 = Rz(θ4) Ry(s·θ5) Rz(c·θ6) Rx(α4 + α5 + α6) (tests: derivation).
    const Real s = -joints[3].dh.sin_alpha();
    const Real c = cos(joints[3].dh.alpha() + joints[4].dh.alpha());
    const Matrix3 Rx_tail =
        rotation_of(make_Rx(joints[3].dh.alpha() + joints[4].dh.alpha() + joints[5].dh.alpha()));

    for (int branch = 0; branch < 2; ++branch) {
        PaulArmBranch& arm = steps.arm[branch];
        arm.radius_sign = branch == 0 ? 1.0 : -1.0;
        const Real q1 = azimuth + (branch == 0 ? 0.0 : kPi) - azimuth_at_zero;
        const Real q3 = arm.radius_sign * steps.radius - joints[2].dh.d;
        arm.q_arm = Vector3(q1, q2, q3);
        const RigidTransform M_0_3 = make_dh_transform(standard, joints[0].dh, q1) *
                                     make_dh_transform(standard, joints[1].dh, q2) *
                                     make_dh_transform(standard, joints[2].dh, q3);
        arm.R_0_3 = M_0_3.R;
        arm.R_3_6 = arm.R_0_3.transpose() * R_0_6;

        // Step 3: q4, q5, q6 from the ZYZ angles of R36 (two wrist branches).
        const Matrix3 Z = arm.R_3_6 * Rx_tail.transpose();
        const EulerAngles zyz = to_euler_angles(EulerConvention::ZYZ, Z, kWristSingularTolerance);
        result.wrist_singular = zyz.singular;
        Vector3 sets[2] = {zyz.branch_1, zyz.branch_2};
        if (zyz.singular) {
            // Only θ4 + θ6 (or θ4 - θ6) is defined: keep q4 where it is, give q6 the rest.
            const Real theta_4 = q_current[3] + joints[3].dh.theta;
            sets[0] = complete_euler_angles(EulerConvention::ZYZ, Z, theta_4);
            sets[1] = complete_euler_angles(EulerConvention::ZYZ, Z, theta_4 + kPi);
        }
        for (const Vector3& angles : sets) {
            VectorX q(6);
            q << q1, q2, q3, angles[0] - joints[3].dh.theta, s * angles[1] - joints[4].dh.theta,
                c * angles[2] - joints[5].dh.theta;
            result.solutions.push_back(
                make_ik_solution(robot, wrap_into_ranges(robot, q), M_0_t_goal, zyz.singular));
        }
    }
    return result;
}

}  // namespace robomech
