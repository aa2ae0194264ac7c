// SPDX-License-Identifier: MIT
// Lesson 3 — Velocity: screw matrices L, velocity matrices W, the Jacobian and its inverse
// (course notes Part 3).
//
// What you learn: how each joint's screw matrix L(i) (a turn about, or a slide along, the z axis
// of its frame) is carried into the base frame, L0i = M0,i-1 · L(i) · M(i-1,0); how the velocity
// matrices add up joint by joint, W(i-1,i) = L0i q̇i and W0i = W0,i-1 + W(i-1,i); how a point of
// the hand moves, Ṗ = W0t · P; how the same L0i, read at the TCP, are the columns of the 6 x n
// Jacobian J with (ω, Ṗ) = J q̇; how q̇ = J⁻¹ (ω, Ṗ) inverts it, and where it cannot: the
// singular configurations of the robot, where det J = 0 and damped least squares takes over.
// Every velocity is then compared with Simbody's body velocities, tool station velocity and
// frame Jacobian.
// The picture, output/lesson03_velocity/tcp_velocity.png, shows the robot at q with the TCP's
// linear velocity Ṗ (teal) and angular velocity ω (magenta) as arrows from the TCP, each drawn
// at a round scale (m per m/s, m per rad/s) written in its legend and in the JSON.
//
// Run: lesson03_velocity [--q V1 ... Vn] [--qd V1 ... Vn] [--tiny T] [--damping L]
//                        [--robot FILE] [--json FILE] [--output DIR] [--no-figures]
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>

#include "io/course_units.hpp"
#include "io/joint_rates.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/cross_check.hpp"
#include "lesson/json_values.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/lesson_pictures.hpp"
#include "lesson/lesson_state.hpp"
#include "lesson/narration.hpp"
#include "lesson/symbolic_forms.hpp"
#include "math/euler_angles.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "model/dh.hpp"
#include "simbody/simbody_twin.hpp"
#include "symbolic/notes_text.hpp"
#include "symbolic/symbolic_jacobian.hpp"
#include "velocity/damped_bound.hpp"
#include "velocity/inverse_velocity.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"
#include "velocity/singularities.hpp"
#include "velocity/tcp_motion.hpp"
#include "velocity/velocity.hpp"

namespace {

using namespace robomech;

// A number with `precision` decimals; a -0.0000 of round-off is shown as 0.
std::string show_number(double x, int precision = 4) {
    return fmt::format("{:.{}f}", std::abs(x) < 0.5 * std::pow(10.0, -precision) ? 0.0 : x,
                       precision);
}

// "(x, y, z)".
std::string show(const Eigen::VectorXd& v, int precision = 4) {
    std::string text = "(";
    for (Eigen::Index k = 0; k < v.size(); ++k)
        text += (k ? ", " : "") + show_number(v[k], precision);
    return text + ")";
}

std::string show_method(const InverseSolution& s) {
    if (!s.singular()) return to_string(s.method);
    return fmt::format("{} (λ = {:.3g})", to_string(s.method), s.damping);
}

double max_abs(const Eigen::MatrixXd& A) { return A.cwiseAbs().maxCoeff(); }

// What a damped solution is checked against when nothing bounds it (λ = 0).
constexpr double kNoBound = std::numeric_limits<double>::infinity();

// The screws, velocities and Jacobian at one configuration: what steps 3-7 show.
struct VelocityKinematics {
    ChainPoses poses;
    ChainScrews screws;
    ChainVelocities velocities;
    TcpVelocity tcp;
    Eigen::MatrixXd J;
    JacobianProperties properties;
};

VelocityKinematics compute_all(const Robot& robot, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& qd) {
    VelocityKinematics k;
    k.poses = compute_forward_kinematics(robot, q);
    k.screws = compute_screws(robot, k.poses);
    k.velocities = compute_velocities(k.screws, qd);
    k.tcp = make_tcp_velocity(k.poses, k.velocities);
    k.J = compute_tool_jacobian(k.poses, k.screws);
    k.properties = compute_jacobian_properties(k.J);
    return k;
}

// A singular J: σmin is rounding next to σmax (the exact value is 0, its inverse does not exist).
bool is_singular(const JacobianProperties& p) {
    const double largest = p.singular_values.size() ? p.singular_values[0] : 0.0;
    return !(p.condition_number * kRoundingTol < 1.0) ||
           p.singular_values.tail<1>()[0] <= kRoundingTol * largest;
}

void print_properties(const JacobianProperties& p, int n) {
    const bool singular = is_singular(p);
    if (p.determinant)
        std::cout << (singular ? fmt::format("det J ≈ 0 ({:.1e}, rounding of an exact 0)\n",
                                             *p.determinant)
                               : fmt::format("det J = {:.6f}\n", *p.determinant));
    std::string sigma;
    for (Eigen::Index k = 0; k < p.singular_values.size(); ++k)
        sigma += fmt::format("{}{:.4f}", k ? ", " : "", p.singular_values[k]);
    std::cout << "singular values σ = " << sigma << '\n'
              << (singular
                      ? std::string("condition number σmax/σmin = ∞ (σmin ≈ 0: J is "
                                    "singular)\n")
                      : fmt::format("condition number σmax/σmin = {:.4g}\n", p.condition_number))
              << fmt::format("manipulability {} = {:.6f}\n", n >= 6 ? "√det(J Jᵀ)" : "√det(Jᵀ J)",
                             p.manipulability);
}

// "d3 = q3 + 0.50 m" or "θ5 = q5 + 90°": the variable of joint i's DH row, from its constant part.
std::string show_joint_variable(const Robot& robot, int i) {
    const DhRow& row = robot.joints[i - 1].dh;
    const bool prismatic = row.type == JointType::Prismatic;
    const double offset = prismatic ? row.d : to_degrees(row.theta);
    return fmt::format("{}{} = q{} {} {}", prismatic ? "d" : "θ", i, i, offset < 0 ? "-" : "+",
                       prismatic ? fmt::format("{:.2f} m", std::abs(offset))
                                 : fmt::format("{:g}°", std::abs(offset)));
}

// An angle in whole degrees when it is one up to round-off ("90", "0", never "-0").
std::string show_degrees(double radians) {
    return fmt::format("{:g}", std::round(to_degrees(radians) * 1e9) / 1e9 + 0.0);
}

// "±90°" for two values of opposite sign, "10° or -170°" otherwise.
std::string show_angle_pair(const std::array<double, 2>& values) {
    if (show_degrees(values[0]) == show_degrees(-values[1]))
        return "±" + show_degrees(std::abs(values[0])) + "°";
    return show_degrees(values[0]) + "° or " + show_degrees(values[1]) + "°";
}

// "q1, q2, q4 or q6": the joints whose sweep leaves the measure unchanged, the joints that make
// a singularity (`singular_joints[k]` for joint k + 1) left out: at one the sweep is flat too.
std::string list_joints_not_depended_on(const std::vector<DeterminantRange>& ranges,
                                        const std::vector<bool>& singular_joints) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < ranges.size(); ++k)
        if (!ranges[k].depends_on_joint && !singular_joints[k])
            names.push_back(fmt::format("q{}", k + 1));
    std::string text;
    for (std::size_t k = 0; k < names.size(); ++k)
        text += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
    return text;
}

// Step 8 on the course robot, first part: why det J = -d3 cos q5.
void print_determinant_factors(const Robot& robot, const Eigen::VectorXd& q,
                               const VelocityKinematics& now, const WristDecoupling& w) {
    print_paragraph(fmt::format(
        "The three wrist axes meet in the wrist centre W = {} m, so the Jacobian taken at W is "
        "[A B; C 0]: the wrist joints turn the hand about W without moving it. Moving the "
        "reference point from W to the TCP does not change the determinant, so det J = -det C · "
        "det B, two factors with a meaning of their own:",
        show(w.wrist_centre_0)));
    print_table(
        {"factor", "what it is", "value here", "for this robot"},
        {{"arm, det C", "velocities of W from joints 1, 2, 3", fmt::format("{:.6f}", w.arm_factor),
          fmt::format("{} = {:.6f} m", show_joint_variable(robot, 3),
                      joint_d(robot.joints[2].dh, q[2]))},
         {"wrist, det B", "u4 · (u5 × u6), the wrist axes", fmt::format("{:.6f}", w.wrist_factor),
          fmt::format("sin θ5 = cos q5 = {:.6f}",
                      std::sin(joint_theta(robot.joints[4].dh, q[4])))}});
    // A product of an exact zero prints as -0.000000 at six decimals: say 0 there.
    const auto show_determinant = [](double value) {
        return std::abs(value) < kRoundingTol ? std::string("0") : fmt::format("{:.6f}", value);
    };
    std::cout << fmt::format("-det C · det B = {}, det J = {}: det J = -d3 · cos q5.\n\n",
                             show_determinant(-w.arm_factor * w.wrist_factor),
                             show_determinant(*now.properties.determinant));
}

// Step 8 on the course robot, second part: the wrist and shoulder singularities, found on the
// robot (its DH rows and limits), and whether it can reach them.
void print_where_singular(const Robot& robot, const Eigen::VectorXd& q,
                          const WristSingularity& wrist, const ShoulderSingularity& shoulder,
                          const std::vector<DeterminantRange>& ranges) {
    const DhRow& row5 = robot.joints[4].dh;
    const JointLimits& limits3 = robot.joints[2].limits;
    const double q3 = shoulder.q_singular[2];
    const bool below = q3 < limits3.q_min;
    const std::string d3_bound =
        fmt::format("d3 {} {:.2f} m", below ? "≥" : "≤",
                    joint_d(robot.joints[2].dh, below ? limits3.q_min : limits3.q_max));
    std::vector<bool> singular_joints(robot.dof(), false);
    singular_joints[wrist.joint - 1] = true;
    for (int k = 0; k < robot.dof(); ++k)
        if (std::abs(shoulder.q_singular[k] - q[k]) > kPoseTol) singular_joints[k] = true;
    print_paragraph(fmt::format(
        "Wrist singularity, q5 = {}: {} is {}° or {}°, the axis of joint 6 (Z{}) lines "
        "up with the axis of joint 4 (Z{}), and both pass through W. Joints 4 and 6 then turn the "
        "hand about the same line — turning one forward and the other back moves nothing — and no "
        "joint can turn the hand about the axis perpendicular to Z{} and Z{}. {}\n\n"
        "Shoulder singularity, d3 = 0: with the radial arm pulled back to q3 = {:.2f} m the wrist "
        "centre sits on the axis of joint 1, and turning the column no longer moves it. q3 "
        "ranges over [{:g}, {:g}] m, {}.\n\n"
        "No other: det J does not depend on {} (the sweep above).",
        show_angle_pair(wrist.values), show_joint_variable(robot, 5),
        show_degrees(joint_theta(row5, wrist.values[0])),
        show_degrees(joint_theta(row5, wrist.values[1])), joint_axis_frame(robot.convention, 6),
        joint_axis_frame(robot.convention, 4), joint_axis_frame(robot.convention, 4),
        joint_axis_frame(robot.convention, 5),
        wrist.within_limits[0] || wrist.within_limits[1]
            ? "It lies inside the range of q5, so the robot can reach it."
            : "It lies outside the range of q5, so the robot cannot reach it.",
        q3, limits3.q_min, limits3.q_max,
        shoulder.within_limits ? "which holds it: the robot can reach this one"
                               : "so " + d3_bound + " and this one cannot be reached",
        list_joints_not_depended_on(ranges, singular_joints)));
}

// At the wrist singularity the axes of joints 4 and 6 are in line: the motion that moves nothing
// turns them equally and oppositely, and damped least squares (the smallest q̇) shares the turn
// about their common axis equally between them. Said only when the numbers show it.
void print_wrist_split(const Eigen::VectorXd& null, const Eigen::VectorXd& damped) {
    if (null.size() != 6) return;
    const double others =
        std::max({std::abs(null[0]), std::abs(null[1]), std::abs(null[2]), std::abs(null[4])});
    const bool only_4_and_6 = others <= kRoundingTol && std::abs(null[3]) > 0.5 &&
                              std::abs(std::abs(null[3]) - std::abs(null[5])) <= kRoundingTol;
    if (!only_4_and_6) return;
    const bool same_sense = null[3] * null[5] > 0.0;
    print_paragraph(fmt::format(
        "Only joints 4 and 6 move in it, equally, q̇4 = {}q̇6: their axes are in line, so the two "
        "turns cancel and only q4 {} q6 matters. That is why damped least squares, which looks "
        "for the smallest joint velocities, shares the turn about the common axis equally: "
        "q̇4 = {}q̇6 = {:.4f}°/s.",
        same_sense ? "" : "-", same_sense ? "-" : "+", same_sense ? "-" : "",
        damped[3] * kDegreesPerRadian));
}

// Step 8 on the course robot, last part: the lesson's tool twist asked for at the wrist
// singularity, everything else as now.
nlohmann::json print_damped_at_wrist_singularity(const Robot& robot,
                                                 const Eigen::VectorXd& q_singular,
                                                 const LessonState& state,
                                                 const VelocityKinematics& now) {
    const InverseKinematicsOptions& options = state.inverse;
    const VelocityKinematics at = compute_all(robot, q_singular, Eigen::VectorXd::Zero(6));
    const Eigen::VectorXd twist = to_twist(now.tcp);
    const InverseSolution damped = compute_inverse_velocity(at.J, twist, options);
    const bool lesson_state = (q_singular - state.q).cwiseAbs().maxCoeff() <= kRoundingTol;
    print_paragraph("\nAt q5 = " + show_degrees(q_singular[4]) + "° (" +
                    format_joint_values(robot, q_singular) + "):");
    std::cout << fmt::format("det J = {:.3e} < tiny = {:g}: {}.\n", *at.properties.determinant,
                             options.tiny, damped.singular() ? "SINGULAR" : "not singular");
    if (lesson_state) {
        print_paragraph(
            "This is the lesson's own state: step 7's damped joint velocities are the ones for "
            "the same tool twist here.");
    } else {
        print_paragraph(
            fmt::format("Asking for the same tool twist (ω, Ṗ) as above, {} gives finite "
                        "joint velocities:",
                        show_method(damped)));
        std::cout << wrap_text("  ", format_joint_rates(robot, damped.x, JointRate::Velocity), 2)
                  << '\n';
    }
    print_paragraph(fmt::format(
        "|J q̇ - (ω, Ṗ)| = {:.3e} is the part of the twist this J cannot give; |q̇| = {:.4f} stays "
        "below the damping's bound |v| / 2λ = {:.4f}.",
        damped.residual, damped.x.norm(), compute_damped_bound(damped, twist).value_or(0.0)));
    const Eigen::VectorXd null = at.properties.weakest_joint_motion;
    print_paragraph(
        fmt::format("The joint motion that moves nothing, (q̇1 ... q̇6) per unit (J times "
                    "it is σmin = {:.1e}):",
                    at.properties.singular_values.tail<1>()[0]));
    std::cout << "  " << show(null) << '\n';
    print_wrist_split(null, damped.x);
    print_paragraph(
        "The tool twist (ω; Ṗ) no joint velocity can give, per unit (J is taken at the TCP, so the "
        "lost turn about Z3 × Z4 through W comes with a velocity of the TCP):");
    std::cout << "  " << show(at.properties.weakest_twist.head<3>()) << "; "
              << show(at.properties.weakest_twist.tail<3>()) << '\n';
    return {{"q", to_json_array(q_singular)},     {"det_jacobian", *at.properties.determinant},
            {"method", to_string(damped.method)}, {"damping", damped.damping},
            {"qd", to_json_array(damped.x)},      {"residual", damped.residual},
            {"null_motion", to_json_array(null)}};
}

// Step 8 on the course robot: det J's two factors, where each vanishes, what happens there.
nlohmann::json explain_course_singularities(const Robot& robot, const LessonState& state,
                                            const VelocityKinematics& now,
                                            const std::vector<DeterminantRange>& ranges) {
    const WristDecoupling w = compute_wrist_decoupling(now.screws);
    const WristSingularity wrist = find_wrist_singularity(robot, state.q);
    const ShoulderSingularity shoulder = find_shoulder_singularity(robot, state.q);
    print_determinant_factors(robot, state.q, now, w);
    print_where_singular(robot, state.q, wrist, shoulder, ranges);
    const nlohmann::json at_singular =
        print_damped_at_wrist_singularity(robot, wrist.q_singular, state, now);
    return {{"det_jacobian", *now.properties.determinant},
            {"arm_factor", w.arm_factor},
            {"wrist_factor", w.wrist_factor},
            {"wrist_centre", to_json_array(w.wrist_centre_0)},
            {"at_q5_90", at_singular},
            {"reachable",
             {{"wrist q5 = " + show_angle_pair(wrist.values),
               wrist.within_limits[0] || wrist.within_limits[1]},
              {fmt::format("shoulder d3 = 0 (q3 = {:g} m)", shoulder.q_singular[2]),
               shoulder.within_limits}}}};
}

// Step 8 on another robot: the two factors when it has a spherical wrist.
nlohmann::json explain_spherical_wrist(const VelocityKinematics& now) {
    const WristDecoupling w = compute_wrist_decoupling(now.screws);
    if (!w.spherical_wrist) {
        print_paragraph(
            "The joints whose sweep changes the measure are the ones a singularity "
            "of this robot depends on.");
        return nullptr;
    }
    print_paragraph(fmt::format(
        "The last three axes meet at W = {} m (a spherical wrist): det J = -det C · det "
        "B = -({:.6f}) · ({:.6f}), the arm factor (joints 1-3 moving W) times the wrist "
        "factor (the wrist axes' triple product). Either being zero is a singularity.",
        show(w.wrist_centre_0), w.arm_factor, w.wrist_factor));
    return {{"arm_factor", w.arm_factor}, {"wrist_factor", w.wrist_factor}};
}

// Step 8: which joints det J depends on, for any robot.
std::vector<DeterminantRange> print_sweeps(const Robot& robot, const Eigen::VectorXd& q,
                                           bool square) {
    std::vector<DeterminantRange> ranges;
    std::vector<std::vector<std::string>> rows;
    for (int joint = 1; joint <= robot.dof(); ++joint) {
        const JointLimits& limits = robot.joints[joint - 1].limits;
        ranges.push_back(compute_determinant_range(robot, q, joint, 24));
        const JointType type = robot.joints[joint - 1].dh.type;
        rows.push_back({fmt::format("q{}", joint),
                        fmt::format("[{:g}, {:g}]{}", to_course_units(type, limits.q_min),
                                    to_course_units(type, limits.q_max), course_unit(type)),
                        fmt::format("{:.4f}", ranges.back().smallest),
                        fmt::format("{:.4f}", ranges.back().largest),
                        ranges.back().depends_on_joint ? "yes" : "no"});
    }
    print_table({"joint swept", "over", square ? "min det J" : "min manipulability",
                 square ? "max det J" : "max manipulability", "depends on it"},
                rows);
    return ranges;
}

// Step 6, the analytic Jacobians of the three Euler conventions and the angle rates they give.
nlohmann::json print_analytic_jacobians(const VelocityKinematics& now, const Eigen::VectorXd& qd) {
    nlohmann::json analytic_json;
    const Eigen::Matrix3d R_0_t = now.poses.M_0_t.R;
    for (const EulerConvention convention : kEulerConventions) {
        const AnalyticJacobian analytic = compute_analytic_jacobian(now.J, R_0_t, convention);
        const Eigen::Vector3d rates = analytic.J_A.topRows<3>() * qd;
        std::cout << fmt::format("\n{}: (φ, θ, ψ) = {}°, det E = {}{}\n", to_string(convention),
                                 show(analytic.angles * kDegreesPerRadian),
                                 show_number(analytic.E_determinant),
                                 analytic.singular ? " — SINGULAR: only φ ± ψ is defined" : "");
        print_matrix(fmt::format("J_A rows 1-3 ({})", to_string(convention)),
                     analytic.J_A.topRows<3>());
        std::cout << "(φ̇, θ̇, ψ̇) = " << show(rates * kDegreesPerRadian) << " °/s\n";
        analytic_json[to_string(convention)] = {{"angles", to_json_array(analytic.angles)},
                                                {"angle_rates", to_json_array(rates)},
                                                {"det_E", analytic.E_determinant},
                                                {"singular", analytic.singular},
                                                {"rows", to_json_rows(analytic.J_A.topRows<3>())}};
    }
    return analytic_json;
}

// Step 10: the Simbody twin's body velocities, tool station velocity and frame Jacobian, and the
// identities J q̇ = (ω, Ṗ) and the inverse round trip.
struct CheckedAgainstTwin {
    CrossCheckTable checks;
    double simbody_max = 0.0;  // the largest difference from Simbody alone
};

CheckedAgainstTwin cross_check(const Robot& robot, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& qd, const VelocityKinematics& now,
                               const InverseSolution& inverse) {
    const int n = robot.dof();
    const SimbodyTwin twin(robot);
    const TwinMotion motion = twin.calc_motion(q, qd, Eigen::VectorXd::Zero(n));
    CheckedAgainstTwin checked;
    CrossCheckTable& checks = checked.checks;
    double& simbody_max = checked.simbody_max;
    const auto add_simbody = [&](const std::string& quantity, const std::string& reference,
                                 double gap, double tolerance) {
        simbody_max = std::max(simbody_max, gap);
        checks.add(quantity, reference, gap, tolerance);
    };
    for (int i = 1; i <= n; ++i) {
        const TwinBodyMotion& body = motion.bodies[i];
        const double gap =
            std::max(max_abs(now.velocities.W_0[i].omega - body.w_GB),
                     max_abs(now.velocities.W_0[i].apply(now.poses.M_0[i].p) - body.v_GB));
        add_simbody(fmt::format("ω, v(O{}) from W0{}", i, i),
                    fmt::format("Simbody V_GB of body {}", i), gap, kMotionTol);
    }
    add_simbody("Ṗ = W0t · P", "Simbody tool station velocity",
                max_abs(now.tcp.P_dot_0 - motion.v_GT), kMotionTol);
    add_simbody("J", "Simbody calcFrameJacobian (tool)",
                max_abs(now.J - twin.calc_tool_jacobian(q)), kKinematicsTol);
    const Eigen::VectorXd twist = to_twist(now.tcp);
    checks.add("J · q̇", "(ω, Ṗ) from W0t", max_abs(now.J * qd - twist), kMotionTol);
    if (!inverse.singular())
        checks.add(n > 6   ? "J · J⁺(ω, Ṗ)"
                   : n < 6 ? "J⁺ · (ω, Ṗ)"
                           : "J⁻¹ · (ω, Ṗ)",
                   n > 6 ? "(ω, Ṗ)" : "q̇ given", n > 6 ? inverse.residual : max_abs(inverse.x - qd),
                   kInverseRoundTripTol);
    else
        checks.add("damped q̇ (singular)", "bound |v| / 2λ",
                   std::max(0.0, inverse.x.norm() -
                                     compute_damped_bound(inverse, twist).value_or(kNoBound)),
                   0.0);
    return checked;
}

// Step 1: where the robot is and how fast its joints move.
void step_state(Chapter& chapter, const Robot& robot, const LessonState& state) {
    chapter.step("The state: joint values q and joint velocities q̇");
    std::cout << wrap_text("q  = ", format_joint_values(robot, state.q), 5) << '\n'
              << wrap_text("q̇  = ", format_joint_rates(robot, state.qd, JointRate::Velocity), 5)
              << '\n';
    if (!state.qd_given) std::cout << "(q̇ is the lesson's default; --qd gives your own.)\n";
}

// Step 2: a joint's screw matrix in its own frame.
void step_screw_in_own_frame(Chapter& chapter) {
    chapter.step("The screw matrix of a joint in its own frame, L(i)");
    print_paragraph(
        "A joint moves its link relative to the previous one along a screw axis: a revolute "
        "joint turns it about the axis, a prismatic joint slides it along. With the axis on z "
        "of a frame, through the origin, the velocity matrix of the link is W = L q̇ with");
    print_matrix("L(revolute)", make_screw_matrix_in_own_frame(JointType::Revolute), 0);
    std::cout << '\n';
    print_matrix("L(prismatic)", make_screw_matrix_in_own_frame(JointType::Prismatic), 0);
    print_paragraph(
        "\nThe upper-left block is [z]×, the cross-product matrix of the axis z = (0, 0, 1) "
        "(angular velocity per unit q̇); the last column is the velocity of the point at the "
        "origin per unit q̇.");
}

// Step 3: every screw in the base frame.
void step_screws_in_base_frame(Chapter& chapter, const Robot& robot,
                               const VelocityKinematics& now) {
    const bool standard = robot.convention == DhConvention::Standard;
    chapter.step(standard ? "Every screw in the base frame: L0i = M0,i-1 · L(i) · M(i-1,0)"
                          : "Every screw in the base frame: L0i = M0i · L(i) · M(i,0)");
    if (standard)
        print_paragraph(
            "In the standard convention joint i turns about (or slides along) Z(i-1), "
            "the z axis of frame i-1; M(i-1,0) = M0,i-1⁻¹ is the course's M_rec.");
    else
        print_paragraph(
            "In the modified convention joint i turns about (or slides along) Z(i), "
            "the z axis of its own frame, so frame i carries L(i) into frame 0.");
    for (int i = 1; i <= robot.dof(); ++i) {
        const ScrewAxis axis = to_screw_axis(now.screws.L_0[i]);
        std::cout << fmt::format("Joint {} ({}): axis direction {}", i, to_string(axis.type),
                                 show(axis.direction));
        if (axis.type == JointType::Revolute)
            std::cout << fmt::format(",\n  through {} m", show(axis.point));
        std::cout << '\n';
        print_matrix(fmt::format("L0{}", i), now.screws.L_0[i]);
        std::cout << '\n';
    }
}

// Step 4: the velocity matrices add up along the chain.
void step_velocity_matrices(Chapter& chapter, int n, const VelocityKinematics& now) {
    chapter.step("Velocity matrices: W(i-1,i) = L0i · q̇i and W0i = W0,i-1 + W(i-1,i)");
    print_paragraph(
        "All in frame 0, so they simply add up along the chain. W0i = [[ω]×  v; 0 0]: ω is the "
        "angular velocity of link i and v the velocity of the point of link i passing through "
        "the origin of frame 0 — the origin O_i of frame i itself moves with W0i · O_i.");
    std::vector<std::vector<std::string>> link_rows;
    for (int i = 1; i <= n; ++i) {
        print_matrix(fmt::format("W0{}", i), now.velocities.W_0[i]);
        std::cout << '\n';
        link_rows.push_back({std::to_string(i), show(now.velocities.W_0[i].omega),
                             show(now.velocities.W_0[i].apply(now.poses.M_0[i].p))});
    }
    print_table({"link", "ω (rad/s, frame 0)", "velocity of O_i (m/s, frame 0)"}, link_rows);
}

// Step 5: the tool centre point.
void step_tool_centre_point(Chapter& chapter, int n, const VelocityKinematics& now) {
    chapter.step("The tool centre point: P = M0t · (0, 0, 0, 1), Ṗ = W0t · P");
    print_paragraph(fmt::format(
        "The tool is rigid with link {}, so W0t = W0{}. Its angular velocity is read from W0t's "
        "upper-left block.",
        n, n));
    std::cout << "P (m)        = " << show(now.tcp.P_0) << '\n'
              << "Ṗ (m/s)      = " << show(now.tcp.P_dot_0) << '\n'
              << "ω (rad/s)    = " << show(now.tcp.omega_0) << '\n';
}

// Step 6: the Jacobian, its properties and the analytic Jacobians; returns the latter's JSON.
nlohmann::json step_jacobian(Chapter& chapter, int n, const VelocityKinematics& now,
                             const Eigen::VectorXd& qd) {
    chapter.step("The Jacobian J: one column per joint, (ω, Ṗ) = J · q̇");
    print_paragraph(
        "Column i is L0i applied at the TCP: its angular part axial(L0i) (the joint axis for a "
        "revolute joint, zero for a prismatic one) over its linear part L0i · P. Rows 1-3 are "
        "angular, rows 4-6 linear: J is 6 x n.");
    print_matrix("J", now.J);
    const Eigen::VectorXd J_qd = now.J * qd;
    std::cout << "\nJ · q̇ = (" << show(J_qd.head<3>()) << "; " << show(J_qd.tail<3>())
              << "), the tool's (ω; Ṗ) of step 5.\n\n";
    print_properties(now.properties, n);
    print_paragraph(
        "\nThe units in J are mixed (rad and m), so its determinant and conditioning depend on "
        "the choice of metres and on the point the Jacobian is taken at: compare them for one "
        "robot, not across robots.");
    print_paragraph(
        "\nAnalytic Jacobians J_A: rows 1-3 the rates of the tool's Euler angles, "
        "(φ̇, θ̇, ψ̇) = E(φ, θ, ψ)⁻¹ ω with ω = E (φ̇, θ̇, ψ̇); rows 4-6 "
        "as in J.");
    return print_analytic_jacobians(now, qd);
}

// Whether det J is formed in symbols: a square J, printed forms, and a DH table whose twists and
// constant angles are multiples of 90° (exact forms: seconds; any other angle: far longer).
bool forms_symbolic_determinant(const Robot& robot) {
    if (robot.dof() != 6 || !prints_symbolic_forms(robot)) return false;
    const auto right_angle = [](double angle) {
        return std::abs(std::remainder(angle, kPi / 2)) <=
               kKinematicsTol;  // as symbolic folds them
    };
    return std::all_of(robot.joints.begin(), robot.joints.end(), [&](const Joint& joint) {
        return right_angle(joint.dh.alpha()) && right_angle(joint.dh.theta);
    });
}

// "(a, b, c)" of a 3-vector of a column, as the notes write it, wrapped after `label`.
std::string show_symbolic_vector(const GiNaC::matrix& J_0, int column, unsigned first_row,
                                 const symbolic::ChainSymbols& symbols, const std::string& label) {
    std::string text = "(";
    for (unsigned r = first_row; r < first_row + 3; ++r)
        text += (r == first_row ? "" : ", ") + symbolic::to_notes_text(J_0(r, column), symbols);
    return label + wrap_expression(text + ")", 96 - label.size(), 96, label.size() + 1);
}

// Column i of J named with its rule, its angular part over its linear part.
void print_symbolic_column(const Robot& robot, const GiNaC::matrix& J_0, int i,
                           const symbolic::ChainSymbols& symbols) {
    const int a = joint_axis_frame(robot.convention, i);
    const bool revolute = robot.joints[i - 1].dh.type == JointType::Revolute;
    std::cout << fmt::format("Column {} ({}): ", i, to_string(robot.joints[i - 1].dh.type))
              << (revolute ? fmt::format("[z{0}; z{0} × (P - O{0})]\n", a)
                           : fmt::format("[0; z{}]\n", a));
    if (revolute)
        std::cout << show_symbolic_vector(J_0, i - 1, 0, symbols, fmt::format("  ω: z{} = ", a))
                  << '\n';
    else
        std::cout << "  ω: 0\n";
    const std::string linear =
        revolute ? fmt::format("  v: z{0} × (P - O{0}) = ", a) : fmt::format("  v: z{} = ", a);
    std::cout << show_symbolic_vector(J_0, i - 1, 3, symbols, linear) << '\n';
}

// "q5 = ±90°" for a factor cos(q5), "w = 0" for a named length: where one factor of det J
// vanishes.
std::string describe_vanishing(const GiNaC::ex& factor, const symbolic::ChainSymbols& symbols) {
    for (std::size_t k = 0; k < symbols.q.size(); ++k) {
        const std::string q = fmt::format("q{}", k + 1);
        if (factor.is_equal(GiNaC::cos(symbols.q[k]))) return q + " = ±90°";
        if (factor.is_equal(GiNaC::sin(symbols.q[k]))) return q + " = 0° or 180°";
    }
    const std::string text = symbolic::to_notes_text(factor, symbols);
    if (symbols.definitions.count(factor))
        return fmt::format("{} = 0 ({} = {})", text, text,
                           symbolic::to_notes_text(symbols.definitions.at(factor), symbols));
    return text + " = 0";
}

// det J factored, and the singular configurations read off its factors.
void print_symbolic_determinant(const Robot& robot, const GiNaC::matrix& J_0,
                                const symbolic::ChainSymbols& symbols, SymbolicForms& forms) {
    const GiNaC::ex det = symbolic::compute_symbolic_jacobian_determinant(robot, J_0, symbols);
    std::cout << '\n';
    forms.print("det J", det);
    forms.keep("detJ", det);
    std::vector<std::string> zeros;
    const GiNaC::ex factors = GiNaC::is_a<GiNaC::mul>(det) ? det : GiNaC::ex(GiNaC::lst{det});
    for (const GiNaC::ex& factor : factors) {
        if (GiNaC::is_a<GiNaC::numeric>(factor)) continue;
        // A squared factor vanishes where its base does.
        const bool power = GiNaC::is_a<GiNaC::power>(factor);
        zeros.push_back(describe_vanishing(power ? factor.op(0) : factor, symbols));
    }
    std::sort(zeros.begin(), zeros.end());  // GiNaC's order of factors varies from run to run
    std::string list;
    for (std::size_t k = 0; k < zeros.size(); ++k)
        list += (k == 0 ? "" : k + 1 == zeros.size() ? " or " : ", ") + zeros[k];
    print_paragraph(fmt::format(
        "det J is a product: it vanishes where one factor does, so the robot is singular "
        "where {}, whatever the other joints (step 8 finds these on the robot).",
        list));
}

// Step 6, in symbols: J's columns as the notes build them and, where it is formed exactly,
// det J factored; returns the forms' JSON ("J0", "detJ").
nlohmann::json print_symbolic_jacobian(const Robot& robot) {
    if (!prints_symbolic_forms(robot)) return nullptr;
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const GiNaC::matrix J_0 = symbolic::compute_symbolic_jacobian(robot, poses);
    SymbolicForms forms(poses.symbols);
    print_paragraph(fmt::format(
        "\nThe same J in symbols ({}), column by column as the course builds it: z(a) and "
        "O(a) are the axis and origin of the frame a whose z axis is the joint's (the third and "
        "fourth columns of M0a), P the TCP.",
        forms.describe_symbols()));
    for (int i = 1; i <= robot.dof(); ++i) print_symbolic_column(robot, J_0, i, poses.symbols);
    forms.keep("J0", J_0);
    if (forms_symbolic_determinant(robot))
        print_symbolic_determinant(robot, J_0, poses.symbols, forms);
    return forms.to_json();
}

// Step 7: the joint velocities back from the tool twist.
InverseSolution step_inverse_velocity(Chapter& chapter, const Robot& robot,
                                      const LessonState& state, const VelocityKinematics& now) {
    const int n = robot.dof();
    const InverseKinematicsOptions& options = state.inverse;
    chapter.step("Inverse velocity: q̇ = J⁻¹ · (ω, Ṗ)");
    const InverseSolution inverse = compute_inverse_velocity(now.J, to_twist(now.tcp), options);
    print_paragraph(fmt::format(
        "Given the tool twist (ω, Ṗ) of step 5, which joint velocities give it? With |det J| ≥ "
        "tiny = {:g} (--tiny) we solve J q̇ = (ω, Ṗ) exactly; below it J⁻¹ is ill-defined and "
        "damped least squares q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ (ω, Ṗ) takes over, λ growing to {:g} "
        "(--damping) at det J = 0. With n ≠ 6 the pseudo-inverse J⁺ is used.",
        options.tiny, options.max_damping));
    std::cout << fmt::format("{} = {:.6g} → method: {}\n", n == 6 ? "|det J|" : "manipulability",
                             inverse.measure, show_method(inverse));
    if (inverse.singular())
        print_paragraph(
            "SINGULAR configuration: the joint velocities below are the damped ones. They cannot "
            "round-trip to the q̇ given: at a singularity J has a null space (step 8), and damped "
            "least squares returns the smallest joint velocities that give nearly the same twist.");
    std::cout << wrap_text("q̇ = ", format_joint_rates(robot, inverse.x, JointRate::Velocity), 4)
              << '\n'
              << fmt::format(
                     "round trip: max |q̇ - q̇ given| = {:.3e} (rad/s or m/s),\n"
                     "            |J q̇ - (ω, Ṗ)| = {:.3e} (rad/s and m/s)\n",
                     max_abs(inverse.x - state.qd), inverse.residual);
    if (n > 6)
        print_paragraph(
            "The robot is redundant: J⁺ gives the smallest joint velocities with the "
            "same twist, so they need not be the q̇ we started from.");
    return inverse;
}

// Step 8: the singular configurations; returns their JSON.
nlohmann::json step_singular_configurations(Chapter& chapter, const Robot& robot,
                                            const LessonState& state,
                                            const VelocityKinematics& now) {
    const int n = robot.dof();
    chapter.step("The singular configurations of the robot: where det J = 0");
    print_paragraph(
        fmt::format("Sweep one joint over its range with the others at q, and watch {}:",
                    n == 6 ? "det J" : "the manipulability (det J exists only for n = 6)"));
    const std::vector<DeterminantRange> ranges = print_sweeps(robot, state.q, n == 6);
    std::cout << '\n';
    if (is_course_robot(robot)) return explain_course_singularities(robot, state, now, ranges);
    return explain_spherical_wrist(now);
}

// Step 9 (the course robot only): the notes' Part 3 velocity formulas at this state.
nlohmann::json step_course_notes(Chapter& chapter, const Robot& robot, const LessonState& state,
                                 const VelocityKinematics& now) {
    if (!is_course_robot(robot)) return nlohmann::json::array();
    chapter.step("The course notes' Part 3 formulas at this state");
    return print_course_notes_part3_velocity(robot, {state.q,
                                                     state.qd,
                                                     Eigen::VectorXd::Zero(robot.dof()),
                                                     now.poses,
                                                     now.screws,
                                                     now.velocities,
                                                     {}});
}

// Step 10: Simbody.
CheckedAgainstTwin step_cross_check(Chapter& chapter, const Robot& robot, const LessonState& state,
                                    const VelocityKinematics& now, const InverseSolution& inverse) {
    chapter.step("Cross-check against the Simbody twin");
    print_paragraph(
        "The twin's body velocities V_GB = (ω, velocity of the body origin), its tool station "
        "velocity and its frame Jacobian come from Simbody's mobilizers, with no screw matrix.");
    const CheckedAgainstTwin checked = cross_check(robot, state.q, state.qd, now, inverse);
    checked.checks.print("");
    return checked;
}

// The picture: the TCP's velocity as two arrows; its file and the arrows' scales for the JSON.
struct DrawnPicture {
    nlohmann::json figures = nlohmann::json::array();
    nlohmann::json arrow_scales;
};

DrawnPicture draw_tcp_velocity(LessonCli& cli, const Robot& robot, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& qd, const VelocityKinematics& now) {
    DrawnPicture drawn;
    if (!cli.figures_enabled()) return drawn;
    const std::string picture = cli.output_folder() + "/tcp_velocity.png";
    const std::vector<double> scales = write_tcp_arrows_picture(
        robot, q,
        {{"v", "the TCP's linear velocity", now.tcp.P_dot_0, "m/s", {0.0, 0.6, 0.6}, "teal"},
         {"ω", "its angular velocity", now.tcp.omega_0, "rad/s", {0.75, 0.1, 0.65}, "magenta"}},
        "Lesson 3: the TCP's velocity, arrows from the TCP",
        {"with dq/dt = " + format_short_joint_rates(robot, qd, 1)}, picture);
    print_paragraph(
        fmt::format("\nPicture: {} (the TCP's v drawn at {:g} m per m/s, ω at {:g} m per rad/s)",
                    picture, scales[0], scales[1]));
    drawn.figures.push_back(picture);
    drawn.arrow_scales = {{"v_m_per_m_per_s", scales[0]}, {"omega_m_per_rad_per_s", scales[1]}};
    return drawn;
}

// What the steps computed, for the lesson's JSON.
struct LessonResults {
    nlohmann::json analytic, singularities, course_notes;
    nlohmann::json symbolic;  // {"symbolic", "symbolic_latex"}, null when not printed
    InverseSolution inverse;
    CheckedAgainstTwin checked;
    DrawnPicture picture;
};

nlohmann::json make_lesson_json(const Robot& robot, const LessonState& state,
                                const VelocityKinematics& now, const LessonResults& results) {
    nlohmann::json L_json = nlohmann::json::array(), W_json = nlohmann::json::array();
    for (int i = 1; i <= robot.dof(); ++i) {
        L_json.push_back(to_json_rows(now.screws.L_0[i]));
        W_json.push_back(to_json_rows(now.velocities.W_0[i]));
    }
    const nlohmann::json properties_json = {
        {"singular_values", to_json_array(now.properties.singular_values)},
        {"condition_number", std::isfinite(now.properties.condition_number)
                                 ? nlohmann::json(now.properties.condition_number)
                                 : nlohmann::json(nullptr)},
        {"manipulability", now.properties.manipulability}};
    const InverseSolution& inverse = results.inverse;
    nlohmann::json lesson = {
        {"lesson", "lesson03_velocity"},
        {"robot", robot.name},
        {"units", "SI: rad, m, s"},
        {"q", to_json_array(state.q)},
        {"qd", to_json_array(state.qd)},
        {"L0i", L_json},
        {"W0i", W_json},
        {"tcp_position", to_json_array(now.tcp.P_0)},
        {"tcp_velocity", to_json_array(now.tcp.P_dot_0)},
        {"tcp_angular_velocity", to_json_array(now.tcp.omega_0)},
        {"jacobian", to_json_rows(now.J)},
        {"det_jacobian", now.properties.determinant ? nlohmann::json(*now.properties.determinant)
                                                    : nlohmann::json(nullptr)},
        {"jacobian_properties", properties_json},
        {"analytic_jacobian", results.analytic},
        {"inverse_velocity", make_inverse_solution_json(inverse, state.inverse.tiny, "qd")},
        {"singularities", results.singularities},
        {"course_notes", results.course_notes},
        {"simbody_max_abs_diff", results.checked.simbody_max},
        {"figures", results.picture.figures},
        {"arrow_scales", results.picture.arrow_scales},
        {"cross_checks", results.checked.checks.to_json()},
        {"all_passed", results.checked.checks.all_passed()}};
    if (results.symbolic.is_object()) lesson.update(results.symbolic);
    return lesson;
}

// The chapter's outline: one call per printed step.
int run(LessonCli& cli, const LessonStateTexts& texts, const Robot& robot) {
    const int n = robot.dof();
    const LessonState state = parse_lesson_state(robot, texts);
    Chapter chapter("Lesson 3 — Velocity: screw matrices, velocity matrices and the Jacobian",
                    fmt::format("Robot '{}' ({} joints, {} DH convention), from {}", robot.name, n,
                                to_string(robot.convention), robot.source));
    step_state(chapter, robot, state);
    step_screw_in_own_frame(chapter);
    const VelocityKinematics now = compute_all(robot, state.q, state.qd);
    step_screws_in_base_frame(chapter, robot, now);
    step_velocity_matrices(chapter, n, now);
    step_tool_centre_point(chapter, n, now);
    LessonResults results;
    results.analytic = step_jacobian(chapter, n, now, state.qd);
    results.symbolic = print_symbolic_jacobian(robot);
    results.inverse = step_inverse_velocity(chapter, robot, state, now);
    results.singularities = step_singular_configurations(chapter, robot, state, now);
    results.course_notes = step_course_notes(chapter, robot, state, now);
    results.checked = step_cross_check(chapter, robot, state, now, results.inverse);
    results.picture = draw_tcp_velocity(cli, robot, state.q, state.qd, now);
    chapter.take_away(
        "Velocities add along the chain as matrices: W0i = W0,i-1 + L0i q̇i, one screw L0i per "
        "joint, and Ṁ0i = W0i M0i. The Jacobian's columns are those screws read at the tool, so "
        "it is linear in q̇ and depends on q alone. Where det J = 0 the tool loses a direction "
        "of motion and the inverse velocity needs damping; for a spherical wrist that happens "
        "when the axes of joints 4 and 6 line up, whatever the arm does.");
    cli.write_json(make_lesson_json(robot, state, now, results));
    return results.checked.checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli("lesson03_velocity",
                  "Lesson 3: screw matrices L0i, velocity matrices W0i, the TCP's velocity, the "
                  "Jacobian and its inverse, the singular configurations, cross-checked against "
                  "Simbody.");
    LessonStateTexts texts;
    add_lesson_state_options(cli, texts, /*with_accelerations=*/false);
    return cli.run(argc, argv, [&](const Robot& robot) { return run(cli, texts, robot); });
}
