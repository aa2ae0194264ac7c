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
#include <cmath>
#include <iostream>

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
#include "math/euler_angles.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "model/dh.hpp"
#include "simbody/simbody_twin.hpp"
#include "velocity/inverse_velocity.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"
#include "velocity/singularities.hpp"
#include "velocity/tcp_motion.hpp"
#include "velocity/velocity.hpp"
#include "math/units.hpp"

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

void print_properties(const JacobianProperties& p, int n) {
    if (p.determinant) std::cout << fmt::format("det J = {:.6f}\n", *p.determinant);
    std::string sigma;
    for (Eigen::Index k = 0; k < p.singular_values.size(); ++k)
        sigma += fmt::format("{}{:.4f}", k ? ", " : "", p.singular_values[k]);
    std::cout << "singular values σ = " << sigma << '\n'
              << fmt::format("condition number σmax/σmin = {:.4g}\n", p.condition_number)
              << fmt::format("manipulability {} = {:.6f}\n", n >= 6 ? "√det(J Jᵀ)" : "√det(Jᵀ J)",
                             p.manipulability);
}

// Step 8 on the course robot: why det J = -d3 cos q5, and what happens at q5 = 90°.
nlohmann::json explain_course_singularities(const Robot& robot, const Eigen::VectorXd& q,
                                            const VelocityKinematics& now,
                                            const InverseKinematicsOptions& options) {
    const WristDecoupling w = compute_wrist_decoupling(now.screws);
    const double d3 = joint_d(robot.joints[2].dh, q[2]);
    print_paragraph(fmt::format(
        "The three wrist axes meet in the wrist centre W = {} m, so the Jacobian taken at W is "
        "[A B; C 0]: the wrist joints turn the hand about W without moving it. Moving the "
        "reference point from W to the TCP does not change the determinant, so det J = -det C · "
        "det B, two factors with a meaning of their own:",
        show(w.wrist_centre_0)));
    print_table(
        {"factor", "what it is", "value here", "for this robot"},
        {{"arm, det C", "velocities of W from joints 1, 2, 3", fmt::format("{:.6f}", w.arm_factor),
          fmt::format("d3 = q3 + 0.50 m = {:.6f} m", d3)},
         {"wrist, det B", "u4 · (u5 × u6), the wrist axes", fmt::format("{:.6f}", w.wrist_factor),
          fmt::format("sin θ5 = cos q5 = {:.6f}",
                      std::sin(joint_theta(robot.joints[4].dh, q[4])))}});
    std::cout << fmt::format("-det C · det B = {:.6f}, det J = {:.6f}: det J = -d3 · cos q5.\n\n",
                             -w.arm_factor * w.wrist_factor, *now.properties.determinant);
    print_paragraph(
        "Wrist singularity, q5 = ±90°: θ5 = q5 + 90° is 180° or 0°, the axis of joint 6 (Z5) lines "
        "up with the axis of joint 4 (Z3), and both pass through W. Joints 4 and 6 then turn the "
        "hand about the same line — turning one forward and the other back moves nothing — and no "
        "joint can turn the hand about the axis perpendicular to Z3 and Z4. It lies inside the "
        "range of q5, so the robot can reach it.\n\n"
        "Shoulder singularity, d3 = 0: with the radial arm pulled back to q3 = -0.50 m the wrist "
        "centre sits on the axis of joint 1, and turning the column no longer moves it. q3 "
        "ranges over [0, 0.9] m, so d3 ≥ 0.50 m and this one cannot be reached.\n\n"
        "No other: det J does not depend on q1, q2, q4 or q6 (the sweep above).");

    // The same twist asked for at q5 = 90°, everything else as now.
    Eigen::VectorXd q_singular = q;
    q_singular[4] = kPi / 2;
    const VelocityKinematics at = compute_all(robot, q_singular, Eigen::VectorXd::Zero(6));
    const Eigen::VectorXd twist = to_twist(now.tcp);
    const InverseSolution damped = compute_inverse_velocity(at.J, twist, options);
    std::cout << "\nAt q5 = 90° (" << format_joint_values(robot, q_singular) << "):\n"
              << fmt::format("det J = {:.3e} < tiny = {:g}: {}.\n", *at.properties.determinant,
                             options.tiny, damped.singular() ? "SINGULAR" : "not singular");
    print_paragraph(
        fmt::format("Asking for the same tool twist (ω, Ṗ) as above, {} gives finite "
                    "joint velocities:",
                    show_method(damped)));
    std::cout << "  " << format_joint_rates(robot, damped.x, JointRate::Velocity) << '\n';
    print_paragraph(fmt::format(
        "|J q̇ - (ω, Ṗ)| = {:.3e} is the part of the twist this J cannot give; |q̇| = {:.4f} stays "
        "below the damping's bound |v| / 2λ = {:.4f}.",
        damped.residual, damped.x.norm(),
        damped.damping > 0 ? twist.norm() / (2 * damped.damping) : 0.0));
    const Eigen::VectorXd null = at.properties.weakest_joint_motion;
    print_paragraph(
        fmt::format("The joint motion that moves nothing, (q̇1 ... q̇6) per unit (J times "
                    "it is σmin = {:.1e}):",
                    at.properties.singular_values.tail<1>()[0]));
    std::cout << "  " << show(null) << '\n';
    print_paragraph(
        "The tool twist (ω; Ṗ) no joint velocity can give, per unit (J is taken at the TCP, so the "
        "lost turn about Z3 × Z4 through W comes with a velocity of the TCP):");
    std::cout << "  " << show(at.properties.weakest_twist.head<3>()) << "; "
              << show(at.properties.weakest_twist.tail<3>()) << '\n';
    return {{"det_jacobian", *now.properties.determinant},
            {"arm_factor", w.arm_factor},
            {"wrist_factor", w.wrist_factor},
            {"wrist_centre", to_json_array(w.wrist_centre_0)},
            {"at_q5_90",
             {{"q", to_json_array(q_singular)},
              {"det_jacobian", *at.properties.determinant},
              {"method", to_string(damped.method)},
              {"damping", damped.damping},
              {"qd", to_json_array(damped.x)},
              {"residual", damped.residual},
              {"null_motion", to_json_array(null)}}},
            {"reachable", {{"wrist q5 = ±90°", true}, {"shoulder d3 = 0 (q3 = -0.5 m)", false}}}};
}

// Step 8: which joints det J depends on, for any robot.
void print_sweeps(const Robot& robot, const Eigen::VectorXd& q, bool square) {
    std::vector<std::vector<std::string>> rows;
    for (int joint = 1; joint <= robot.dof(); ++joint) {
        const JointLimits& limits = robot.joints[joint - 1].limits;
        std::vector<double> values;
        for (int k = 0; k <= 24; ++k)
            values.push_back(limits.q_min + k * (limits.q_max - limits.q_min) / 24.0);
        const std::vector<double> measures = compute_determinant_sweep(robot, q, joint, values);
        const auto [lo, hi] = std::minmax_element(measures.begin(), measures.end());
        const bool changes = *hi - *lo > 1e-9 * std::max(1.0, std::abs(*hi));
        const JointType type = robot.joints[joint - 1].dh.type;
        rows.push_back({fmt::format("q{}", joint),
                        fmt::format("[{:g}, {:g}]{}", to_course_units(type, limits.q_min),
                                    to_course_units(type, limits.q_max), course_unit(type)),
                        fmt::format("{:.4f}", *lo), fmt::format("{:.4f}", *hi),
                        changes ? "yes" : "no"});
    }
    print_table({"joint swept", "over", square ? "min det J" : "min manipulability",
                 square ? "max det J" : "max manipulability", "depends on it"},
                rows);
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
        const double gap = std::max(
            max_abs(now.velocities.W_0[i].omega - body.w_GB),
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
                   std::max(0.0, inverse.x.norm() - twist.norm() / (2 * inverse.damping)), 0.0);
    return checked;
}

int run(LessonCli& cli, const LessonStateTexts& texts, const Robot& robot) {
    const int n = robot.dof();
    const LessonState state = parse_lesson_state(robot, texts);
    const Eigen::VectorXd& q = state.q;
    const Eigen::VectorXd& qd = state.qd;
    const InverseKinematicsOptions& options = state.inverse;
    const bool course = is_course_robot(robot);

    Chapter chapter("Lesson 3 — Velocity: screw matrices, velocity matrices and the Jacobian",
                  fmt::format("Robot '{}' ({} joints, {} DH convention), from {}", robot.name, n,
                              to_string(robot.convention), robot.source));

    // Step 1: where the robot is and how fast its joints move.
    chapter.step("The state: joint values q and joint velocities q̇");
    std::cout << "q  = " << format_joint_values(robot, q) << '\n'
              << "q̇  = " << format_joint_rates(robot, qd, JointRate::Velocity) << '\n';
    if (!state.qd_given) std::cout << "(q̇ is the lesson's default; --qd gives your own.)\n";

    // Step 2: a joint's screw matrix in its own frame.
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

    // Step 3: every screw in the base frame.
    const VelocityKinematics now = compute_all(robot, q, qd);
    chapter.step(robot.convention == DhConvention::Standard
                      ? "Every screw in the base frame: L0i = M0,i-1 · L(i) · M(i-1,0)"
                      : "Every screw in the base frame: L0i = M0i · L(i) · M(i,0)");
    if (robot.convention == DhConvention::Standard)
        print_paragraph(
            "In the standard convention joint i turns about (or slides along) Z(i-1), "
            "the z axis of frame i-1; M(i-1,0) = M0,i-1⁻¹ is the course's M_rec.");
    else
        print_paragraph(
            "In the modified convention joint i turns about (or slides along) Z(i), "
            "the z axis of its own frame, so frame i carries L(i) into frame 0.");
    for (int i = 1; i <= n; ++i) {
        const ScrewAxis axis = to_screw_axis(now.screws.L_0[i]);
        std::cout << fmt::format("Joint {} ({}): axis direction {}", i, to_string(axis.type),
                                 show(axis.direction));
        if (axis.type == JointType::Revolute)
            std::cout << fmt::format(", through {} m", show(axis.point));
        std::cout << '\n';
        print_matrix(fmt::format("L0{}", i), now.screws.L_0[i]);
        std::cout << '\n';
    }

    // Step 4: the velocity matrices.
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

    // Step 5: the tool centre point.
    chapter.step("The tool centre point: P = M0t · (0, 0, 0, 1), Ṗ = W0t · P");
    print_paragraph(fmt::format(
        "The tool is rigid with link {}, so W0t = W0{}. Its angular velocity is read from W0t's "
        "upper-left block.",
        n, n));
    std::cout << "P (m)        = " << show(now.tcp.P_0) << '\n'
              << "Ṗ (m/s)      = " << show(now.tcp.P_dot_0) << '\n'
              << "ω (rad/s)    = " << show(now.tcp.omega_0) << '\n';

    // Step 6: the Jacobian.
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
        "(φ̇, θ̇, ψ̇) = E(φ, θ, ψ)⁻¹ ω with ω = E (φ̇, θ̇, ψ̇) (jacobian.hpp), rows 4-6 "
        "as in J.");
    const nlohmann::json analytic_json = print_analytic_jacobians(now, qd);

    // Step 7: inverse velocity.
    chapter.step("Inverse velocity: q̇ = J⁻¹ · (ω, Ṗ)");
    const Eigen::VectorXd twist = to_twist(now.tcp);
    const InverseSolution inverse = compute_inverse_velocity(now.J, twist, options);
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
    std::cout << "q̇ = " << format_joint_rates(robot, inverse.x, JointRate::Velocity) << '\n'
              << fmt::format("round trip: max |q̇ - q̇ given| = {:.3e}, |J q̇ - (ω, Ṗ)| = {:.3e}\n",
                             max_abs(inverse.x - qd), inverse.residual);
    if (n > 6)
        print_paragraph(
            "The robot is redundant: J⁺ gives the smallest joint velocities with the "
            "same twist, so they need not be the q̇ we started from.");

    // Step 8: the singular configurations.
    chapter.step("The singular configurations of the robot: where det J = 0");
    print_paragraph(
        fmt::format("Sweep one joint over its range with the others at q, and watch {}:",
                    n == 6 ? "det J" : "the manipulability (det J exists only for n = 6)"));
    print_sweeps(robot, q, n == 6);
    std::cout << '\n';
    nlohmann::json singular_json;
    if (course) {
        singular_json = explain_course_singularities(robot, q, now, options);
    } else {
        const WristDecoupling w = compute_wrist_decoupling(now.screws);
        if (w.spherical_wrist) {
            print_paragraph(fmt::format(
                "The last three axes meet at W = {} m (a spherical wrist): det J = -det C · det "
                "B = -({:.6f}) · ({:.6f}), the arm factor (joints 1-3 moving W) times the wrist "
                "factor (the wrist axes' triple product). Either being zero is a singularity.",
                show(w.wrist_centre_0), w.arm_factor, w.wrist_factor));
            singular_json = {{"arm_factor", w.arm_factor}, {"wrist_factor", w.wrist_factor}};
        } else {
            print_paragraph(
                "The joints whose sweep changes the measure are the ones a singularity "
                "of this robot depends on.");
        }
    }

    // Step 9: the course notes.
    nlohmann::json notes_json = nlohmann::json::array();
    if (course) {
        chapter.step("The course notes' Part 3 formulas at this state");
        notes_json = print_course_notes_part3_velocity(
            robot, {q, qd, Eigen::VectorXd::Zero(n), now.poses, now.screws, now.velocities, {}});
    }

    // Step 10: Simbody.
    chapter.step("Cross-check against the Simbody twin");
    print_paragraph(
        "The twin's body velocities V_GB = (ω, velocity of the body origin), its tool station "
        "velocity and its frame Jacobian come from Simbody's mobilizers, with no screw matrix.");
    const CheckedAgainstTwin checked = cross_check(robot, q, qd, now, inverse);
    const CrossCheckTable& checks = checked.checks;
    checks.print("");

    // The picture: the TCP's velocity as two arrows.
    nlohmann::json figures = nlohmann::json::array(), arrow_scales;
    if (cli.figures_enabled()) {
        const std::string picture = cli.output_folder() + "/tcp_velocity.png";
        const std::vector<double> scales = write_tcp_arrows_picture(
            robot, q,
            {{"v", "the TCP's linear velocity", now.tcp.P_dot_0, "m/s", {0.0, 0.6, 0.6}, "teal"},
             {"ω", "its angular velocity", now.tcp.omega_0, "rad/s", {0.75, 0.1, 0.65}, "magenta"}},
            "Lesson 3: the TCP's velocity, arrows from the TCP", picture);
        std::cout << fmt::format(
            "\nPicture: {} (the TCP's v drawn at {:g} m per m/s, ω at {:g} m per rad/s)\n",
            picture, scales[0], scales[1]);
        figures.push_back(picture);
        arrow_scales = {{"v_m_per_m_per_s", scales[0]}, {"omega_m_per_rad_per_s", scales[1]}};
    }

    nlohmann::json L_json = nlohmann::json::array(), W_json = nlohmann::json::array();
    for (int i = 1; i <= n; ++i) {
        L_json.push_back(to_json_rows(now.screws.L_0[i]));
        W_json.push_back(to_json_rows(now.velocities.W_0[i]));
    }
    nlohmann::json properties_json = {
        {"singular_values", to_json_array(now.properties.singular_values)},
        {"condition_number", std::isfinite(now.properties.condition_number)
                                 ? nlohmann::json(now.properties.condition_number)
                                 : nlohmann::json(nullptr)},
        {"manipulability", now.properties.manipulability}};
    cli.write_json(
        {{"lesson", "lesson03_velocity"},
         {"robot", robot.name},
         {"units", "SI: rad, m, s"},
         {"q", to_json_array(q)},
         {"qd", to_json_array(qd)},
         {"L0i", L_json},
         {"W0i", W_json},
         {"tcp_position", to_json_array(now.tcp.P_0)},
         {"tcp_velocity", to_json_array(now.tcp.P_dot_0)},
         {"tcp_angular_velocity", to_json_array(now.tcp.omega_0)},
         {"jacobian", to_json_rows(now.J)},
         {"det_jacobian", now.properties.determinant ? nlohmann::json(*now.properties.determinant)
                                                     : nlohmann::json(nullptr)},
         {"jacobian_properties", properties_json},
         {"analytic_jacobian", analytic_json},
         {"inverse_velocity",
          {{"method", to_string(inverse.method)},
           {"singular", inverse.singular()},
           {"measure", inverse.measure},
           {"tiny", options.tiny},
           {"damping", inverse.damping},
           {"qd", to_json_array(inverse.x)},
           {"residual", inverse.residual}}},
         {"singularities", singular_json},
         {"course_notes", notes_json},
         {"simbody_max_abs_diff", checked.simbody_max},
         {"figures", figures},
         {"arrow_scales", arrow_scales},
         {"cross_checks", checks.to_json()},
         {"all_passed", checks.all_passed()}});
    return checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli("lesson03_velocity",
                  "Lesson 3: screw matrices L0i, velocity matrices W0i, the TCP's velocity, the "
                  "Jacobian and its inverse, the singular configurations, cross-checked against "
                  "Simbody.");
    LessonStateTexts texts;
    add_lesson_state_options(cli, texts, /*with_accelerations=*/false);
    return cli.run(argc, argv, [&](const Robot& robot) {
        return run(cli, texts, robot);
    });
}
