// SPDX-License-Identifier: MIT
// Lesson 6 — Inverse dynamics with action matrices, kinetic energy, equivalent inertia
// (course notes Part 5).
//
// What you learn: along the worked example's motion (Qin to the goal, quintic, synchronised),
// which actions the motors must give. Each link's pseudo-inertia J(i) is carried to the base
// frame, J0i = M0i J(i) M0iᵀ; from the last link down, its equilibrium gives the action matrix
// Φ*i = -skew{H0i J0i} + skew{Hg J0i} + Φ*i+1, and the joint action is φi = -Φ*i • L0i. The
// kinetic energy of a link is ½ trace{W0i J0i W0iᵀ}; the power the motors put in, Σ φi q̇i, is
// the rate of change of kinetic plus potential energy. The equivalent inertia is what each motor
// feels with the other joints held. Every number is compared with the Simbody twin.
//
// Run: lesson06_inverse_dynamics [--profile quintic] [--payload P] [--no-motors] [--frames N]
//      [--q V1..Vn] [--q-final V1..Vn | --pose x y z a b c --euler XYZ]
//      [--tcp-force Fx Fy Fz] [--tcp-moment Cx Cy Cz] [--mass-from-meshes DENSITY]
//      [--robot FILE] [--json FILE]
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "dynamics/energy.hpp"
#include "dynamics/equivalent_inertia.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "figures/line_plot.hpp"
#include "io/course_units.hpp"
#include "io/pose_input.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/course_notes_part5.hpp"
#include "lesson/cross_check.hpp"
#include "lesson/json_values.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/lesson_motion.hpp"
#include "lesson/mesh_masses.hpp"
#include "lesson/narration.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace {

using namespace robomech;

// Everything the lesson prints at one instant, by the matrix method.
struct Instant {
    JointActions actions;        // without the motors' armature (what Simbody models)
    Eigen::VectorXd phi_motors;  // with armature
    ChainEnergy energy;
    Eigen::VectorXd equivalent_inertia;
    Eigen::MatrixXd M;
    std::vector<PseudoInertiaMatrix> J_0;
};

// The wrench the environment applies on the tool at the TCP (--tcp-force, --tcp-moment), frame 0.
struct ToolWrench {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, at the TCP
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m
    bool given() const { return !force.isZero(0.0) || !moment.isZero(0.0); }
    Eigen::VectorXd as_twist_dual() const {  // [C; F], paired with the tool Jacobian's rows
        Eigen::VectorXd w(6);
        w << moment, force;
        return w;
    }
};

Instant compute_instant(const Robot& robot, const PlannedState& s, bool motors,
                        const ToolWrench& wrench) {
    const ChainPoses poses = compute_forward_kinematics(robot, s.q);
    const ChainScrews screws = compute_screws(robot, poses);
    const ChainVelocities velocities = compute_velocities(screws, s.qd);
    const ChainAccelerations accelerations = compute_accelerations(screws, velocities, s.qdd);
    Instant instant;
    instant.J_0 = compute_pseudo_inertias_in_0(robot, poses);
    InverseDynamicsOptions links;
    links.external_on_last_link = make_tcp_action_matrix(poses, wrench.force, wrench.moment);
    instant.actions = compute_inverse_dynamics(robot, screws, instant.J_0, accelerations, s.qdd, links);
    InverseDynamicsOptions with_motors = links;
    with_motors.armature = true;
    instant.phi_motors =
        compute_inverse_dynamics(robot, screws, instant.J_0, accelerations, s.qdd, with_motors).phi;
    instant.energy = compute_energy(robot, velocities, instant.J_0);
    instant.equivalent_inertia = compute_equivalent_inertias(robot, poses, motors);
    instant.M = compute_mass_matrix(robot, screws, compute_composite_pseudo_inertias(instant.J_0), motors);
    return instant;
}

std::string action_unit(const Robot& robot, int i) {
    return robot.joints[i].dh.type == JointType::Revolute ? "N m" : "N";
}

// The command line as typed; parsed in run() once the robot is known.
struct LessonOptions {
    std::string profile = "quintic", euler = "XYZ";
    double payload = 1.0;
    bool no_motors = false;
    int frames = 201;
    std::vector<std::string> q, q_final, pose, tcp_force, tcp_moment;
    std::string mesh_density;
};

int run(LessonCli& cli, const Robot& robot_file, const LessonOptions& typed) {
    const int frames = typed.frames;
    const double payload = typed.payload;
    if (frames < 3 || frames > kMaxLessonFrames)
        throw InputError(fmt::format("--frames: must be a whole number from 3 to {}, got {}", kMaxLessonFrames, frames));
    if (!(payload >= 0.0 && payload <= 1.0))
        throw InputError(fmt::format("--payload: the payload ratio must lie in [0, 1], got {}", payload));
    const double mesh_density = parse_mass_from_meshes(typed.mesh_density);
    const Robot robot = with_payload_ratio(apply_mass_from_meshes(robot_file, mesh_density), payload);
    const int n = robot.dof();
    const bool motors = !typed.no_motors;
    ToolWrench wrench;
    if (!typed.tcp_force.empty()) wrench.force = parse_vector3(typed.tcp_force, "--tcp-force", physical::kForce);
    if (!typed.tcp_moment.empty()) wrench.moment = parse_vector3(typed.tcp_moment, "--tcp-moment", physical::kMoment);
    const ProfileKind kind = parse_profile_kind(typed.profile, "--profile");
    const Eigen::VectorXd q_initial = typed.q.empty() ? default_lesson_configuration(robot)
                                                      : parse_joint_values(robot, typed.q, "--q");
    std::optional<Eigen::Matrix4d> goal;
    if (!typed.pose.empty()) goal = parse_pose_with_euler_angles(typed.pose, typed.euler, "--pose");
    std::optional<Eigen::VectorXd> q_final;
    if (!typed.q_final.empty()) q_final = parse_joint_values(robot, typed.q_final, "--q-final");
    if (goal && q_final) throw InputError("--pose and --q-final: give the goal one way, not both");
    const LessonMotion motion = plan_lesson_motion(robot, kind, q_initial, goal, q_final);
    check_motion_has_length(robot, motion.q_initial, motion.q_final,
                            goal ? "--pose" : q_final ? "--q-final" : "--q");
    const double T = motion.plan.T;

    Chapter chapter("Lesson 6 — Inverse dynamics with action matrices, energy, equivalent inertia",
                  fmt::format("Robot '{}' ({} joints), payload ratio p = {:g}, motors' armature {}",
                              robot.name, n, payload, motors ? "included" : "left out"));
    const nlohmann::json mesh_masses_json = describe_mass_from_meshes(robot, mesh_density);
    if (wrench.given())
        std::cout << fmt::format("The environment pushes on the tool at the TCP with F = ({:g}, {:g}, "
                                 "{:g}) N and C = ({:g}, {:g}, {:g}) N m (frame 0): the external "
                                 "action Φ̃ on link {}.\n",
                                 wrench.force.x(), wrench.force.y(), wrench.force.z(),
                                 wrench.moment.x(), wrench.moment.y(), wrench.moment.z(), n);

    // Step 1: the motion.
    chapter.step("The motion");
    std::cout << "From  " << format_joint_values(robot, motion.q_initial) << "\nto    "
              << format_joint_values(robot, motion.q_final) << "\n(" << motion.q_final_origin
              << "), " << profile_kind_name(kind) << " profile, all joints synchronised: T = "
              << fmt::format("{:.4f} s", T) << ", sampled on " << frames << " frames.\n";

    // Step 2: the pseudo-inertias.
    chapter.step("Pseudo-inertia matrices J(i) in each link's frame");
    print_paragraph("J = ∫ [x y z 1]ᵀ [x y z 1] dm: the second moments, the first moments m·xG "
                    "and the mass, about the link frame's origin. Jxx = (-Ixx + Iyy + Izz)/2 from "
                    "the inertia tensor about the same origin. The notes name the two the other way "
                    "round (their I is this J, their J the tensor); step 5 checks their formulas.");
    for (int i = 1; i <= n; ++i)
        print_matrix(fmt::format("J({})", i), to_pseudo_inertia(make_link_inertia(robot, i)));

    // Step 3: the start of the motion in detail.
    const PlannedState start = evaluate_plan(motion.plan, 0.0);
    const PlannedState middle = evaluate_plan(motion.plan, 0.5 * T);
    const Instant at_start = compute_instant(robot, start, motors, wrench);
    const Instant at_middle = compute_instant(robot, middle, motors, wrench);
    chapter.step(fmt::format("One instant in detail: t = T/2 = {:.4f} s", 0.5 * T));
    std::cout << "q = " << format_joint_values(robot, middle.q) << '\n';
    for (int i = n; i >= 1; --i) print_matrix(fmt::format("Φ*{}", i), at_middle.actions.Phi_star_0[i]);
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < n; ++i)
        rows.push_back({fmt::format("φ{}", i + 1), fmt::format("{:.4f} {}", at_middle.actions.phi[i], action_unit(robot, i)),
                        fmt::format("{:.4f} {}", at_middle.phi_motors[i], action_unit(robot, i)),
                        fmt::format("{:.4f} J", at_middle.energy.kinetic[i]),
                        fmt::format("{:.4f} {}", at_middle.equivalent_inertia[i],
                                    robot.joints[i].dh.type == JointType::Revolute ? "kg m²" : "kg")});
    print_table({"joint", wrench.given() ? "φ = -Φ*•L (links, tool wrench)" : "φ = -Φ*•L (links only)",
                 "with motors' armature", "link kinetic energy", "equivalent inertia"},
                rows);
    if (motors && middle.qdd.cwiseAbs().maxCoeff() <= 1e-12)
        std::cout << "(At T/2 every q̈i is zero, so the armature, which adds armature_i·q̈i, adds "
                     "nothing here; it shows along the motion in step 4.)\n";
    // The tool wrench's share of φ: by virtual work it is -J_tᵀ [C; F].
    double wrench_share_gap = 0.0, wrench_share_scale = 0.0;
    if (wrench.given()) {
        print_matrix("Φ̃ (the tool wrench as an action matrix, frame 0)",
                     make_tcp_action_matrix(compute_forward_kinematics(robot, middle.q),
                                            wrench.force, wrench.moment));
        const Eigen::VectorXd without =
            compute_instant(robot, middle, motors, ToolWrench{}).actions.phi;
        const Eigen::VectorXd share = at_middle.actions.phi - without;
        const Eigen::VectorXd by_jacobian =
            -compute_tool_jacobian(robot, middle.q).transpose() * wrench.as_twist_dual();
        wrench_share_gap = (share - by_jacobian).cwiseAbs().maxCoeff();
        wrench_share_scale = std::max(1.0, by_jacobian.cwiseAbs().maxCoeff());
        print_paragraph("What the wrench costs in the joints is -J_tᵀ [C; F], the tool Jacobian's "
                        "transpose (virtual work: C·ω + F·v = [C; F]ᵀ J_t q̇):");
        std::vector<std::vector<std::string>> share_rows;
        for (int i = 0; i < n; ++i)
            share_rows.push_back({fmt::format("φ{}", i + 1),
                                  fmt::format("{:.4f} {}", share[i], action_unit(robot, i)),
                                  fmt::format("{:.4f} {}", by_jacobian[i], action_unit(robot, i))});
        print_table({"joint", "φ with the wrench - φ without", "-J_tᵀ [C; F]"}, share_rows);
    }
    std::cout << fmt::format("Kinetic energy {:.4f} J, potential energy {:.4f} J (zero at frame 0's origin)\n",
                             at_middle.energy.kinetic_total, at_middle.energy.potential_total);
    print_matrix("M(q) at t = 0", at_start.M);

    // Step 4: along the whole motion, with Simbody alongside.
    chapter.step("Along the motion: actions, energy, power balance, and Simbody");
    const SimbodyTwin twin(robot);
    Eigen::RowVectorXd t = Eigen::RowVectorXd::LinSpaced(frames, 0.0, T);
    Eigen::MatrixXd phi(n, frames), phi_motors(n, frames), equivalent(n, frames);
    Eigen::RowVectorXd kinetic(frames), potential(frames);
    double phi_gap = 0.0, phi_scale = 0.0, energy_gap = 0.0, energy_scale = 0.0, power_gap = 0.0,
           power_scale = 0.0;
    const double h = 1e-5 * std::max(T, 1e-3);
    const auto total_energy = [&](double time) {
        const Instant instant = compute_instant(robot, evaluate_plan(motion.plan, time), motors, wrench);
        return instant.energy.kinetic_total + instant.energy.potential_total;
    };
    for (int k = 0; k < frames; ++k) {
        const PlannedState s = evaluate_plan(motion.plan, t[k]);
        const Instant instant = compute_instant(robot, s, motors, wrench);
        phi.col(k) = instant.actions.phi;
        phi_motors.col(k) = instant.phi_motors;
        equivalent.col(k) = instant.equivalent_inertia;
        kinetic[k] = instant.energy.kinetic_total;
        potential[k] = instant.energy.potential_total;
        const Eigen::VectorXd phi_simbody =
            twin.calc_inverse_dynamics(s.q, s.qd, s.qdd, wrench.force, wrench.moment);
        phi_gap = std::max(phi_gap, (instant.actions.phi - phi_simbody).cwiseAbs().maxCoeff());
        phi_scale = std::max(phi_scale, phi_simbody.cwiseAbs().maxCoeff());
        energy_gap = std::max(energy_gap, std::abs(kinetic[k] - twin.calc_kinetic_energy(s.q, s.qd)));
        energy_scale = std::max(energy_scale, std::abs(kinetic[k]));
        // Power balance: the joints' actions and the tool wrench put in what kinetic + potential
        // energy gain.
        if (t[k] > h && t[k] < T - h) {
            double power = instant.actions.phi.dot(s.qd);
            if (wrench.given())
                power += wrench.as_twist_dual().dot(compute_tool_jacobian(robot, s.q) * s.qd);
            const double rate = (total_energy(t[k] + h) - total_energy(t[k] - h)) / (2 * h);
            power_gap = std::max(power_gap, std::abs(power - rate));
            power_scale = std::max(power_scale, std::abs(power));
        }
    }
    std::vector<std::vector<std::string>> peaks;
    for (int i = 0; i < n; ++i)
        peaks.push_back({fmt::format("φ{}", i + 1),
                         fmt::format("{:.4f} {}", phi.row(i).cwiseAbs().maxCoeff(), action_unit(robot, i)),
                         fmt::format("{:.4f} {}", phi_motors.row(i).cwiseAbs().maxCoeff(), action_unit(robot, i))});
    print_table({"joint", wrench.given() ? "peak |φ| (links, tool wrench)" : "peak |φ| (links)", "peak |φ| with armature"}, peaks);
    std::cout << fmt::format("Peak kinetic energy {:.4f} J; potential energy from {:.4f} J to {:.4f} J\n",
                             kinetic.maxCoeff(), potential[0], potential[frames - 1]);

    const double mass_gap =
        std::max((at_start.M - twin.calc_mass_matrix(start.q) -
                  (motors ? Eigen::MatrixXd(Eigen::VectorXd(Eigen::VectorXd::NullaryExpr(n, [&](Eigen::Index i) {
                                return robot.joints[i].armature; })).asDiagonal())
                          : Eigen::MatrixXd::Zero(n, n)))
                     .cwiseAbs()
                     .maxCoeff(),
                 0.0);
    const PlannedState end = evaluate_plan(motion.plan, T);
    const Eigen::MatrixXd M_end = compute_instant(robot, end, false, wrench).M;
    const double mass_gap_end = (M_end - twin.calc_mass_matrix(end.q)).cwiseAbs().maxCoeff();
    const double mass_scale = std::max(1.0, twin.calc_mass_matrix(start.q).cwiseAbs().maxCoeff());

    CrossCheckTable checks;
    checks.add(fmt::format("φ at {} frames (relative to max |φ| = {:.3g})", frames, phi_scale),
               "Simbody inverse dynamics", phi_gap / std::max(phi_scale, 1e-300), kDynamicsTol);
    checks.add("kinetic energy ½ trace{W J Wᵀ} (relative)", "Simbody calcKineticEnergy",
               energy_gap / std::max(energy_scale, 1e-300), kDynamicsTol);
    checks.add("M(q) at t = 0 (relative)", "Simbody calcM", mass_gap / mass_scale, kMassMatrixTol);
    checks.add("M(q) at t = T (relative)", "Simbody calcM", mass_gap_end / mass_scale,
               kMassMatrixTol);
    checks.add(wrench.given() ? "power Σ φ q̇ + [C; F]ᵀ J_t q̇ (relative)" : "power Σ φ q̇ (relative)",
               "d(E + U)/dt by central differences", power_gap / std::max(power_scale, 1e-300),
               kFiniteDifferenceTol);
    checks.add(
        "equivalent inertia (course's route)", "diagonal of M(q)",
        (at_start.equivalent_inertia - at_start.M.diagonal()).cwiseAbs().maxCoeff() / mass_scale,
        kDynamicsTol);
    if (wrench.given())
        checks.add("the tool wrench's share of φ at t = T/2", "-J_tᵀ [C; F]",
                   wrench_share_gap / wrench_share_scale, kDynamicsTol);
    checks.print("");

    // Step 5: the notes' own formulas, evaluated at the instant of step 3.
    nlohmann::json notes_json = nlohmann::json::array();
    if (is_course_robot(robot)) {
        chapter.step("The course notes' Part 5 formulas at t = T/2, as printed");
        if (wrench.given())
            std::cout << "(Evaluated without the tool wrench, Φ̃ = 0, as in the notes' worked "
                         "example, and compared with the library's values for Φ̃ = 0.)\n";
        notes_json = print_course_notes_part5(
            robot, make_part5_state(robot, middle.q, middle.qd, middle.qdd));
    }

    // Step 6: the figures.
    nlohmann::json figures = nlohmann::json::array();
    if (cli.figures_enabled()) {
        chapter.step("Figures");
        const std::string folder = cli.output_folder();
        const std::vector<double> time(t.data(), t.data() + t.size());
        std::vector<FigureFiles> written;
        written.push_back(write_joint_comparison_plots(
            folder, "joint_actions", "Joint actions along the motion", time,
            {{"links only", phi.transpose()}, {"with motors' armature", phi_motors.transpose()}},
            make_joint_labels(robot, "phi"), make_joint_units(robot, JointQuantity::Action)));
        Eigen::MatrixXd energies(frames, 3);
        energies.col(0) = kinetic.transpose();
        energies.col(1) = potential.transpose() - Eigen::VectorXd::Constant(frames, potential[0]);
        energies.col(2) = energies.col(0) + energies.col(1);
        written.push_back(write_joint_plots(folder, "energy", "Energy along the motion", time, energies,
                                            {"kinetic E", "potential U - U(0)", "E + U - U(0)"},
                                            {"J", "J", "J"}));
        std::vector<std::string> inertia_units;
        for (int i = 0; i < n; ++i)
            inertia_units.push_back(robot.joints[i].dh.type == JointType::Revolute ? "kg m^2" : "kg");
        written.push_back(write_joint_plots(folder, "equivalent_inertia", "Equivalent inertia each motor sees",
                                            time, equivalent.transpose(), make_joint_labels(robot, "I_eq"),
                                            inertia_units));
        for (const FigureFiles& files : written) {
            for (const std::string& path : files.written()) {
                std::cout << "  " << path << '\n';
                figures.push_back(path);
            }
            if (!files.plotted) std::cout << "  (" << files.message << ")\n";
        }
    }

    nlohmann::json json = {{"lesson", "lesson06_inverse_dynamics"},
                           {"robot", robot.name},
                           {"units", "SI: rad, m, s, N m, N, J"},
                           {"profile", profile_kind_name(kind)},
                           {"payload", payload},
                           {"motors", motors},
                           {"tcp_force", to_json_array(wrench.force)},
                           {"tcp_moment", to_json_array(wrench.moment)},
                           {"mass_from_meshes", mesh_masses_json},
                           {"T", T},
                           {"t", to_json_array(t.transpose())},
                           {"phi", to_json_rows(phi)},
                           {"phi_with_motors", to_json_rows(phi_motors)},
                           {"kinetic_energy", to_json_array(kinetic.transpose())},
                           {"potential_energy", to_json_array(potential.transpose())},
                           {"equivalent_inertia", to_json_rows(equivalent)},
                           {"mass_matrix_start", to_json_rows(at_start.M)},
                           {"simbody_phi_max_abs_diff", phi_gap},
                           {"simbody_phi_max_abs", phi_scale},
                           {"simbody_energy_max_abs_diff", energy_gap},
                           {"simbody_mass_matrix_max_abs_diff", std::max(mass_gap, mass_gap_end)},
                           {"course_notes", notes_json},
                           {"figures", figures},
                           {"cross_checks", checks.to_json()},
                           {"all_passed", checks.all_passed()}};
    cli.write_json(json);
    return checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli("lesson06_inverse_dynamics",
                  "Lesson 6: inverse dynamics with action matrices, kinetic and potential energy, "
                  "power balance and equivalent inertia along the worked example, checked on Simbody.");
    LessonOptions typed;
    cli.app().add_option("--profile", typed.profile,
                         "Motion law: trapezoidal, quintic, asymmetric, cubic, cycloidal or septic")
        ->capture_default_str();
    cli.app().add_option("--payload", typed.payload, "Payload ratio p in [0, 1] (1 = full load)")
        ->capture_default_str();
    cli.app().add_flag("--no-motors", typed.no_motors, "Leave the motors' rotor inertia (armature) out");
    cli.app().add_option("--frames", typed.frames, fmt::format("Samples along the motion (3 to {})", kMaxLessonFrames))
        ->capture_default_str();
    cli.add_joint_values_option("--q", typed.q, "Initial configuration (default: Qin)");
    cli.add_joint_values_option("--q-final", typed.q_final, "Final configuration (default: from the goal pose)");
    cli.app().add_option("--pose", typed.pose, "Goal of the tool: x y z (m) and Euler angles (degrees)")
        ->expected(1, 6)
        ->allow_extra_args();
    cli.app().add_option("--euler", typed.euler, "Euler convention of --pose")->capture_default_str();
    cli.app().add_option("--tcp-force", typed.tcp_force,
                         "Force the environment applies on the tool at the TCP: Fx Fy Fz (N, frame 0)")
        ->expected(1, 3)
        ->allow_extra_args();
    cli.app().add_option("--tcp-moment", typed.tcp_moment,
                         "Moment the environment applies on the tool: Cx Cy Cz (N m, frame 0)")
        ->expected(1, 3)
        ->allow_extra_args();
    add_mass_from_meshes_option(cli, typed.mesh_density);
    return cli.run(argc, argv, [&](const Robot& robot) {
        return run(cli, robot, typed);
    });
}
