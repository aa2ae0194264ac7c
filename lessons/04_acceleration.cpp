// SPDX-License-Identifier: MIT
// Lesson 4 — Acceleration: the acceleration matrices H, two ways (course notes Part 3).
//
// What you learn: how the acceleration matrices H0i (M̈0i = H0i M0i, H = Ẇ + W²) build up joint by
// joint from the screw matrices,
//   H(i-1,i) = L0i q̈i + (L0i q̇i)²,   H0i = H0,i-1 + H(i-1,i) + 2 W0,i-1 W(i-1,i),
// and by the course's own route through the first and second derivatives of each DH matrix,
//   H0i = H0,i-1 + M0,i-1 · M̈(i-1,i) · M(i,0) + 2 W0,i-1 W(i-1,i);
// how the angular acceleration α = axial(H - W²) and the acceleration of a point P̈ = H P are read
// from them; how the TCP's acceleration is also J q̈ + J̇ q̇; and how the joint accelerations are
// recovered, q̈ = J⁻¹ ((ω̇, P̈) - J̇ q̇). Every acceleration is compared with Simbody's body
// accelerations for the same q̈ (calcBodyAccelerationFromUDot) and its tool station acceleration.
// The picture, output/lesson04_acceleration/tcp_acceleration.png, shows the robot at q with the
// TCP's acceleration P̈ (teal) and angular acceleration ω̇ = α (magenta) as arrows from the TCP,
// each drawn at a round scale (m per m/s², m per rad/s²) written in its legend and in the JSON.
//
// Run: lesson04_acceleration [--q V1 ... Vn] [--qd V1 ... Vn] [--qdd V1 ... Vn] [--tiny T]
//                            [--damping L] [--robot FILE] [--json FILE] [--output DIR]
//                            [--no-figures]
#include <fmt/format.h>

#include <algorithm>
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
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "model/dh.hpp"
#include "simbody/simbody_twin.hpp"
#include "symbolic/symbolic_velocity.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/damped_bound.hpp"
#include "velocity/dh_derivatives.hpp"
#include "velocity/inverse_velocity.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"
#include "velocity/tcp_motion.hpp"
#include "velocity/velocity.hpp"

namespace {

using namespace robomech;

// "(x, y, z)"; a -0.0000 of round-off is shown as 0.
std::string show(const Eigen::VectorXd& v, int precision = 4) {
    std::string text = "(";
    for (Eigen::Index k = 0; k < v.size(); ++k) {
        const double x = std::abs(v[k]) < 0.5 * std::pow(10.0, -precision) ? 0.0 : v[k];
        text += fmt::format("{}{:.{}f}", k ? ", " : "", x, precision);
    }
    return text + ")";
}

double max_abs(const Eigen::MatrixXd& A) { return A.cwiseAbs().maxCoeff(); }

// What a damped solution is checked against when nothing bounds it (λ = 0).
constexpr double kNoBound = std::numeric_limits<double>::infinity();

// Everything the steps show at one state: lesson 3's screws and velocities, the acceleration
// matrices (route 1), the TCP's motion and the Jacobian with its derivative.
struct AccelerationKinematics {
    ChainPoses poses;
    ChainScrews screws;
    ChainVelocities velocities;
    ChainAccelerations accelerations;
    TcpVelocity tcp_velocity;
    TcpAcceleration tcp;
    Eigen::MatrixXd J, J_dot;
    Eigen::VectorXd J_dot_qd, twist_rate;
};

AccelerationKinematics compute_all(const Robot& robot, const LessonState& state) {
    AccelerationKinematics k;
    k.poses = compute_forward_kinematics(robot, state.q);
    k.screws = compute_screws(robot, k.poses);
    k.velocities = compute_velocities(k.screws, state.qd);
    k.accelerations = compute_accelerations(k.screws, k.velocities, state.qdd);
    k.tcp_velocity = make_tcp_velocity(k.poses, k.velocities);
    k.tcp = make_tcp_acceleration(k.poses, k.accelerations);
    k.J = compute_tool_jacobian(k.poses, k.screws);
    k.J_dot = compute_tool_jacobian_derivative(k.poses, k.screws, k.velocities);
    k.J_dot_qd = k.J_dot * state.qd;
    k.twist_rate = to_twist_rate(k.tcp);
    return k;
}

// Step 1: the state.
void step_state(Chapter& chapter, const Robot& robot, const LessonState& state) {
    chapter.step("The state: q, q̇ and q̈");
    std::cout << wrap_text("q  = ", format_joint_values(robot, state.q), 5) << '\n'
              << wrap_text("q̇  = ", format_joint_rates(robot, state.qd, JointRate::Velocity), 5)
              << '\n'
              << wrap_text("q̈  = ", format_joint_rates(robot, state.qdd, JointRate::Acceleration),
                           5)
              << '\n';
    if (!state.qd_given || !state.qdd_given)
        std::cout << "(Defaults of the lesson where --qd / --qdd were not given.)\n";
}

// Step 2: what lesson 3 gave.
void step_from_lesson_3(Chapter& chapter, int n, const AccelerationKinematics& now) {
    chapter.step("From lesson 3: the screw matrices L0i and the velocity matrices W0i");
    print_paragraph(
        fmt::format("L0i = M0,i-1 · L(i) · M(i-1,0) and W0i = W0,i-1 + L0i q̇i, all in frame 0 "
                    "(lesson03_velocity prints every one). The hand's, for reference:"));
    print_matrix(fmt::format("W0{}", n), now.velocities.W_0[n]);
}

// Step 3: route 1, the acceleration matrices from the screws.
void step_acceleration_matrices(Chapter& chapter, int n, const AccelerationKinematics& now) {
    chapter.step(
        "Acceleration matrices from the screws: H0i = H0,i-1 + H(i-1,i) + 2 W0,i-1 W(i-1,i)");
    print_paragraph(
        "H(i-1,i) = L0i q̈i + (L0i q̇i)² is joint i's own acceleration of link i relative to link "
        "i-1 (the square is the centripetal part). Added in frame 0 it needs the Coriolis term "
        "2 W0,i-1 W(i-1,i): link i-1 is itself moving while joint i moves link i on it.");
    for (int i = 1; i <= n; ++i) {
        print_matrix(fmt::format("H0{}", i), now.accelerations.H_0[i]);
        std::cout << '\n';
    }
}

// The joint whose Coriolis term teaches most: on the course robot joint 3, the radial arm
// sliding on the turning column (2 ω × v, the textbook's Coriolis acceleration); elsewhere joint
// 2, the first one carried by a moving link. 0 when no joint is (one joint).
int choose_coriolis_joint(const Robot& robot) {
    if (is_course_robot(robot)) return 3;
    return robot.dof() >= 2 ? 2 : 0;
}

// Step 3, in symbols: W0,i-1, W(i-1,i) and 2 W0,i-1 W(i-1,i) for one joint; returns the forms'
// JSON, null when nothing is printed.
nlohmann::json print_symbolic_coriolis_term(const Robot& robot) {
    const int i = choose_coriolis_joint(robot);
    if (!prints_symbolic_forms(robot) || i == 0) return nullptr;
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const symbolic::SymbolicChainVelocities v = symbolic::compute_symbolic_velocities(robot, poses);
    SymbolicForms forms(poses.symbols);
    print_paragraph(fmt::format(
        "The Coriolis term of joint {0} in symbols ({1}, qdk = q̇k): W0{2} = Σ(k ≤ {2}) L0k q̇k "
        "and W({2},{0}) = L0{0} q̇{0}, with L0k = M0a · L(k) · M0a⁻¹ (a the frame of joint k's "
        "axis), and their product:",
        i, forms.describe_symbols(), i - 1));
    forms.print(fmt::format("W0{}", i - 1), v.W_0[i - 1]);
    forms.print(fmt::format("W{}{}", i - 1, i), v.W_im1_i_in_0[i]);
    const GiNaC::matrix coriolis = symbolic::compute_symbolic_coriolis_term(robot, poses, v, i);
    forms.print(fmt::format("2W0{0}W{0}{1}", i - 1, i), coriolis);
    if (is_course_robot(robot))
        print_paragraph(
            "Its last column is 2 ω × v: the arm's slide q̇3 along z2 = (C1, S1, 0), turned by "
            "the column's q̇1 about z0, accelerates the arm sideways by 2 q̇1 q̇3 (-S1, C1, 0), "
            "even when neither joint accelerates.");
    return forms.to_json();
}

// Route 2's matrices and how far they are from route 1's.
struct CourseRoute {
    DhDerivativeRoute route;
    double gap = 0.0;  // the largest difference of W0i and H0i between the routes
};

// Step 4: route 2, the course's, by the derivatives of each DH matrix.
CourseRoute step_course_route(Chapter& chapter, const Robot& robot, const LessonState& state,
                              const AccelerationKinematics& now) {
    chapter.step(
        "The course's route: H0i = H0,i-1 + M0,i-1 · M̈(i-1,i) · M(i,0) + 2 W0,i-1 W(i-1,i)");
    print_paragraph(
        "Differentiate each DH matrix by its joint value, entry by entry: Ṁ(i-1,i) = (∂M/∂q) q̇ and "
        "M̈(i-1,i) = (∂²M/∂q²) q̇² + (∂M/∂q) q̈. Carried into frame 0 on both sides — on the right "
        "by M(i,0) = M0i⁻¹, as the notes print it — they give W(i-1,i) = M0,i-1 Ṁ(i-1,i) M(i,0) "
        "and the same H0i as step 3, without any screw matrix.");
    CourseRoute course{
        compute_motion_by_dh_derivatives(robot, now.poses, state.q, state.qd, state.qdd), 0.0};
    const DhDerivativeRoute& route = course.route;
    // Two examples teach the pattern: the first revolute and the first prismatic joint.
    std::vector<int> examples;
    for (const JointType type : {JointType::Revolute, JointType::Prismatic})
        for (int i = 1; i <= robot.dof(); ++i)
            if (robot.joints[i - 1].dh.type == type) {
                examples.push_back(i);
                break;
            }
    std::sort(examples.begin(), examples.end());
    for (const int i : examples) {
        std::cout << fmt::format(
            "Joint {} ({}):\n", i,
            robot.joints[i - 1].dh.type == JointType::Revolute ? "revolute" : "prismatic");
        print_matrix(fmt::format("Ṁ{}{}", i - 1, i), route.M_dot_im1_i[i]);
        std::cout << '\n';
        print_matrix(fmt::format("M̈{}{}", i - 1, i), route.M_ddot_im1_i[i]);
        std::cout << '\n';
    }
    print_paragraph(
        "The other joints' matrices have the same form: a revolute joint's ∂M/∂q is the part of "
        "M across the joint's axis, turned a further 90° about it (in the standard convention, "
        "M's first two rows), so Ṁ = ∂M/∂q·q̇ and M̈ adds the second "
        "derivative's q̇² term; a prismatic joint's ∂M/∂q is the joint's axis alone, in the fourth "
        "column, so Ṁ holds q̇ times the axis and M̈ q̈ times it. The table carries every frame's "
        "routes against each other:");
    std::vector<std::vector<std::string>> route_rows;
    for (int i = 1; i <= robot.dof(); ++i) {
        const double gap_W =
            max_abs(route.velocities.W_0[i].to_matrix() - now.velocities.W_0[i].to_matrix());
        const double gap_H =
            max_abs(route.accelerations.H_0[i].to_matrix() - now.accelerations.H_0[i].to_matrix());
        course.gap = std::max({course.gap, gap_W, gap_H});
        route_rows.push_back(
            {std::to_string(i), fmt::format("{:.3e}", gap_W), fmt::format("{:.3e}", gap_H)});
    }
    print_table({"frame i", "max |W0i(route 2) - W0i|", "max |H0i(route 2) - H0i(route 1)|"},
                route_rows);
    return course;
}

// Step 5: what H says about each link.
void step_link_accelerations(Chapter& chapter, int n, const AccelerationKinematics& now) {
    chapter.step("Angular and linear accelerations: α = axial(H0i - W0i²), a(O_i) = H0i · O_i");
    print_paragraph(
        "H0i = [[α]× + [ω]×²  a; 0 0], so H - W² = Ẇ leaves [α]× in its upper-left block. Like "
        "W's, H's last column belongs to the point of link i at the origin of frame 0; the origin "
        "O_i of frame i accelerates with H0i · O_i.");
    std::vector<std::vector<std::string>> link_rows;
    for (int i = 1; i <= n; ++i)
        link_rows.push_back({std::to_string(i),
                             show(make_angular_acceleration(now.accelerations.H_0[i])),
                             show(now.accelerations.H_0[i].apply(now.poses.M_0[i].p))});
    print_table({"link", "α (rad/s², frame 0)", "acceleration of O_i (m/s², frame 0)"}, link_rows);
}

// Step 6: the TCP, from H and from the Jacobian.
void step_tool_centre_point(Chapter& chapter, const LessonState& state,
                            const AccelerationKinematics& now) {
    chapter.step("The tool centre point: P̈ = H0t · P, and (ω̇, P̈) = J q̈ + J̇ q̇");
    std::cout << "P (m)          = " << show(now.tcp_velocity.P_0) << '\n'
              << "P̈ (m/s²)       = " << show(now.tcp.P_ddot_0) << '\n'
              << "ω̇ (rad/s²)     = " << show(now.tcp.omega_dot_0) << "\n\n";
    print_paragraph(
        "The same from the Jacobian: J̇ has columns [axial(L̇0i); L̇0i P + L0i Ṗ] with L̇0i = W0,i-1 "
        "L0i - L0i W0,i-1 (the axis of joint i moves with link i-1), and J̇ q̇ is what the TCP "
        "accelerates by with q̈ = 0 — the centripetal and Coriolis parts.");
    print_matrix("J̇", now.J_dot);
    std::cout << "\nJ̇ q̇ = " << show(now.J_dot_qd) << '\n'
              << "J q̈ + J̇ q̇ = " << show(now.J * state.qdd + now.J_dot_qd) << " = (ω̇, P̈) above\n";
}

// Step 7: the joint accelerations back from the tool's.
InverseSolution step_inverse_acceleration(Chapter& chapter, const Robot& robot,
                                          const LessonState& state,
                                          const AccelerationKinematics& now) {
    const InverseKinematicsOptions& options = state.inverse;
    chapter.step("Inverse acceleration: q̈ = J⁻¹ · ((ω̇, P̈) - J̇ q̇)");
    const InverseSolution inverse =
        compute_inverse_acceleration(now.J, now.J_dot_qd, now.twist_rate, options);
    print_paragraph(fmt::format(
        "Given the tool's (ω̇, P̈) and the current q̇, remove the part J̇ q̇ that the motion gives "
        "by itself and invert J as in lesson 3: exactly while |det J| ≥ tiny = {:g}, damped "
        "least squares below (λ up to {:g}), the pseudo-inverse when n ≠ 6.",
        options.tiny, options.max_damping));
    std::cout << fmt::format("{} = {:.6g} → method: {}{}\n",
                             robot.dof() == 6 ? "|det J|" : "manipulability", inverse.measure,
                             to_string(inverse.method),
                             inverse.singular() ? fmt::format(" (λ = {:.3g}) — SINGULAR "
                                                              "configuration",
                                                              inverse.damping)
                                                : "")
              << wrap_text("q̈ = ", format_joint_rates(robot, inverse.x, JointRate::Acceleration), 4)
              << '\n'
              << fmt::format("round trip: max |q̈ - q̈ given| = {:.3e}, residual = {:.3e}\n",
                             max_abs(inverse.x - state.qdd), inverse.residual);
    if (inverse.singular())
        print_paragraph(
            "At a singularity J has a null space (lesson 3, step 8): the damped q̈ is "
            "the smallest that gives nearly the same (ω̇, P̈), not the q̈ given.");
    return inverse;
}

// Step 8 (the course robot only): the notes' Part 3 acceleration formulas at this state.
nlohmann::json step_course_notes(Chapter& chapter, const Robot& robot, const LessonState& state,
                                 const AccelerationKinematics& now) {
    if (!is_course_robot(robot)) return nlohmann::json::array();
    chapter.step("The course notes' Part 3 acceleration formulas at this state");
    return print_course_notes_part3_acceleration(
        robot,
        {state.q, state.qd, state.qdd, now.poses, now.screws, now.velocities, now.accelerations});
}

struct CheckedAgainstTwin {
    CrossCheckTable checks;
    double simbody_max = 0.0;  // the largest difference from Simbody alone
};

// Step 9: Simbody's body and tool accelerations, the two routes, and the identities.
CheckedAgainstTwin step_cross_check(Chapter& chapter, const Robot& robot, const LessonState& state,
                                    const AccelerationKinematics& now, double route_gap,
                                    const InverseSolution& inverse) {
    const int n = robot.dof();
    chapter.step("Cross-check against the Simbody twin");
    print_paragraph(
        "Simbody's calcBodyAccelerationFromUDot gives each body's spatial acceleration A_GB = (α, "
        "acceleration of the body origin) for the same q, q̇, q̈, from its mobilizers alone.");
    const TwinMotion motion = SimbodyTwin(robot).calc_motion(state.q, state.qd, state.qdd);
    CheckedAgainstTwin checked;
    CrossCheckTable& checks = checked.checks;
    for (int i = 1; i <= n; ++i) {
        const TwinBodyMotion& body = motion.bodies[i];
        const double gap =
            std::max(max_abs(make_angular_acceleration(now.accelerations.H_0[i]) - body.b_GB),
                     max_abs(now.accelerations.H_0[i].apply(now.poses.M_0[i].p) - body.a_GB));
        checked.simbody_max = std::max(checked.simbody_max, gap);
        checks.add(fmt::format("α, a(O{}) from H0{}", i, i),
                   fmt::format("Simbody A_GB of body {}", i), gap, kMotionTol);
    }
    const double tool_gap = std::max(max_abs(now.tcp.P_ddot_0 - motion.a_GT),
                                     max_abs(now.tcp.omega_dot_0 - motion.bodies[n].b_GB));
    checked.simbody_max = std::max(checked.simbody_max, tool_gap);
    checks.add("P̈ = H0t · P, ω̇", "Simbody tool station acceleration", tool_gap, kMotionTol);
    checks.add("H0i, route 2", "H0i, route 1 (and W0i)", route_gap, kMotionTol);
    checks.add("J q̈ + J̇ q̇", "(ω̇, P̈) from H0t",
               max_abs(now.J * state.qdd + now.J_dot_qd - now.twist_rate), kMotionTol);
    if (!inverse.singular())
        checks.add(n > 6   ? "J · q̈ from J⁺"
                   : n < 6 ? "q̈ from J⁺"
                           : "q̈ from J⁻¹",
                   n > 6 ? "(ω̇, P̈) - J̇ q̇" : "q̈ given",
                   n > 6 ? inverse.residual : max_abs(inverse.x - state.qdd), kInverseRoundTripTol);
    else
        checks.add("damped q̈ (singular)", "bound |rhs| / 2λ",
                   std::max(0.0, inverse.x.norm() -
                                     compute_damped_bound(inverse, now.twist_rate - now.J_dot_qd)
                                         .value_or(kNoBound)),
                   0.0);
    checks.print("");
    return checked;
}

// The picture: the TCP's acceleration as two arrows; its file and the arrows' scales.
struct DrawnPicture {
    nlohmann::json figures = nlohmann::json::array();
    nlohmann::json arrow_scales;
};

DrawnPicture draw_tcp_acceleration(LessonCli& cli, const Robot& robot, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                   const AccelerationKinematics& now) {
    DrawnPicture drawn;
    if (!cli.figures_enabled()) return drawn;
    const std::string picture = cli.output_folder() + "/tcp_acceleration.png";
    const std::vector<double> scales = write_tcp_arrows_picture(
        robot, q,
        {{"a", "the TCP's acceleration", now.tcp.P_ddot_0, "m/s²", {0.0, 0.6, 0.6}, "teal"},
         {"α",
          "its angular acceleration",
          now.tcp.omega_dot_0,
          "rad/s²",
          {0.75, 0.1, 0.65},
          "magenta"}},
        "Lesson 4: the TCP's acceleration, arrows from the TCP",
        {"with dq/dt = " + format_short_joint_rates(robot, qd, 1),
         "and d²q/dt² = " + format_short_joint_rates(robot, qdd, 2)},
        picture);
    print_paragraph(
        fmt::format("\nPicture: {} (the TCP's P̈ drawn at {:g} m per m/s², ω̇ at {:g} m per rad/s²)",
                    picture, scales[0], scales[1]));
    drawn.figures.push_back(picture);
    drawn.arrow_scales = {{"a_m_per_m_per_s2", scales[0]}, {"alpha_m_per_rad_per_s2", scales[1]}};
    return drawn;
}

// What the steps computed, for the lesson's JSON.
struct LessonResults {
    CourseRoute course_route;
    InverseSolution inverse;
    nlohmann::json course_notes;
    nlohmann::json symbolic;  // {"symbolic", "symbolic_latex"}, null when not printed
    CheckedAgainstTwin checked;
    DrawnPicture picture;
};

nlohmann::json make_lesson_json(const Robot& robot, const LessonState& state,
                                const AccelerationKinematics& now, const LessonResults& results) {
    const DhDerivativeRoute& route = results.course_route.route;
    nlohmann::json H_json = nlohmann::json::array(), H_route_json = nlohmann::json::array();
    nlohmann::json M_dot_json = nlohmann::json::array(), M_ddot_json = nlohmann::json::array();
    for (int i = 1; i <= robot.dof(); ++i) {
        H_json.push_back(to_json_rows(now.accelerations.H_0[i]));
        H_route_json.push_back(to_json_rows(route.accelerations.H_0[i]));
        M_dot_json.push_back(to_json_rows(route.M_dot_im1_i[i]));
        M_ddot_json.push_back(to_json_rows(route.M_ddot_im1_i[i]));
    }
    const InverseSolution& inverse = results.inverse;
    nlohmann::json lesson = {
        {"lesson", "lesson04_acceleration"},
        {"robot", robot.name},
        {"units", "SI: rad, m, s"},
        {"q", to_json_array(state.q)},
        {"qd", to_json_array(state.qd)},
        {"qdd", to_json_array(state.qdd)},
        {"H0i", H_json},
        {"H0i_course_route", H_route_json},
        {"M_dot_prev_i", M_dot_json},
        {"M_ddot_prev_i", M_ddot_json},
        {"routes_max_abs_diff", results.course_route.gap},
        {"tcp_acceleration", to_json_array(now.tcp.P_ddot_0)},
        {"tcp_angular_acceleration", to_json_array(now.tcp.omega_dot_0)},
        {"jdot_qd", to_json_array(now.J_dot_qd)},
        {"inverse_acceleration", make_inverse_solution_json(inverse, state.inverse.tiny, "qdd")},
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
    Chapter chapter("Lesson 4 — Acceleration: the acceleration matrices H, two ways",
                    fmt::format("Robot '{}' ({} joints, {} DH convention), from {}", robot.name, n,
                                to_string(robot.convention), robot.source));
    step_state(chapter, robot, state);
    const AccelerationKinematics now = compute_all(robot, state);
    step_from_lesson_3(chapter, n, now);
    step_acceleration_matrices(chapter, n, now);
    LessonResults results;
    results.symbolic = print_symbolic_coriolis_term(robot);
    results.course_route = step_course_route(chapter, robot, state, now);
    step_link_accelerations(chapter, n, now);
    step_tool_centre_point(chapter, state, now);
    results.inverse = step_inverse_acceleration(chapter, robot, state, now);
    results.course_notes = step_course_notes(chapter, robot, state, now);
    results.checked =
        step_cross_check(chapter, robot, state, now, results.course_route.gap, results.inverse);
    results.picture = draw_tcp_acceleration(cli, robot, state.q, state.qd, state.qdd, now);
    chapter.take_away(
        "Accelerations need one more matrix per link: H0i = Ẇ0i + W0i², so M̈0i = H0i M0i. "
        "Adding a joint adds its own acceleration L0i q̈i, its centripetal part L0i² q̇i², and "
        "the Coriolis term 2 W0,i-1 W(i-1,i), which is there because the joint's velocity is "
        "seen from a frame that already moves. q̈ = 0 does not mean the tool does not "
        "accelerate.");
    cli.write_json(make_lesson_json(robot, state, now, results));
    return results.checked.checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli("lesson04_acceleration",
                  "Lesson 4: acceleration matrices H0i by the screw matrices and by the course's "
                  "derivatives of M(i-1,i), the TCP's acceleration, J̇ q̇ and the inverse "
                  "acceleration, cross-checked against Simbody.");
    LessonStateTexts texts;
    add_lesson_state_options(cli, texts, /*with_accelerations=*/true);
    return cli.run(argc, argv, [&](const Robot& robot) { return run(cli, texts, robot); });
}
