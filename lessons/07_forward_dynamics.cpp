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

#include "dynamics/energy.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "figures/line_plot.hpp"
#include "io/course_units.hpp"
#include "io/progress_bar.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/cross_check.hpp"
#include "lesson/json_values.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/lesson_motion.hpp"
#include "lesson/lesson_pictures.hpp"
#include "lesson/mesh_masses.hpp"
#include "lesson/motion_options.hpp"
#include "lesson/narration.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "simulation/action_laws.hpp"
#include "simulation/forward_dynamics_integration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace {

using namespace robomech;

constexpr double kFeedbackFrequency = 20.0;       // rad/s: Kp = ω², Kd = 2ω

// Links' kinetic and potential energy, plus the rotors' when the motors are modelled.
double total_energy(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, bool motors) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const ChainVelocities velocities = compute_velocities(compute_screws(robot, poses), qd);
    const ChainEnergy energy = compute_energy(robot, velocities, compute_pseudo_inertias_in_0(robot, poses));
    return energy.kinetic_total + energy.potential_total +
           (motors ? compute_rotor_kinetic_energy(robot, qd) : 0.0);
}

Eigen::VectorXd tracking_error(const Robot& robot, const SynchronisedPlan& plan, const IntegratedMotion& motion) {
    Eigen::VectorXd error = Eigen::VectorXd::Zero(robot.dof());
    for (int k = 0; k < motion.t.size(); ++k)
        error = error.cwiseMax((motion.Q.col(k) - evaluate_plan(plan, motion.t[k]).q).cwiseAbs());
    return error;
}

void print_tracking(const Robot& robot, const Eigen::VectorXd& error) {
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < robot.dof(); ++i)
        rows.push_back({fmt::format("q{}", i + 1),
                        fmt::format("{:.3e} {}", error[i],
                                    robot.joints[i].dh.type == JointType::Revolute ? "rad" : "m")});
    print_table({"joint", "max |q_integrated - q_planned|"}, rows);
}

int run(LessonCli& cli, const Robot& robot_file, const MotionValues& typed, const std::string& solver_name,
        double step_ratio, bool feedback, double fps, const Eigen::Vector2i& frame_size) {
    const int frames = typed.frames;
    const double mesh_density = typed.mesh_density;
    if (!(step_ratio >= kMinStepRatio && step_ratio <= 1.0))
        throw InputError(fmt::format("--step-ratio: must lie in [{:g}, 1], got {}", kMinStepRatio, step_ratio));
    const Robot robot = make_lesson_robot(robot_file, typed);
    const int n = robot.dof();
    IntegrationOptions options;
    options.solver = parse_ode_solver(solver_name);
    options.step_ratio = step_ratio;
    options.frames = frames;
    options.on_progress = make_progress_callback("integrating (" + to_string(options.solver) + ")");
    InverseDynamicsOptions dynamics;
    dynamics.armature = typed.motors;

    const LessonMotion motion = plan_lesson_motion(robot, typed);
    const SynchronisedPlan& plan = motion.plan;
    const double T = plan.T;
    if (cli.figures_enabled()) check_animation_budget(frame_size.x(), frame_size.y(), fps, T);
    const PlannedMotion planned = [&plan](double t) { return evaluate_plan(plan, t); };

    Chapter chapter("Lesson 7 — Forward dynamics: M(q) q̈ = F + φ integrated in time",
                  fmt::format("Robot '{}' ({} joints), solver {}{}, max step {:g}·T, {} frames",
                              robot.name, n, to_string(options.solver),
                              options.solver == OdeSolver::Euler ? " (not reliable, as the course says)" : "",
                              step_ratio, frames));
    const nlohmann::json mesh_masses_json = describe_mass_from_meshes(robot, mesh_density);

    // Step 1: the equation of motion at the start.
    chapter.step("The equation of motion at the start: M(q) q̈ = F(q, q̇) + φ");
    print_paragraph("m_ij = trace{L0i Ĵh L0jᵀ} with h = max(i, j) and Ĵh = Σ_(k≥h) J0k; F collects "
                    "everything that does not multiply q̈ (weight, centrifugal and Coriolis terms, "
                    "external actions), so F = -φ(q, q̇, q̈ = 0). The motion starts from rest at Qin.");
    const JointSpaceDynamics at_start = compute_joint_space_dynamics(robot, motion.q_initial,
                                                                     Eigen::VectorXd::Zero(n), dynamics);
    print_matrix("M", at_start.M);
    print_matrix("F", at_start.F);
    std::cout << fmt::format("The motion: {}, synchronised from Qin to {}, T = {:.4f} s.\n",
                             profile_kind_name(typed.profile), motion.q_final_origin, T);

    // Step 2: open loop.
    chapter.step("The planned actions, open loop, integrated from Qin");
    const IntegratedMotion open_loop = integrate_forward_dynamics(
        robot, motion.q_initial, Eigen::VectorXd::Zero(n), make_open_loop_actions(robot, planned, dynamics), T,
        options, dynamics);
    if (!open_loop.completed) throw InputError("the open-loop integration failed: " + open_loop.failure);
    const Eigen::VectorXd open_error = tracking_error(robot, plan, open_loop);
    std::cout << fmt::format("{} steps. Tracking error of the integrated motion:\n", open_loop.steps);
    print_tracking(robot, open_error);

    CrossCheckTable checks;
    const bool adaptive = is_adaptive(options.solver);
    // A fixed-step solver's accuracy is set by its step, not a tolerance: its numbers are shown
    // for comparison, and only the adaptive solvers are held to the tolerances.
    if (adaptive)
        checks.add("open-loop tracking, every joint", "the planned motion", open_error.maxCoeff(),
                   kOpenLoopTrackingTol);
    Eigen::VectorXd feedback_error;
    if (feedback) {
        chapter.step("The same motion with a computed-torque loop");
        print_paragraph(fmt::format(
            "φ = ID(q, q̇, q̈_d + Kd (q̇_d - q̇) + Kp (q_d - q)) with Kp = {0:g}² and Kd = 2·{0:g}: the "
            "robot's own dynamics cancel and the error obeys ë + Kd ė + Kp e = 0.",
            kFeedbackFrequency));
        const IntegratedMotion closed = integrate_forward_dynamics(
            robot, motion.q_initial, Eigen::VectorXd::Zero(n),
            make_computed_torque_actions(robot, planned, kFeedbackFrequency, 1.0, dynamics), T, options, dynamics);
        if (!closed.completed) throw InputError("the closed-loop integration failed: " + closed.failure);
        feedback_error = tracking_error(robot, plan, closed);
        print_tracking(robot, feedback_error);
        if (adaptive)
            checks.add("computed-torque tracking", "the planned motion", feedback_error.maxCoeff(),
                       kFeedbackTrackingTol);
    }

    // Step 4: free motion keeps its energy.
    chapter.step("Free motion without gravity or actions keeps its energy");
    Robot weightless = robot;
    weightless.gravity_in_0.setZero();
    const Eigen::VectorXd qd_free = evaluate_plan(plan, 0.5 * T).qd;
    IntegrationOptions free_options = options;
    free_options.frames = std::min(frames, 201);
    const IntegratedMotion free_motion = integrate_forward_dynamics(
        weightless, motion.q_initial, qd_free, make_zero_actions(n), T, free_options, dynamics);
    if (!free_motion.completed) throw InputError("the free-motion integration failed: " + free_motion.failure);
    const double E0 = total_energy(weightless, motion.q_initial, qd_free, dynamics.armature);
    double drift = 0.0;
    for (int k = 0; k < free_motion.t.size(); ++k)
        drift = std::max(drift, std::abs(total_energy(weightless, free_motion.Q.col(k), free_motion.Qd.col(k), dynamics.armature) - E0));
    const double relative_drift = drift / std::max(E0, 1e-300);
    std::cout << fmt::format("Starting with the plan's mid-motion velocities: E = {:.6f} J; largest "
                             "drift over {:.3f} s: {:.3e} (relative).\n",
                             E0, T, relative_drift);
    if (adaptive)
        checks.add("free-motion energy drift (relative)", "energy conservation", relative_drift,
                   kEnergyDriftTol);
    else
        std::cout << "(" << to_string(options.solver)
                  << " is a fixed-step solver: its accuracy is set by the step, so its tracking and "
                     "drift are shown above but not held to the adaptive solvers' tolerances.)\n";

    // Step 5: Simbody integrates the same run.
    chapter.step("Simbody's own integrator on the twin");
    print_paragraph("The twin has no rotor model, so both runs leave the armature out here: the "
                    "same open-loop actions drive the twin through a Force::Custom element, "
                    "integrated by Simbody's Runge-Kutta-Merson integrator at accuracy 1e-10.");
    InverseDynamicsOptions links_only;
    const ActionLaw open_loop_links = make_open_loop_actions(robot, planned, links_only);
    IntegrationOptions compare_options = options;
    compare_options.solver = OdeSolver::DormandPrince45;
    compare_options.frames = std::min(frames, 201);
    const IntegratedMotion ours = integrate_forward_dynamics(robot, motion.q_initial, Eigen::VectorXd::Zero(n),
                                                            open_loop_links, T, compare_options, links_only);
    const SimbodyTwin twin(robot);
    const Eigen::MatrixXd Q_simbody = twin.simulate(motion.q_initial, Eigen::VectorXd::Zero(n),
                                                    open_loop_links, ours.t, 1e-10);
    const double simbody_gap = (ours.Q - Q_simbody).cwiseAbs().maxCoeff();
    checks.add("integrated motion (dopri5, ours)", "Simbody RungeKuttaMerson on the twin",
               simbody_gap, kIntegrationAgreementTol);
    checks.print("");

    // The figures: planned against integrated, and the tracking error.
    nlohmann::json figures = nlohmann::json::array(), animation_json;
    if (cli.figures_enabled()) {
        chapter.step("Figures and the animation");
        const std::string folder = cli.output_folder();
        // At most ~1000 points per curve: enough for the eye, small files.
        const int stride = std::max<int>(1, static_cast<int>(open_loop.t.size()) / 1000);
        std::vector<double> time;
        std::vector<int> picked;
        for (int k = 0; k < open_loop.t.size(); k += stride) picked.push_back(k), time.push_back(open_loop.t[k]);
        Eigen::MatrixXd planned_q(picked.size(), n), integrated_q(picked.size(), n), error(picked.size(), n);
        for (std::size_t r = 0; r < picked.size(); ++r) {
            const Eigen::VectorXd q_plan = evaluate_plan(plan, time[r]).q;
            planned_q.row(r) = q_plan.transpose();
            integrated_q.row(r) = open_loop.Q.col(picked[r]).transpose();
            error.row(r) = (open_loop.Q.col(picked[r]) - q_plan).transpose();
        }
        std::vector<FigureFiles> written;
        written.push_back(write_joint_comparison_plots(
            folder, "planned_vs_integrated", "Planned and integrated motion (" + to_string(options.solver) + ")",
            time, {{"planned", planned_q}, {"integrated", integrated_q}}, make_joint_labels(robot, "q"),
            make_joint_units(robot, JointQuantity::Position)));
        written.push_back(write_joint_plots(folder, "tracking_error", "Tracking error, integrated - planned",
                                            time, error, make_joint_labels(robot, "e"),
                                            make_joint_units(robot, JointQuantity::Position)));
        for (const FigureFiles& files : written) {
            for (const std::string& path : files.written()) {
                std::cout << "  " << path << '\n';
                figures.push_back(path);
            }
            if (!files.plotted) std::cout << "  (" << files.message << ")\n";
        }

        // The animation: frames at --fps read from the integrated motion between its samples.
        AnimationOptions animation_options;
        animation_options.fps = fps;
        animation_options.render.width = frame_size.x();
        animation_options.render.height = frame_size.y();
        const AnimationResult animation = write_motion_animation(
            robot, open_loop.t, open_loop.Q, open_loop.Qd,
            "Lesson 7: the integrated motion (" + to_string(options.solver) + ", open loop)", folder,
            animation_options);
        const VideoFiles& videos = animation.videos;
        std::cout << fmt::format(
            "  animation: {} frames of {}x{} at {:g} fps over {:.3f} s, rendered at {:.1f} frames "
            "per second, in {}/\n",
            animation.times.size(), frame_size.x(), frame_size.y(), fps, T, animation.render_fps,
            animation.frames_folder);
        if (!videos.mp4.empty()) std::cout << "  " << videos.mp4 << " (" << videos.mp4_codec << ")\n";
        if (!videos.gif.empty()) std::cout << "  " << videos.gif << '\n';
        if (!videos.message.empty()) std::cout << "  (" << videos.message << ")\n";
        animation_json = {{"frames", animation.times.size()},
                          {"fps", fps},
                          {"frame_size", {frame_size.x(), frame_size.y()}},
                          {"render_fps", animation.render_fps},
                          {"render_seconds", animation.render_seconds},
                          {"frames_folder", animation.frames_folder},
                          {"mp4", videos.mp4.empty() ? nlohmann::json(nullptr) : nlohmann::json(videos.mp4)},
                          {"mp4_codec", videos.mp4_codec},
                          {"gif", videos.gif.empty() ? nlohmann::json(nullptr) : nlohmann::json(videos.gif)},
                          {"message", videos.message}};
    }

    nlohmann::json json = {{"lesson", "lesson07_forward_dynamics"},
                           {"robot", robot.name},
                           {"units", "SI: rad, m, s, N m, N, J"},
                           {"solver", to_string(options.solver)},
                           {"step_ratio", step_ratio},
                           {"frames", frames},
                           {"profile", profile_kind_name(typed.profile)},
                           {"q_initial", to_json_array(motion.q_initial)},
                           {"q_final", to_json_array(motion.q_final)},
                           {"q_final_origin", motion.q_final_origin},
                           {"goal_pose", typed.goal_pose ? to_json_rows(Eigen::MatrixXd(*typed.goal_pose)) : nlohmann::json(nullptr)},
                           {"T", T},
                           {"steps", open_loop.steps},
                           {"tracking_error_max", to_json_array(open_error)},
                           {"free_motion_energy_drift", relative_drift},
                           {"simbody_motion_max_abs_diff", simbody_gap},
                           {"mass_matrix_start", to_json_rows(at_start.M)},
                           {"F_start", to_json_array(at_start.F)},
                           {"figures", figures},
                           {"animation", animation_json},
                           {"mass_from_meshes", mesh_masses_json},
                           {"cross_checks", checks.to_json()},
                           {"all_passed", checks.all_passed()}};
    if (feedback) json["feedback_tracking_error_max"] = to_json_array(feedback_error);
    cli.write_json(json);
    return checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli("lesson07_forward_dynamics",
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
    cli.app().add_option("--solver", solver,
                         "dopri5 (ode45), rkck54 (for ode23), rkf78, abm (ode113), rk4 or euler")
        ->capture_default_str();
    cli.app().add_option("--step-ratio", step_ratio, "Maximum step as a ratio of the motion's duration, in [1e-4, 1]")
        ->capture_default_str();
    cli.app().add_flag("--feedback", feedback, "Also run the plan with a computed-torque PD loop");
    cli.app().add_option("--fps", fps_text,
                         fmt::format("Animation frames per second, in [{:g}, {:g}]", kMinFrameRate, kMaxFrameRate))
        ->capture_default_str();
    cli.app().add_option("--frame-size", frame_size_text,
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
