// SPDX-License-Identifier: MIT
// Lesson 7 — Forward dynamics: M(q) q̈ = F + φ integrated in time (course notes Part 5).
//
// What you learn: the course's example run. The actions that lesson 6 computed for the worked
// example's motion are fed, open loop, to the robot's equation of motion, which an ODE solver
// integrates from Qin; if the matrix method is right, the robot follows the planned motion. You
// see M and F at the start, how closely each joint tracks the plan, how well a free motion keeps
// its energy, and the same run integrated by Simbody's own integrator on the twin.
// The figures plot the planned against the integrated motion and the tracking error; the
// animation (output/lesson07_forward_dynamics/animation.mp4 and .gif, its PNG frames in frames/)
// shows the robot moving along the integrated motion, read at --fps frames per second (default
// 25, not all of the integrator's samples), 640x480 pixels by default (--frame-size).
//
// Run: lesson07_forward_dynamics [--solver dopri5|rkck54|rkf78|abm|rk4|euler] [--step-ratio R]
//      [--frames N] [--feedback] [--payload P] [--no-motors] [--robot FILE] [--json FILE]
//      [--output DIR] [--no-figures] [--fps F] [--frame-size WxH] [--mass-from-meshes DENSITY]
//      [--profile quintic] [--q V1..Vn] [--q-final V1..Vn | --pose x y z a b c --euler XYZ]
//      (default: quintic, from Qin to the worked example's goal pose; a goal pose's admissible
//      inverse-kinematics solution reached first, as in lesson 5)
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "dynamics/articulated_body.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "figures/line_plot.hpp"
#include "io/course_units.hpp"
#include "io/joint_rates.hpp"
#include "io/progress_bar.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/cross_check.hpp"
#include "lesson/json_values.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/lesson_motion.hpp"
#include "lesson/lesson_pictures.hpp"
#include "lesson/mesh_masses.hpp"
#include "lesson/motion_options.hpp"
#include "lesson/narration.hpp"
#include "lesson/symbolic_forms.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "simulation/action_laws.hpp"
#include "simulation/forward_dynamics_integration.hpp"
#include "symbolic/notes_text.hpp"
#include "symbolic/symbolic_dynamics.hpp"

namespace {

using namespace robomech;

constexpr double kFeedbackFrequency = 20.0;  // rad/s: Kp = ω², Kd = 2ω

void print_tracking(const Robot& robot, const Eigen::VectorXd& error) {
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < robot.dof(); ++i)
        rows.push_back({fmt::format("q{}", i + 1),
                        fmt::format("{:.3e} {}", error[i],
                                    robot.joints[i].dh.type == JointType::Revolute ? "rad" : "m")});
    print_table({"joint", "max |q_integrated - q_planned|"}, rows);
}

// What every step integrates: the robot, the planned motion, the solver and the armature.
struct MotionRun {
    const Robot& robot;
    const LessonMotion& motion;
    PlannedMotion planned;
    IntegrationOptions options;
    InverseDynamicsOptions dynamics;
    ProfileKind kind;
    // A fixed-step solver's accuracy is set by its step, not a tolerance: its numbers are shown
    // for comparison, and only the adaptive solvers are held to the tolerances.
    bool adaptive() const { return is_adaptive(options.solver); }
    double T() const { return motion.plan.T; }
    Eigen::VectorXd at_rest() const { return Eigen::VectorXd::Zero(robot.dof()); }
};

IntegrationOptions make_integration_options(const std::string& solver_name, double step_ratio,
                                            int frames) {
    if (!(step_ratio >= kMinStepRatio && step_ratio <= 1.0))
        throw InputError(
            fmt::format("--step-ratio: must lie in [{:g}, 1], got {}", kMinStepRatio, step_ratio));
    IntegrationOptions options;
    options.solver = parse_ode_solver(solver_name);
    options.step_ratio = step_ratio;
    options.frames = frames;
    options.on_progress = make_progress_callback("integrating (" + to_string(options.solver) + ")");
    return options;
}

// ---- Step 1: the equation of motion at the start -------------------------------------------

JointSpaceDynamics step_equation_of_motion(const MotionRun& run) {
    print_paragraph(
        "m_ij = trace{L0i Îh L0jᵀ} with h = max(i, j) and Îh = Σ_(k≥h) J0k; F collects "
        "everything that does not multiply q̈ (weight, centrifugal and Coriolis terms, "
        "external actions), so F = -φ(q, q̇, q̈ = 0). The notes write φ inside F; here it "
        "stands apart, so F is what the robot does by itself. The motion starts from rest at "
        "Qin.");
    const JointSpaceDynamics at_start =
        compute_joint_space_dynamics(run.robot, run.motion.q_initial, run.at_rest(), run.dynamics);
    print_matrix("M", at_start.M);
    print_matrix("F", at_start.F);
    print_paragraph(fmt::format("The motion: {}, synchronised from Qin to {}, T = {:.4f} s.",
                                profile_kind_name(run.kind), run.motion.q_final_origin, run.T()));
    return at_start;
}

// The same M and F of the first three joints in closed form, for robots small enough to print:
// what the numbers above are at Qin, and at any other state.
nlohmann::json print_closed_forms(const MotionRun& run) {
    const Robot& robot = run.robot;
    if (!prints_symbolic_forms(robot) || robot.dof() > symbolic::kMaxSymbolicDynamicsJoints)
        return nlohmann::json::object();
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const symbolic::SymbolicJointSpaceDynamics dynamics =
        symbolic::compute_symbolic_joint_space_dynamics(robot, poses, run.dynamics.armature);
    const unsigned k = static_cast<unsigned>(std::min(3, robot.dof()));
    SymbolicForms forms(poses.symbols);
    print_paragraph(fmt::format(
        "The same in closed form, the first {} joints' block of M and their F = -c - g (c the "
        "velocity products, zero at rest, g the weight's share; qdj = q̇j; {}):",
        k, forms.describe_symbols()));
    SymbolicForms& shown = forms;
    shown.print("M", symbolic::leading_block(dynamics.M, k, k));
    shown.print("F", symbolic::leading_block(dynamics.F, k, 1));
    return shown.to_json();
}

// ---- Step 2: q̈ at the start by two routes -------------------------------------------------

// q̈ at Qin with the motors let go (φ = 0: the planned actions at t = 0 hold the robot still), by
// M⁻¹(F + φ) and by the articulated-body recursion; the recursion, links only, against Simbody's
// forward dynamics on the twin.
struct StartAcceleration {
    Eigen::VectorXd phi, by_mass_matrix, by_articulated_body;
    double route_gap = 0.0, simbody_gap = 0.0;
};

std::vector<std::string> format_route_row(const Robot& robot, int i, const StartAcceleration& s) {
    const char* unit = robot.joints[i].dh.type == JointType::Revolute ? "rad/s²" : "m/s²";
    const auto cell = [&](double value) { return fmt::format("{:.6f} {}", value, unit); };
    return {fmt::format("q̈{}", i + 1), cell(s.by_mass_matrix[i]), cell(s.by_articulated_body[i]),
            fmt::format("{:.1e}", s.by_articulated_body[i] - s.by_mass_matrix[i])};
}

StartAcceleration step_two_routes(const MotionRun& run, CrossCheckTable& checks) {
    const Robot& robot = run.robot;
    print_paragraph(
        "At Qin the planned actions hold the robot still (q̈ = 0 at t = 0); let the motors go, "
        "φ = 0, and the robot starts to fall with q̈ = M⁻¹(F + φ). Two routes to it: a Cholesky "
        "factorisation of M, and the articulated-body recursion, which never builds M: from the "
        "last link down each joint passes on its links' articulated inertia "
        "I^A_i-1 = I(J0,i-1) + I^A_i - U_i U_iᵀ/D_i (U_i = I^A_i L0i, D_i = L0i•U_i), then from "
        "the first link up q̈i = (u_i - U_i•Ai-1)/D_i and Ai = Ai-1 + L0i q̈i.");
    const Eigen::VectorXd& q = run.motion.q_initial;
    const Eigen::VectorXd rest = run.at_rest();
    StartAcceleration found;
    found.phi = rest;
    found.by_mass_matrix = compute_forward_dynamics(robot, q, rest, found.phi, run.dynamics);
    found.by_articulated_body =
        compute_forward_dynamics_articulated(robot, q, rest, found.phi, run.dynamics);
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < robot.dof(); ++i) rows.push_back(format_route_row(robot, i, found));
    print_table({"joint", "M⁻¹(F + φ)", "articulated body", "difference"}, rows);
    const double scale = std::max(1.0, found.by_mass_matrix.cwiseAbs().maxCoeff());
    found.route_gap = (found.by_articulated_body - found.by_mass_matrix).cwiseAbs().maxCoeff();
    checks.add("q̈ at Qin, articulated body (relative)", "M⁻¹(F + φ), Cholesky of M",
               found.route_gap / scale, kDynamicsTol);
    // The twin has no rotors and keeps a published model's nearest physical links.
    const TwinSide side = make_twin_side(robot);
    const InverseDynamicsOptions links_only;
    const Eigen::VectorXd qdd_links =
        compute_forward_dynamics_articulated(side.robot, q, rest, found.phi, links_only);
    const Eigen::VectorXd qdd_simbody =
        SimbodyTwin(robot).calc_forward_dynamics(q, rest, found.phi);
    found.simbody_gap = (qdd_links - qdd_simbody).cwiseAbs().maxCoeff();
    checks.add("q̈ at Qin, articulated body, links only (relative)",
               "Simbody forward dynamics on the twin",
               found.simbody_gap / std::max(1.0, qdd_simbody.cwiseAbs().maxCoeff()), kDynamicsTol,
               side.adjusted);
    const bool recursion_cheaper = robot.dof() >= kArticulatedBodyCrossoverJoints;
    print_paragraph(fmt::format(
        "With {} joints {}: M costs O(n²) to build and O(n³) to factor, the recursion O(n), and "
        "robomech_bench measured the recursion faster at every size from n = {} joints on "
        "(docs/performance.md).",
        robot.dof(),
        recursion_cheaper ? "the articulated-body recursion is the cheaper route"
                          : "the two routes cost about the same",
        kArticulatedBodyCrossoverJoints));
    return found;
}

// ---- Step 3: F while the robot moves ------------------------------------------------------

// F at T/2, where the joints move fastest, split by its causes, each part against Simbody (its
// inverse dynamics at rest for the weight, the velocity-dependent rest for the products).
struct MovingForce {
    double t = 0.0;
    ForceParts parts;
    double weight_gap = 0.0, velocity_gap = 0.0, scale = 1.0;
};

std::vector<std::string> format_force_row(const Robot& robot, int i, const ForceParts& parts) {
    const std::string unit = robot.joints[i].dh.type == JointType::Revolute ? "N m" : "N";
    const auto cell = [&](double value) { return fmt::format("{:.4f} {}", value, unit); };
    return {fmt::format("F{}", i + 1), cell(parts.weight[i]), cell(parts.velocity_products[i]),
            cell(parts.external[i]), cell(parts.total()[i])};
}

MovingForce step_force_while_moving(const MotionRun& run, CrossCheckTable& checks) {
    const Robot& robot = run.robot;
    MovingForce found;
    found.t = 0.5 * run.T();
    const PlannedState s = evaluate_plan(run.motion.plan, found.t);
    found.parts = compute_force_parts(robot, s.q, s.qd, run.dynamics);
    print_paragraph(fmt::format(
        "At rest F is the weight alone. At t = T/2 = {:.4f} s the joints move fastest, and F "
        "splits into what causes it: the weight (-φ at rest), the velocity products (the "
        "centrifugal and Coriolis terms the H*j carry, H*j = H0j at q̈ = 0: -φ(q, q̇, 0) "
        "without gravity; the notes' F vector adds them with the wrong sign, as lesson 6 shows) "
        "and the "
        "external actions (none in this run).",
        found.t));
    std::cout << wrap_text("q = ", format_joint_values(robot, s.q), 4) << '\n'
              << wrap_text("q̇ = ", format_joint_rates(robot, s.qd, JointRate::Velocity), 4) << '\n';
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < robot.dof(); ++i) rows.push_back(format_force_row(robot, i, found.parts));
    print_table({"joint", "weight", "velocity products", "external", "F"}, rows);
    const SimbodyTwin twin(robot);
    const TwinSide side = make_twin_side(robot);  // published data kept: the twin's links
    const ForceParts checked =
        side.adjusted ? compute_force_parts(side.robot, s.q, s.qd, run.dynamics) : found.parts;
    const Eigen::VectorXd rest = run.at_rest();
    const Eigen::VectorXd g_simbody = twin.calc_inverse_dynamics(s.q, rest, rest);
    const Eigen::VectorXd c_simbody = twin.calc_inverse_dynamics(s.q, s.qd, rest) - g_simbody;
    found.scale = std::max(1.0, checked.total().cwiseAbs().maxCoeff());
    found.weight_gap = (checked.weight + g_simbody).cwiseAbs().maxCoeff();
    found.velocity_gap = (checked.velocity_products + c_simbody).cwiseAbs().maxCoeff();
    checks.add("F's weight part at T/2 (relative)", "Simbody inverse dynamics at rest",
               found.weight_gap / found.scale, kDynamicsTol, side.adjusted);
    checks.add("F's velocity products at T/2 (relative)", "Simbody ID(q, q̇, 0) - ID(q, 0, 0)",
               found.velocity_gap / found.scale, kDynamicsTol, side.adjusted);
    checks.set_twin_adjustments(side.adjustments);
    return found;
}

// ---- Step 4: open loop ---------------------------------------------------------------------

struct Tracked {
    IntegratedMotion integrated;
    Eigen::VectorXd error;  // each joint's largest |q_integrated - q_planned|
    // Set when the error exceeds kOpenLoopTrackingTol with an adaptive solver: the motion is
    // then integrated again at a 100 times looser tolerance, whose error this is.
    bool unstable = false;
    Eigen::VectorXd error_at_looser_tolerance;
};

// An open-loop motion has nothing holding it on the plan: where it is unstable, the integrator's
// own error grows along it past kOpenLoopTrackingTol. That error is the integrator's, not a
// disagreement between inverse and forward dynamics, if it shrinks with the tolerance (a
// disagreement would not): judged on a second run at a 100 times looser tolerance.
void judge_unstable_open_loop(const MotionRun& run, Tracked& open_loop, CrossCheckTable& checks) {
    IntegrationOptions looser = run.options;
    looser.absolute_tolerance *= 100.0;
    looser.relative_tolerance *= 100.0;
    looser.on_progress = {};
    const IntegratedMotion again =
        integrate_forward_dynamics(run.robot, run.motion.q_initial, run.at_rest(),
                                   make_open_loop_actions(run.robot, run.planned, run.dynamics),
                                   run.T(), looser, run.dynamics);
    if (!again.completed) throw InputError("the open-loop integration failed: " + again.failure);
    open_loop.unstable = true;
    open_loop.error_at_looser_tolerance = compute_tracking_error(run.motion.plan, again);
    const double error = open_loop.error.maxCoeff();
    const double looser_error = open_loop.error_at_looser_tolerance.maxCoeff();
    print_paragraph(fmt::format(
        "The largest error, {:.3e}, is above {:g}: this motion is unstable open loop, nothing "
        "holds the robot on the plan, and the integrator's own error grows along it. An "
        "integration error shrinks with the solver's tolerance; a disagreement between the "
        "inverse and the forward dynamics would not. At a 100 times looser tolerance ({:g}) the "
        "error is {:.3e}: {:.3g} times this run's.",
        error, kOpenLoopTrackingTol, looser.relative_tolerance, looser_error,
        looser_error / error));
    checks.add("open-loop tracking error over the error at a 100x looser tolerance",
               "an integration error (shrinks with the tolerance)", error / looser_error,
               kIntegrationErrorShrinkRatio);
}

Tracked step_open_loop(const MotionRun& run, CrossCheckTable& checks) {
    Tracked open_loop;
    open_loop.integrated =
        integrate_forward_dynamics(run.robot, run.motion.q_initial, run.at_rest(),
                                   make_open_loop_actions(run.robot, run.planned, run.dynamics),
                                   run.T(), run.options, run.dynamics);
    if (!open_loop.integrated.completed)
        throw InputError("the open-loop integration failed: " + open_loop.integrated.failure);
    open_loop.error = compute_tracking_error(run.motion.plan, open_loop.integrated);
    std::cout << fmt::format("{} steps. Tracking error of the integrated motion:\n",
                             open_loop.integrated.steps);
    print_tracking(run.robot, open_loop.error);
    if (!run.adaptive()) return open_loop;
    if (open_loop.error.maxCoeff() > kOpenLoopTrackingTol)
        judge_unstable_open_loop(run, open_loop, checks);
    else
        checks.add("open-loop tracking, every joint", "the planned motion",
                   open_loop.error.maxCoeff(), kOpenLoopTrackingTol);
    return open_loop;
}

// ---- Step 5 (with --feedback): computed torque -----------------------------------------------

Eigen::VectorXd step_computed_torque(const MotionRun& run, CrossCheckTable& checks) {
    print_paragraph(fmt::format(
        "φ = ID(q, q̇, q̈_d + Kd (q̇_d - q̇) + Kp (q_d - q)) with Kp = {0:g}² and Kd = 2·{0:g}: the "
        "robot's own dynamics cancel and the error obeys ë + Kd ė + Kp e = 0.",
        kFeedbackFrequency));
    const IntegratedMotion closed = integrate_forward_dynamics(
        run.robot, run.motion.q_initial, run.at_rest(),
        make_computed_torque_actions(run.robot, run.planned, kFeedbackFrequency, 1.0, run.dynamics),
        run.T(), run.options, run.dynamics);
    if (!closed.completed)
        throw InputError("the closed-loop integration failed: " + closed.failure);
    const Eigen::VectorXd error = compute_tracking_error(run.motion.plan, closed);
    print_tracking(run.robot, error);
    if (run.adaptive())
        checks.add("computed-torque tracking", "the planned motion", error.maxCoeff(),
                   kFeedbackTrackingTol);
    return error;
}

// ---- Step 6: free motion keeps its energy ----------------------------------------------------

double step_free_motion_energy(const MotionRun& run, CrossCheckTable& checks) {
    Robot weightless = run.robot;
    weightless.gravity_in_0.setZero();
    const Eigen::VectorXd qd_free = evaluate_plan(run.motion.plan, 0.5 * run.T()).qd;
    IntegrationOptions free_options = run.options;
    free_options.frames = std::min(run.options.frames, 201);
    const IntegratedMotion free_motion = integrate_forward_dynamics(
        weightless, run.motion.q_initial, qd_free, make_zero_actions(run.robot.dof()), run.T(),
        free_options, run.dynamics);
    if (!free_motion.completed)
        throw InputError("the free-motion integration failed: " + free_motion.failure);
    const EnergyDrift drift = compute_energy_drift(weightless, free_motion, run.dynamics.armature);
    print_paragraph(
        fmt::format("Starting with the plan's mid-motion velocities: E = {:.6f} J; largest "
                    "drift over {:.3f} s: {:.3e} (relative).",
                    drift.E0, run.T(), drift.relative_drift));
    if (run.adaptive())
        checks.add("free-motion energy drift (relative)", "energy conservation",
                   drift.relative_drift, kEnergyDriftTol);
    else
        std::cout
            << "(" << to_string(run.options.solver)
            << " is a fixed-step solver: its accuracy is set by the step, so its tracking and "
               "drift are shown above but not held to the adaptive solvers' tolerances.)\n";
    return drift.relative_drift;
}

// ---- Step 7: Simbody integrates the same run -------------------------------------------------

double step_simbody_integrator(const MotionRun& run, bool open_loop_unstable,
                               CrossCheckTable& checks) {
    if (open_loop_unstable)
        print_paragraph(fmt::format(
            "This motion is unstable open loop (step 4): two integrators on it would compare how "
            "each amplifies its own error. Both integrate instead the motion held on the plan by "
            "the computed-torque loop φ = ID(q, q̇, q̈_d + Kd (q̇_d - q̇) + Kp (q_d - q)), Kp = "
            "{0:g}², Kd = 2·{0:g}, which is stable: the actions still come from the inverse "
            "dynamics, at the state each integrator reached.",
            kFeedbackFrequency));
    print_paragraph(fmt::format(
        "The twin has no rotor model, so both runs leave the armature out here: the same {} "
        "drive the twin through a Force::Custom element, integrated by Simbody's "
        "Runge-Kutta-Merson integrator at accuracy 1e-10.",
        open_loop_unstable ? "computed-torque actions" : "open-loop actions"));
    // A published model kept as published: both runs move the twin's nearest physical links.
    const TwinSide side = make_twin_side(run.robot);
    InverseDynamicsOptions links_only;
    const ActionLaw actions_on_links =
        open_loop_unstable ? make_computed_torque_actions(side.robot, run.planned,
                                                          kFeedbackFrequency, 1.0, links_only)
                           : make_open_loop_actions(side.robot, run.planned, links_only);
    IntegrationOptions compare_options = run.options;
    compare_options.solver = OdeSolver::DormandPrince45;
    compare_options.frames = std::min(run.options.frames, 201);
    const IntegratedMotion ours =
        integrate_forward_dynamics(side.robot, run.motion.q_initial, run.at_rest(),
                                   actions_on_links, run.T(), compare_options, links_only);
    const SimbodyTwin twin(run.robot);
    const Eigen::MatrixXd Q_simbody =
        twin.simulate(run.motion.q_initial, run.at_rest(), actions_on_links, ours.t, 1e-10);
    const double simbody_gap = (ours.Q - Q_simbody).cwiseAbs().maxCoeff();
    checks.add(open_loop_unstable ? "integrated motion, computed torque (dopri5, ours)"
                                  : "integrated motion (dopri5, ours)",
               "Simbody RungeKuttaMerson on the twin", simbody_gap, kIntegrationAgreementTol,
               side.adjusted);
    return simbody_gap;
}

// ---- Step 8 (with figures): planned against integrated, and the animation ---------------------

void write_tracking_figures(const MotionRun& run, const IntegratedMotion& open_loop,
                            const std::string& folder, nlohmann::json& figures) {
    const int n = run.robot.dof();
    // At most ~1000 points per curve: enough for the eye, small files.
    const int stride = std::max<int>(1, static_cast<int>(open_loop.t.size()) / 1000);
    std::vector<double> time;
    std::vector<int> picked;
    for (int k = 0; k < open_loop.t.size(); k += stride)
        picked.push_back(k), time.push_back(open_loop.t[k]);
    Eigen::MatrixXd planned_q(picked.size(), n), integrated_q(picked.size(), n),
        error(picked.size(), n);
    for (std::size_t r = 0; r < picked.size(); ++r) {
        const Eigen::VectorXd q_plan = evaluate_plan(run.motion.plan, time[r]).q;
        planned_q.row(r) = q_plan.transpose();
        integrated_q.row(r) = open_loop.Q.col(picked[r]).transpose();
        error.row(r) = (open_loop.Q.col(picked[r]) - q_plan).transpose();
    }
    std::vector<FigureFiles> written;
    written.push_back(write_joint_comparison_plots(
        folder, "planned_vs_integrated",
        "Planned and integrated motion (" + to_string(run.options.solver) + ")", time,
        {{"planned", planned_q}, {"integrated", integrated_q}}, make_joint_labels(run.robot, "q"),
        make_joint_units(run.robot, JointQuantity::Position)));
    written.push_back(write_joint_plots(
        folder, "tracking_error", "Tracking error, integrated - planned", time, error,
        make_joint_labels(run.robot, "e"), make_joint_units(run.robot, JointQuantity::Position)));
    for (const FigureFiles& files : written) {
        for (const std::string& path : files.written()) {
            std::cout << "  " << path << '\n';
            figures.push_back(path);
        }
        if (!files.plotted) std::cout << "  (" << files.message << ")\n";
    }
}

// The animation: frames at --fps read from the integrated motion between its samples.
nlohmann::json write_animation(const MotionRun& run, const IntegratedMotion& open_loop,
                               const std::string& folder, double fps,
                               const Eigen::Vector2i& frame_size) {
    AnimationOptions animation_options;
    animation_options.fps = fps;
    animation_options.render.width = frame_size.x();
    animation_options.render.height = frame_size.y();
    const AnimationResult animation = write_motion_animation(
        run.robot, open_loop.t, open_loop.Q, open_loop.Qd,
        "Lesson 7: the integrated motion (" + to_string(run.options.solver) + ", open loop)",
        folder, animation_options);
    const VideoFiles& videos = animation.videos;
    std::cout << wrap_text("  animation: ",
                           fmt::format("{} frames of {}x{} at {:g} fps over {:.3f} s, rendered at "
                                       "{:.1f} frames per second, in {}/",
                                       animation.times.size(), frame_size.x(), frame_size.y(), fps,
                                       run.T(), animation.render_fps, animation.frames_folder),
                           4)
              << '\n';
    if (!videos.mp4.empty()) std::cout << "  " << videos.mp4 << " (" << videos.mp4_codec << ")\n";
    if (!videos.gif.empty()) std::cout << "  " << videos.gif << '\n';
    if (!videos.message.empty()) std::cout << "  (" << videos.message << ")\n";
    const auto path_or_null = [](const std::string& path) {
        return path.empty() ? nlohmann::json(nullptr) : nlohmann::json(path);
    };
    return {{"frames", animation.times.size()},
            {"fps", fps},
            {"frame_size", {frame_size.x(), frame_size.y()}},
            {"render_fps", animation.render_fps},
            {"render_seconds", animation.render_seconds},
            {"frames_folder", animation.frames_folder},
            {"mp4", path_or_null(videos.mp4)},
            {"mp4_codec", videos.mp4_codec},
            {"gif", path_or_null(videos.gif)},
            {"message", videos.message}};
}

// What the steps found, for the JSON.
struct Findings {
    JointSpaceDynamics at_start;
    StartAcceleration routes;
    MovingForce moving;
    Tracked open_loop;
    std::optional<Eigen::VectorXd> feedback_error;
    double relative_drift = 0.0;
    double simbody_gap = 0.0;
    nlohmann::json figures = nlohmann::json::array(), animation, mesh_masses;
    nlohmann::json symbolic = nlohmann::json::object();  // {"symbolic", "symbolic_latex"}
};

nlohmann::json make_lesson_json(const MotionRun& run, const MotionValues& typed,
                                const Findings& found, const CrossCheckTable& checks) {
    nlohmann::json json = {
        {"lesson", "lesson07_forward_dynamics"},
        {"robot", run.robot.name},
        {"units", "SI: rad, m, s, N m, N, J"},
        {"payload", typed.payload},
        {"motors", typed.motors},
        {"solver", to_string(run.options.solver)},
        {"step_ratio", run.options.step_ratio},
        {"frames", run.options.frames},
        {"profile", profile_kind_name(typed.profile)},
        {"q_initial", to_json_array(run.motion.q_initial)},
        {"q_final", to_json_array(run.motion.q_final)},
        {"q_final_origin", run.motion.q_final_origin},
        {"goal_pose", typed.goal_pose ? to_json_rows(Eigen::MatrixXd(*typed.goal_pose))
                                      : nlohmann::json(nullptr)},
        {"T", run.T()},
        {"steps", found.open_loop.integrated.steps},
        {"tracking_error_max", to_json_array(found.open_loop.error)},
        {"open_loop_unstable", found.open_loop.unstable},
        {"tracking_error_max_at_looser_tolerance",
         found.open_loop.unstable ? to_json_array(found.open_loop.error_at_looser_tolerance)
                                  : nlohmann::json(nullptr)},
        {"free_motion_energy_drift", found.relative_drift},
        {"simbody_motion_max_abs_diff", found.simbody_gap},
        {"mass_matrix_start", to_json_rows(found.at_start.M)},
        {"F_start", to_json_array(found.at_start.F)},
        {"qdd_start",
         {{"phi", to_json_array(found.routes.phi)},
          {"mass_matrix", to_json_array(found.routes.by_mass_matrix)},
          {"articulated_body", to_json_array(found.routes.by_articulated_body)},
          {"routes_max_abs_diff", found.routes.route_gap},
          {"simbody_max_abs_diff", found.routes.simbody_gap}}},
        {"F_moving",
         {{"t", found.moving.t},
          {"weight", to_json_array(found.moving.parts.weight)},
          {"velocity_products", to_json_array(found.moving.parts.velocity_products)},
          {"external", to_json_array(found.moving.parts.external)},
          {"F", to_json_array(found.moving.parts.total())},
          {"simbody_weight_max_abs_diff", found.moving.weight_gap},
          {"simbody_velocity_products_max_abs_diff", found.moving.velocity_gap}}},
        {"figures", found.figures},
        {"animation", found.animation},
        {"mass_from_meshes", found.mesh_masses},
        {"cross_checks", checks.to_json()},
        {"all_passed", checks.all_passed()}};
    if (found.feedback_error)
        json["feedback_tracking_error_max"] = to_json_array(*found.feedback_error);
    json.update(found.symbolic);
    return json;
}

// ---- the lesson ------------------------------------------------------------------------------

int run(LessonCli& cli, const Robot& robot_file, const MotionValues& typed,
        const std::string& solver_name, double step_ratio, bool feedback, double fps,
        const Eigen::Vector2i& frame_size) {
    const IntegrationOptions options =
        make_integration_options(solver_name, step_ratio, typed.frames);
    const Robot robot = make_lesson_robot(robot_file, typed);
    const LessonMotion motion = plan_lesson_motion(robot, typed);
    if (cli.figures_enabled())
        check_animation_budget(frame_size.x(), frame_size.y(), fps, motion.plan.T);
    InverseDynamicsOptions dynamics;
    dynamics.armature = typed.motors;
    const SynchronisedPlan& plan = motion.plan;
    const MotionRun lesson{robot,   motion,   [&plan](double t) { return evaluate_plan(plan, t); },
                           options, dynamics, typed.profile};

    Chapter chapter(
        "Lesson 7 — Forward dynamics: M(q) q̈ = F + φ integrated in time",
        fmt::format("Robot '{}' ({} joints), payload ratio p = {:g}, motors' armature {}\n"
                    "solver {}{}, max step {:g}·T, {} samples",
                    robot.name, robot.dof(), typed.payload, typed.motors ? "included" : "left out",
                    to_string(options.solver),
                    options.solver == OdeSolver::Euler ? " (not reliable, as the course says)" : "",
                    step_ratio, typed.frames));
    Findings found;
    found.mesh_masses = describe_mass_from_meshes(robot, typed.mesh_density);
    CrossCheckTable checks;
    chapter.step("The equation of motion at the start: M(q) q̈ = F(q, q̇) + φ");
    found.at_start = step_equation_of_motion(lesson);
    found.symbolic = print_closed_forms(lesson);
    chapter.step("q̈ at the start by two routes: M⁻¹(F + φ) and the articulated-body recursion");
    found.routes = step_two_routes(lesson, checks);
    chapter.step("F while the robot moves: weight, velocity products, external");
    found.moving = step_force_while_moving(lesson, checks);
    chapter.step("The planned actions, open loop, integrated from Qin");
    found.open_loop = step_open_loop(lesson, checks);
    if (feedback) {
        chapter.step("The same motion with a computed-torque loop");
        found.feedback_error = step_computed_torque(lesson, checks);
    }
    chapter.step("Free motion without gravity or actions keeps its energy");
    found.relative_drift = step_free_motion_energy(lesson, checks);
    chapter.step("Simbody's own integrator on the twin");
    found.simbody_gap = step_simbody_integrator(lesson, found.open_loop.unstable, checks);
    checks.print("");
    if (cli.figures_enabled()) {
        chapter.step("Figures and the animation");
        write_tracking_figures(lesson, found.open_loop.integrated, cli.output_folder(),
                               found.figures);
        found.animation = write_animation(lesson, found.open_loop.integrated, cli.output_folder(),
                                          fps, frame_size);
    }
    chapter.take_away(
        "M(q) q̈ = F + φ is an ordinary differential equation: given the actions, an ODE solver "
        "gives the motion. Fed the actions lesson 6 computed, the robot follows the plan open "
        "loop, to the solver's tolerance, which proves the inverse and forward dynamics agree. "
        "A free motion that keeps its energy tells you whether to trust the solver.");
    cli.write_json(make_lesson_json(lesson, typed, found, checks));
    return checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli(
        "lesson07_forward_dynamics",
        "Lesson 7: forward dynamics M(q) q̈ = F + φ integrated with Boost.Odeint, open loop "
        "along the worked example, checked against the plan, energy and Simbody's integrator.");
    std::string solver = "dopri5";
    double step_ratio = 0.01;
    bool feedback = false;
    std::string fps_text = "25", frame_size_text = "640x480";
    MotionOptionChoice choice;
    choice.q_final = true;
    choice.pose = true;
    choice.profile = true;
    choice.frames = true;
    choice.default_frames = 5000;
    choice.frames_help = "Samples of the integrated motion";
    choice.payload = true;
    choice.motors = true;
    choice.mass_from_meshes = true;
    const MotionOptions motion_options(cli, choice);
    cli.app()
        .add_option("--solver", solver,
                    "dopri5 (ode45), rkck54 (for ode23), rkf78, abm (ode113), rk4 or euler")
        ->capture_default_str();
    cli.app()
        .add_option("--step-ratio", step_ratio,
                    "Maximum step as a ratio of the motion's duration, in [1e-4, 1]")
        ->capture_default_str();
    cli.app().add_flag("--feedback", feedback, "Also run the plan with a computed-torque PD loop");
    cli.app()
        .add_option("--fps", fps_text,
                    fmt::format("Animation frames per second, in [{:g}, {:g}]", kMinFrameRate,
                                kMaxFrameRate))
        ->capture_default_str();
    cli.app()
        .add_option("--frame-size", frame_size_text,
                    fmt::format("Animation frame size WIDTHxHEIGHT in pixels, each {} to {}",
                                kMinFrameSide, kMaxFrameSide))
        ->capture_default_str();
    return cli.run(argc, argv, [&](const Robot& robot) {
        const double fps = parse_frame_rate(fps_text, "--fps");
        const Eigen::Vector2i frame_size = parse_frame_size(frame_size_text, "--frame-size");
        const MotionValues typed = motion_options.read(robot);
        return run(cli, robot, typed, solver, step_ratio, feedback, fps, frame_size);
    });
}
