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
// feels with the other joints held. Every number is compared with the Simbody twin; the
// cross-checks and the library functions behind them are listed in docs/dynamics.md. The
// lesson computes nothing itself: run() is the chapter's outline, one step_* per printed step.
//
// Run: lesson06_inverse_dynamics [--profile quintic] [--payload P] [--no-motors] [--frames N]
//      [--q V1..Vn] [--q-final V1..Vn | --pose x y z a b c --euler XYZ]
//      [--tcp-force Fx Fy Fz] [--tcp-moment Cx Cy Cz] [--mass-from-meshes DENSITY]
//      [--robot FILE] [--json FILE]
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "dynamics/armature.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/equivalent_inertia.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "dynamics/power_balance.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "dynamics/tool_wrench.hpp"
#include "figures/line_plot.hpp"
#include "io/course_units.hpp"
#include "io/joint_rates.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/course_notes_part5.hpp"
#include "lesson/cross_check.hpp"
#include "lesson/json_values.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/lesson_motion.hpp"
#include "lesson/mesh_masses.hpp"
#include "lesson/motion_options.hpp"
#include "lesson/narration.hpp"
#include "lesson/symbolic_forms.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "symbolic/notes_text.hpp"
#include "symbolic/symbolic_actions.hpp"
#include "symbolic/symbolic_dynamics.hpp"
#include "trajectory/synchronise.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace {

using namespace robomech;

// Everything the lesson prints at one instant, by the matrix method.
struct Instant {
    ChainPoses poses;
    ChainScrews screws;
    ChainVelocities velocities;
    ChainAccelerations accelerations;
    std::vector<PseudoInertiaMatrix> J_0;
    JointActions actions;        // without the motors' armature (what Simbody models)
    Eigen::VectorXd phi_motors;  // with armature (equal to phi under --no-motors)
    ChainEnergy energy;
    Eigen::VectorXd equivalent_inertia;
    Eigen::MatrixXd M;
};

Instant compute_instant(const Robot& robot, const PlannedState& s, bool motors,
                        const ToolWrench& wrench) {
    Instant instant;
    instant.poses = compute_forward_kinematics(robot, s.q);
    instant.screws = compute_screws(robot, instant.poses);
    instant.velocities = compute_velocities(instant.screws, s.qd);
    instant.accelerations = compute_accelerations(instant.screws, instant.velocities, s.qdd);
    instant.J_0 = compute_pseudo_inertias_in_0(robot, instant.poses);
    instant.actions =
        compute_inverse_dynamics(robot, instant.screws, instant.J_0, instant.accelerations, s.qdd,
                                 make_tool_wrench_options(instant.poses, wrench));
    instant.phi_motors = instant.actions.phi;
    if (motors) instant.phi_motors += compute_armature_actions(robot, s.qdd);
    instant.energy = compute_energy(robot, instant.velocities, instant.J_0);
    instant.equivalent_inertia = compute_equivalent_inertias(robot, instant.poses, motors);
    instant.M = compute_mass_matrix(robot, instant.poses, instant.screws, motors);
    return instant;
}

std::string action_unit(const Robot& robot, int i) {
    return robot.joints[i].dh.type == JointType::Revolute ? "N m" : "N";
}

std::string inertia_unit(const Robot& robot, int i) {
    return robot.joints[i].dh.type == JointType::Revolute ? "kg m²" : "kg";
}

double max_abs_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff();
}

// Lesson 6's own options, as typed; the motion options are the shared ones (MotionOptions).
struct WrenchOptions {
    std::vector<std::string> tcp_force, tcp_moment;
};

// What the command line sets up: the robot as loaded, the motion, the wrench on the tool.
struct LessonSetup {
    Robot robot;
    double payload = 1.0, mesh_density = 0.0;
    bool motors = true;
    int frames = 0;
    ToolWrench wrench;
    ProfileKind kind{};
    LessonMotion motion;
    double T() const { return motion.plan.T; }
    PlannedState at(double t) const { return evaluate_plan(motion.plan, t); }
};

LessonSetup read_setup(const Robot& robot_file, const MotionValues& typed,
                       const WrenchOptions& wrench) {
    LessonSetup setup;
    setup.frames = typed.frames;
    setup.payload = typed.payload;
    setup.mesh_density = typed.mesh_density;
    setup.motors = typed.motors;
    setup.kind = typed.profile;
    setup.robot = make_lesson_robot(robot_file, typed);
    if (!wrench.tcp_force.empty())
        setup.wrench.force = parse_vector3(wrench.tcp_force, "--tcp-force", physical::kForce);
    if (!wrench.tcp_moment.empty())
        setup.wrench.moment = parse_vector3(wrench.tcp_moment, "--tcp-moment", physical::kMoment);
    setup.motion = plan_lesson_motion(setup.robot, typed);
    return setup;
}

void print_tool_wrench(const LessonSetup& setup) {
    const ToolWrench& wrench = setup.wrench;
    if (!wrench.given()) return;
    std::cout << fmt::format(
        "The environment pushes on the tool at the TCP with F = ({:g}, {:g}, "
        "{:g}) N and C = ({:g}, {:g}, {:g}) N m (frame 0): the external "
        "action Φ̃ on link {}.\n",
        wrench.force.x(), wrench.force.y(), wrench.force.z(), wrench.moment.x(), wrench.moment.y(),
        wrench.moment.z(), setup.robot.dof());
}

void step_the_motion(Chapter& chapter, const LessonSetup& setup) {
    chapter.step("The motion");
    const Robot& robot = setup.robot;
    std::cout << wrap_text("From  ", format_joint_values(robot, setup.motion.q_initial), 6) << '\n'
              << wrap_text("to    ", format_joint_values(robot, setup.motion.q_final), 6) << '\n';
    print_paragraph(fmt::format(
        "({}), {} profile, all joints synchronised: T = {:.4f} s, sampled on {} frames.",
        setup.motion.q_final_origin, profile_kind_name(setup.kind), setup.T(), setup.frames));
}

void step_pseudo_inertias(Chapter& chapter, const Robot& robot) {
    chapter.step("Pseudo-inertia matrices J(i) in each link's frame");
    print_paragraph(
        "J = ∫ [x y z 1]ᵀ [x y z 1] dm: the second moments, the first moments m·xG "
        "and the mass, about the link frame's origin. Jxx = (-Ixx + Iyy + Izz)/2 from "
        "the inertia tensor about the same origin. The notes name the two the other way "
        "round (their I is this J, their J the tensor); a later step checks their formulas. "
        "Key: the upper-left 3x3 holds ∫ x xᵀ dm in kg m², the fourth column and row m·xG in "
        "kg m, the corner m in kg.");
    for (int i = 1; i <= robot.dof(); ++i)
        print_matrix(fmt::format("J({})", i), make_link_pseudo_inertia(robot, i));
}

// Step 3's results the later steps use: the instant where the setting joint speeds up hardest
// (q̈ ≠ 0, so the inertial terms and the armature show), and the start at rest.
struct OneInstant {
    PlannedState start, chosen;
    double t = 0.0;
    Instant at_start, at_chosen;
    std::optional<ToolWrenchShare> wrench_share;  // at the chosen instant, when a wrench is given
};

// Step 4's link, and its own action's force against Simbody's: F = m (g - a_G), the weight
// less mass times the acceleration of the centre of mass.
struct MethodPieces {
    int link = 1;
    double force_gap = 0.0, force_scale = 1.0;  // N
};

void print_actions_at(const LessonSetup& setup, const Instant& instant) {
    const Robot& robot = setup.robot;
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < robot.dof(); ++i) {
        std::vector<std::string> row{
            fmt::format("φ{}", i + 1),
            fmt::format("{:.4f} {}", instant.actions.phi[i], action_unit(robot, i))};
        if (setup.motors)
            row.push_back(fmt::format("{:.4f} {}", instant.phi_motors[i], action_unit(robot, i)));
        row.push_back(fmt::format("{:.4f} J", instant.energy.kinetic[i]));
        row.push_back(
            fmt::format("{:.4f} {}", instant.equivalent_inertia[i], inertia_unit(robot, i)));
        rows.push_back(row);
    }
    std::vector<std::string> header{
        "joint", setup.wrench.given() ? "φ = -Φ*•L (links, tool wrench)" : "φ = -Φ*•L (links)"};
    if (setup.motors) header.push_back("with motors' armature");
    header.push_back("link kinetic energy");
    header.push_back(setup.motors ? "equivalent inertia (with armature)" : "equivalent inertia");
    print_table(header, rows);
}

// What the motors' armature adds: armature_i·q̈_i to φi and armature_i to the equivalent inertia
// and the diagonal of M.
void print_armature_share(const LessonSetup& setup, const OneInstant& instant) {
    const Robot& robot = setup.robot;
    if (!setup.motors) {
        std::cout << "(--no-motors: the motors' armature is left out of φ, M(q) and the "
                     "equivalent inertias.)\n";
        return;
    }
    const Eigen::VectorXd armature = compute_armature_matrix(robot).diagonal();
    std::vector<std::string> parts;
    for (int i = 0; i < robot.dof(); ++i)
        if (armature[i] != 0.0)
            parts.push_back(fmt::format("{}: {:g} of its {:.4g} {}", i + 1, armature[i],
                                        instant.at_chosen.equivalent_inertia[i],
                                        inertia_unit(robot, i)));
    if (parts.empty()) return;
    print_paragraph(fmt::format(
        "The motors' armature (each rotor's inertia seen through its gearbox) adds armature_i·q̈i "
        "to φi and armature_i to the equivalent inertia and to M's diagonal. Of the equivalent "
        "inertias above, the armature is joint {}.",
        fmt::join(parts, ", joint ")));
}

// The tool wrench's share of φ: by virtual work it is -J_tᵀ [C; F].
ToolWrenchShare print_tool_wrench_share(const LessonSetup& setup, const PlannedState& s) {
    const Robot& robot = setup.robot;
    print_matrix("Φ̃ (the tool wrench as an action matrix, frame 0)",
                 make_tcp_action_matrix(compute_forward_kinematics(robot, s.q), setup.wrench.force,
                                        setup.wrench.moment));
    const ToolWrenchShare share = compute_tool_wrench_share(robot, s.q, s.qd, s.qdd, setup.wrench);
    print_paragraph(
        "What the wrench costs in the joints is -J_tᵀ [C; F], the tool Jacobian's "
        "transpose (virtual work: C·ω + F·v = [C; F]ᵀ J_t q̇):");
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < robot.dof(); ++i)
        rows.push_back(
            {fmt::format("φ{}", i + 1),
             fmt::format("{:.4f} {}", share.through_inverse_dynamics[i], action_unit(robot, i)),
             fmt::format("{:.4f} {}", share.by_virtual_work[i], action_unit(robot, i))});
    print_table({"joint", "φ with the wrench - φ without", "-J_tᵀ [C; F]"}, rows);
    return share;
}

OneInstant choose_instant(const LessonSetup& setup) {
    OneInstant instant;
    instant.t = find_peak_acceleration_time(setup.motion.plan);
    instant.start = setup.at(0.0);
    instant.chosen = setup.at(instant.t);
    instant.at_start = compute_instant(setup.robot, instant.start, setup.motors, setup.wrench);
    instant.at_chosen = compute_instant(setup.robot, instant.chosen, setup.motors, setup.wrench);
    return instant;
}

OneInstant step_one_instant(Chapter& chapter, const LessonSetup& setup) {
    const Robot& robot = setup.robot;
    OneInstant instant = choose_instant(setup);
    const double fraction = setup.T() > 0.0 ? instant.t / setup.T() : 0.0;
    chapter.step(
        fmt::format("One instant in detail: t = {:.4f} s = {:.3f} T", instant.t, fraction));
    print_paragraph(
        "The instant where the slowest joint speeds up hardest: q̈ ≠ 0, so the inertial terms "
        "of Φ* (and the motors' armature) show; at T/2 a symmetric law has q̈ = 0.");
    std::cout << wrap_text("q = ", format_joint_values(robot, instant.chosen.q), 4) << '\n'
              << wrap_text(
                     "q̇ = ", format_joint_rates(robot, instant.chosen.qd, JointRate::Velocity), 4)
              << '\n'
              << wrap_text(
                     "q̈ = ", format_joint_rates(robot, instant.chosen.qdd, JointRate::Acceleration),
                     4)
              << '\n';
    print_paragraph(
        "Φ*i, the action links i..n need from link i-1, in frame 0. Key: the upper-left 3x3 is "
        "[C]× with the moment C in N m (about frame 0's origin), the fourth column the force F "
        "in N, the bottom row -Fᵀ.");
    for (int i = robot.dof(); i >= 1; --i)
        print_matrix(fmt::format("Φ*{}", i), instant.at_chosen.actions.Phi_star_0[i]);
    print_actions_at(setup, instant.at_chosen);
    print_armature_share(setup, instant);
    if (setup.wrench.given()) instant.wrench_share = print_tool_wrench_share(setup, instant.chosen);
    std::cout << fmt::format(
        "Kinetic energy {:.4f} J, potential energy {:.4f} J (zero at frame 0's origin)\n",
        instant.at_chosen.energy.kinetic_total, instant.at_chosen.energy.potential_total);
    std::cout << fmt::format("M(q) at the same instant{}:\n",
                             setup.motors ? ", with the armature on the diagonal" : "");
    print_matrix("M(q)", instant.at_chosen.M);
    return instant;
}

// The matrices of the method for one link at step 3's instant, each with its key, and the three
// operators with a worked example: what step 3's table was computed from.
void print_operators() {
    print_paragraph(
        "The method's three operators: skew{A} = A - Aᵀ; trace{A} = Σ a_ii; and the "
        "pseudo-scalar product A•B = a14 b14 + a24 b24 + a34 b34 + a32 b32 + a13 b13 + a21 b21, "
        "which for an action matrix Φ = [[C]× F; -Fᵀ 0] and a screw L = [[ω]× v; 0 0] is "
        "C·ω + F·v, the power Φ's moment and force spend along L.");
}

MethodPieces compare_own_force(const LessonSetup& setup, const OneInstant& instant, int k,
                               const ActionMatrix& own) {
    const LinkInertia link = make_link_inertia(setup.robot, k);
    const SimbodyTwin twin(setup.robot);
    const PlannedState& s = instant.chosen;
    const Eigen::Vector3d a_G =
        twin.calc_station_acceleration(s.q, s.qd, s.qdd, k, link.com_in_link);
    const Eigen::Vector3d expected = link.mass * (setup.robot.gravity_in_0 - a_G);
    MethodPieces pieces;
    pieces.link = k;
    pieces.force_gap = (own.F - expected).cwiseAbs().maxCoeff();
    pieces.force_scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    return pieces;
}

MethodPieces print_link_pieces(const LessonSetup& setup, const OneInstant& instant, int k) {
    const Robot& robot = setup.robot;
    const Instant& at = instant.at_chosen;
    const AccelerationMatrix H_g = make_gravity_acceleration_matrix(robot.gravity_in_0);
    print_matrix("Hg", H_g);
    std::cout << "  (gravity's acceleration matrix: g in frame 0 in the fourth column, m/s²)\n";
    print_matrix(fmt::format("J0{} = M0{} J({}) M0{}ᵀ", k, k, k, k), at.J_0[k]);
    std::cout << fmt::format(
        "  (the notes' I{}(0); key: upper-left 3x3 ∫ x xᵀ dm in kg m², fourth column m·xG in kg "
        "m,\n   corner m in kg)\n",
        k);
    const CompositePseudoInertias composites = compute_composite_pseudo_inertias(at.J_0);
    print_matrix(fmt::format("Î{} = Σ_(j≥{}) J0j", k, k), composites.J_hat[k]);
    std::cout << fmt::format("  (links {}..{} together, what joint {} carries; the same key)\n", k,
                             robot.dof(), k);
    const ChainAccelerations velocity_products =
        compute_accelerations(at.screws, at.velocities, Eigen::VectorXd::Zero(robot.dof()));
    print_matrix(fmt::format("H*{} = H0{} at q̈ = 0", k, k), velocity_products.H_0[k]);
    std::cout << "  (the velocity products alone: 1/s² in the upper-left 3x3, m/s² in the fourth "
                 "column)\n";
    const ActionMatrix own = compute_link_action(at.accelerations.H_0[k], H_g, at.J_0[k]);
    print_matrix(fmt::format("Φ{} = -skew{{H0{} J0{}}} + skew{{Hg J0{}}}", k, k, k, k), own);
    std::cout << fmt::format(
        "  (link {}'s own action; key: upper-left [C]× in N m, fourth column F in N, bottom row "
        "-Fᵀ;\n   Φ*{} = Φ{} + Φ*{})\n",
        k, k, k, k + 1);
    const ActionMatrix& Phi_star = at.actions.Phi_star_0[k];
    const MotionMatrix& L = at.screws.L_0[k];
    const double power = pseudo_scalar_product(Phi_star, L);
    std::cout << fmt::format(
        "φ{} = -Φ*{} • L0{} = -(C·ω + F·v) = -({:.4f} + {:.4f}) = {:.4f} {}, as in step 3's "
        "table.\n",
        k, k, k, Phi_star.C.dot(L.omega), Phi_star.F.dot(L.v), -power, action_unit(robot, k - 1));
    return compare_own_force(setup, instant, k, own);
}

MethodPieces step_method_pieces(Chapter& chapter, const LessonSetup& setup,
                                const OneInstant& instant) {
    const int k = std::min(3, setup.robot.dof());
    chapter.step(fmt::format("The method's pieces at the same instant, for link {}", k));
    print_operators();
    return print_link_pieces(setup, instant, k);
}

// The motion sampled on the lesson's frames, and how it compares with Simbody and with the
// power balance.
struct AlongTheMotion {
    Eigen::RowVectorXd t, kinetic, potential;
    Eigen::MatrixXd phi, phi_motors, equivalent;
    double phi_gap = 0.0, phi_scale = 0.0, energy_gap = 0.0, energy_scale = 0.0;
    double power_gap = 0.0, power_scale = 0.0;
    double mass_gap = 0.0, mass_gap_end = 0.0, mass_scale = 1.0;
};

void record_frame(const LessonSetup& setup, const SimbodyTwin& twin, int k, AlongTheMotion& along) {
    const PlannedState s = setup.at(along.t[k]);
    const Instant instant = compute_instant(setup.robot, s, setup.motors, setup.wrench);
    along.phi.col(k) = instant.actions.phi;
    along.phi_motors.col(k) = instant.phi_motors;
    along.equivalent.col(k) = instant.equivalent_inertia;
    along.kinetic[k] = instant.energy.kinetic_total;
    along.potential[k] = instant.energy.potential_total;
    const Eigen::VectorXd phi_simbody =
        twin.calc_inverse_dynamics(s.q, s.qd, s.qdd, setup.wrench.force, setup.wrench.moment);
    along.phi_gap = std::max(along.phi_gap, max_abs_difference(instant.actions.phi, phi_simbody));
    along.phi_scale = std::max(along.phi_scale, phi_simbody.cwiseAbs().maxCoeff());
    along.energy_gap = std::max(along.energy_gap,
                                std::abs(along.kinetic[k] - twin.calc_kinetic_energy(s.q, s.qd)));
    along.energy_scale = std::max(along.energy_scale, std::abs(along.kinetic[k]));
}

// Power balance: the joints' actions and the tool wrench put in what kinetic + potential energy
// gain, at every frame at least one difference step inside the motion.
void record_power_balance(const LessonSetup& setup, AlongTheMotion& along) {
    const double T = setup.T(), h = 1e-5 * std::max(T, 1e-3);
    const JointMotion motion = [&](double time) {
        const PlannedState s = setup.at(time);
        return JointMotionState{s.q, s.qd, s.qdd};
    };
    for (Eigen::Index k = 0; k < along.t.size(); ++k) {
        if (!(along.t[k] > h && along.t[k] < T - h)) continue;
        const PowerBalance balance =
            compute_power_balance(setup.robot, motion, along.t[k], h, setup.wrench);
        along.power_gap = std::max(along.power_gap, balance.gap());
        along.power_scale = std::max(along.power_scale, std::abs(balance.power_in()));
    }
}

// M(q) at the chosen instant and at the end against Simbody's calcM, which has no motors: their
// armature diagonal is taken off ours first.
void record_mass_matrices(const LessonSetup& setup, const SimbodyTwin& twin,
                          const OneInstant& instant, AlongTheMotion& along) {
    const Robot& robot = setup.robot;
    const Eigen::MatrixXd motors_part = setup.motors
                                            ? compute_armature_matrix(robot)
                                            : Eigen::MatrixXd::Zero(robot.dof(), robot.dof());
    const Eigen::MatrixXd M_simbody = twin.calc_mass_matrix(instant.chosen.q);
    along.mass_gap = (instant.at_chosen.M - M_simbody - motors_part).cwiseAbs().maxCoeff();
    const PlannedState end = setup.at(setup.T());
    along.mass_gap_end = max_abs_difference(compute_instant(robot, end, false, setup.wrench).M,
                                            twin.calc_mass_matrix(end.q));
    along.mass_scale = std::max(1.0, M_simbody.cwiseAbs().maxCoeff());
}

AlongTheMotion sample_the_motion(const LessonSetup& setup, const OneInstant& instant) {
    const int n = setup.robot.dof(), frames = setup.frames;
    const SimbodyTwin twin(setup.robot);
    AlongTheMotion along;
    along.t = Eigen::RowVectorXd::LinSpaced(frames, 0.0, setup.T());
    along.phi.resize(n, frames);
    along.phi_motors.resize(n, frames);
    along.equivalent.resize(n, frames);
    along.kinetic.resize(frames);
    along.potential.resize(frames);
    for (int k = 0; k < frames; ++k) record_frame(setup, twin, k, along);
    record_power_balance(setup, along);
    record_mass_matrices(setup, twin, instant, along);
    return along;
}

// The rows compared with Simbody, computed on the robot the twin is built from: the lesson's own
// robot, or the nearest physical one when its file keeps a published model's mass properties
// that no rigid body has (then every such row is marked and the adjustment told).
struct AgainstTheTwin {
    MethodPieces pieces;
    AlongTheMotion along;
    TwinSide side;
};

AgainstTheTwin compare_with_twin(const LessonSetup& setup, const MethodPieces& pieces,
                                 const AlongTheMotion& along) {
    AgainstTheTwin twin{pieces, along, make_twin_side(setup.robot)};
    if (!twin.side.adjusted) return twin;
    LessonSetup physical = setup;
    physical.robot = twin.side.robot;
    const OneInstant instant = choose_instant(physical);
    twin.along = sample_the_motion(physical, instant);
    const Instant& at = instant.at_chosen;
    const int k = pieces.link;
    twin.pieces = compare_own_force(
        physical, instant, k,
        compute_link_action(at.accelerations.H_0[k],
                            make_gravity_acceleration_matrix(physical.robot.gravity_in_0),
                            at.J_0[k]));
    return twin;
}

CrossCheckTable make_cross_checks(const LessonSetup& setup, const OneInstant& instant,
                                  const AlongTheMotion& along, const AgainstTheTwin& twin) {
    const bool pushed = setup.wrench.given(), adjusted = twin.side.adjusted;
    const MethodPieces& pieces = twin.pieces;
    CrossCheckTable checks;
    checks.add(
        fmt::format("the force of link {}'s own action Φ{} (relative)", pieces.link, pieces.link),
        "m (g - a_G), Simbody's a_G", pieces.force_gap / pieces.force_scale, kDynamicsTol,
        adjusted);
    const AlongTheMotion& simbody = twin.along;
    checks.add(fmt::format("φ at {} frames (relative to max |φ| = {:.3g})", setup.frames,
                           simbody.phi_scale),
               "Simbody inverse dynamics", simbody.phi_gap / std::max(simbody.phi_scale, 1e-300),
               kDynamicsTol, adjusted);
    checks.add("kinetic energy ½ trace{W J Wᵀ} (relative)", "Simbody calcKineticEnergy",
               simbody.energy_gap / std::max(simbody.energy_scale, 1e-300), kDynamicsTol, adjusted);
    checks.add(fmt::format("M(q) at t = {:.4f} s (relative)", instant.t), "Simbody calcM",
               simbody.mass_gap / simbody.mass_scale, kMassMatrixTol, adjusted);
    checks.add("M(q) at t = T (relative)", "Simbody calcM",
               simbody.mass_gap_end / simbody.mass_scale, kMassMatrixTol, adjusted);
    checks.set_twin_adjustments(twin.side.adjustments);
    checks.add(pushed ? "power Σ φ q̇ + [C; F]ᵀ J_t q̇ (relative)" : "power Σ φ q̇ (relative)",
               "d(E + U)/dt by central differences",
               along.power_gap / std::max(along.power_scale, 1e-300), kFiniteDifferenceTol);
    checks.add(
        "equivalent inertia (course's route)", "diagonal of M(q)",
        max_abs_difference(instant.at_chosen.equivalent_inertia, instant.at_chosen.M.diagonal()) /
            along.mass_scale,
        kDynamicsTol);
    if (instant.wrench_share)
        checks.add(fmt::format("the tool wrench's share of φ at t = {:.4f} s", instant.t),
                   "-J_tᵀ [C; F]",
                   instant.wrench_share->max_abs_difference() / instant.wrench_share->scale(),
                   kDynamicsTol);
    return checks;
}

void print_peaks(const LessonSetup& setup, const AlongTheMotion& along) {
    const Robot& robot = setup.robot;
    std::vector<std::vector<std::string>> peaks;
    for (int i = 0; i < robot.dof(); ++i) {
        peaks.push_back({fmt::format("φ{}", i + 1),
                         fmt::format("{:.4f} {}", along.phi.row(i).cwiseAbs().maxCoeff(),
                                     action_unit(robot, i))});
        if (setup.motors)
            peaks.back().push_back(fmt::format(
                "{:.4f} {}", along.phi_motors.row(i).cwiseAbs().maxCoeff(), action_unit(robot, i)));
    }
    std::vector<std::string> header{
        "joint", setup.wrench.given() ? "peak |φ| (links, tool wrench)" : "peak |φ| (links)"};
    if (setup.motors) header.push_back("peak |φ| with armature");
    print_table(header, peaks);
    std::cout << fmt::format(
        "Peak kinetic energy {:.4f} J; potential energy from {:.4f} J to {:.4f} J\n",
        along.kinetic.maxCoeff(), along.potential[0], along.potential[setup.frames - 1]);
}

AlongTheMotion step_along_the_motion(Chapter& chapter, const LessonSetup& setup,
                                     const OneInstant& instant, const MethodPieces& pieces,
                                     CrossCheckTable& checks) {
    chapter.step("Along the motion: actions, energy, power balance, and Simbody");
    AlongTheMotion along = sample_the_motion(setup, instant);
    print_peaks(setup, along);
    checks = make_cross_checks(setup, instant, along, compare_with_twin(setup, pieces, along));
    checks.print("");
    return along;
}

// The notes' own formulas, evaluated at the instant of step 3.
nlohmann::json step_course_notes(Chapter& chapter, const LessonSetup& setup,
                                 const OneInstant& instant) {
    const Robot& robot = setup.robot;
    nlohmann::json notes_json = nlohmann::json::array();
    if (!is_course_robot(robot)) return notes_json;
    const PlannedState& chosen = instant.chosen;
    chapter.step(
        fmt::format("The course notes' Part 5 formulas at t = {:.4f} s, as printed", instant.t));
    if (setup.wrench.given())
        std::cout << "(Evaluated without the tool wrench, Φ̃ = 0, as in the notes' worked "
                     "example, and compared with the library's values for Φ̃ = 0.)\n";
    notes_json =
        print_course_notes_part5(robot, make_part5_state(robot, chosen.q, chosen.qd, chosen.qdd));
    return notes_json;
}

// J(i) in m, the centre of mass and the inertia tensor, and the weight's action on link 2 in
// those names and the pose, as the notes build them.
void print_named_pseudo_inertia(SymbolicForms& forms, const Robot& robot,
                                const symbolic::SymbolicChainPoses& poses) {
    const symbolic::NamedPseudoInertia named = symbolic::make_named_pseudo_inertia("");
    print_paragraph(
        "J(i) in the link's mass m, its centre of mass (xG, yG, zG) in the link frame and "
        "its inertia tensor Ixx .. Iyz about the centre of mass (Ixy = -∫xy dm), the same "
        "for every link:");
    forms.print("J_named", named.J);
    const int link = std::min(2, robot.dof());
    const symbolic::NamedPseudoInertia of_link =
        symbolic::make_named_pseudo_inertia(std::to_string(link));
    print_paragraph(fmt::format(
        "The weight's action on link {}, Φg{} = skew{{Hg J0{}}}, J0{} = M0{} J({}) M0{}ᵀ (the "
        "term the inverse dynamics adds for gravity; F = m g, C = c × m g):",
        link, link, link, link, link, link, link));
    forms.print(fmt::format("Phi_g{}", link),
                symbolic::compute_symbolic_gravity_action(robot, poses, link, of_link.J));
}

// M(q), g and c of the first three joints in closed form; F = -c - g.
void print_joint_space_forms(SymbolicForms& forms, const LessonSetup& setup,
                             const symbolic::SymbolicChainPoses& poses) {
    const Robot& robot = setup.robot;
    const symbolic::SymbolicJointSpaceDynamics dynamics =
        symbolic::compute_symbolic_joint_space_dynamics(robot, poses, setup.motors);
    const unsigned k = static_cast<unsigned>(std::min(3, robot.dof()));
    print_paragraph(fmt::format(
        "M(q) q̈ = F(q, q̇) + φ with F = -c - g (the notes write φ inside F; here it stands "
        "apart, so F is what the robot does by itself): the first {} joints' block of M (m_ij = "
        "trace{{L0i Îh L0jᵀ}}, Îh = Σ_(k≥h) J0k, h = max(i, j){}), the weight's share "
        "g = ∂U/∂q and the velocity products c_i = Σ Γijk q̇j q̇k (Γ the Christoffel symbols of "
        "M, qdj = q̇j) in closed form:",
        k, setup.motors ? ", the motors' armature on the diagonal" : ", no armature"));
    forms.print("M", symbolic::leading_block(dynamics.M, k, k));
    forms.keep("M_full", dynamics.M);
    forms.print("g", symbolic::leading_block(dynamics.g, k, 1));
    forms.print("c", symbolic::leading_block(dynamics.c, k, 1));
}

// The chapter's matrices in symbols, for robots small enough to print.
nlohmann::json step_symbolic_forms(Chapter& chapter, const LessonSetup& setup) {
    const Robot& robot = setup.robot;
    if (!prints_symbolic_forms(robot) || robot.dof() > symbolic::kMaxSymbolicDynamicsJoints)
        return nlohmann::json::object();
    chapter.step("The closed forms: J(i), the weight's action, M(q), g and c");
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    SymbolicForms forms(poses.symbols);
    std::cout << "(" << forms.describe_symbols() << ")\n";
    SymbolicForms& shown = forms;
    print_named_pseudo_inertia(shown, robot, poses);
    print_joint_space_forms(shown, setup, poses);
    return shown.to_json();
}

std::vector<FigureFiles> write_figures(const std::string& folder, const LessonSetup& setup,
                                       const AlongTheMotion& along) {
    const Robot& robot = setup.robot;
    const int frames = static_cast<int>(along.t.size());
    const std::vector<double> time(along.t.data(), along.t.data() + along.t.size());
    std::vector<FigureFiles> written;
    std::vector<std::pair<std::string, Eigen::MatrixXd>> actions{
        {"links only", along.phi.transpose()}};
    if (setup.motors) actions.push_back({"with motors' armature", along.phi_motors.transpose()});
    written.push_back(write_joint_comparison_plots(
        folder, "joint_actions", "Joint actions along the motion", time, actions,
        make_joint_labels(robot, "φ"), make_joint_units(robot, JointQuantity::Action)));
    Eigen::MatrixXd energies(frames, 3);
    energies.col(0) = along.kinetic.transpose();
    energies.col(1) =
        along.potential.transpose() - Eigen::VectorXd::Constant(frames, along.potential[0]);
    energies.col(2) = energies.col(0) + energies.col(1);
    written.push_back(write_joint_plots(folder, "energy", "Energy along the motion", time, energies,
                                        {"kinetic E", "potential U - U(0)", "E + U - U(0)"},
                                        {"J", "J", "J"}));
    written.push_back(
        write_joint_plots(folder, "equivalent_inertia", "Equivalent inertia each motor sees", time,
                          along.equivalent.transpose(), make_joint_labels(robot, "I_eq"),
                          make_joint_units(robot, JointQuantity::Inertia)));
    return written;
}

nlohmann::json step_figures(Chapter& chapter, LessonCli& cli, const LessonSetup& setup,
                            const AlongTheMotion& along) {
    nlohmann::json figures = nlohmann::json::array();
    if (!cli.figures_enabled()) return figures;
    chapter.step("Figures");
    for (const FigureFiles& files : write_figures(cli.output_folder(), setup, along)) {
        for (const std::string& path : files.written()) {
            std::cout << "  " << path << '\n';
            figures.push_back(path);
        }
        if (!files.plotted) std::cout << "  (" << files.message << ")\n";
    }
    return figures;
}

// Step 3's instant: when, the state, φ and M(q) there.
nlohmann::json make_instant_json(const OneInstant& instant) {
    return {{"t", instant.t},
            {"q", to_json_array(instant.chosen.q)},
            {"qd", to_json_array(instant.chosen.qd)},
            {"qdd", to_json_array(instant.chosen.qdd)},
            {"phi", to_json_array(instant.at_chosen.actions.phi)},
            {"phi_with_motors", to_json_array(instant.at_chosen.phi_motors)},
            {"equivalent_inertia", to_json_array(instant.at_chosen.equivalent_inertia)},
            {"mass_matrix", to_json_rows(instant.at_chosen.M)}};
}

nlohmann::json make_lesson_json(const LessonSetup& setup, const nlohmann::json& mesh_masses_json,
                                const OneInstant& instant, const AlongTheMotion& along,
                                const nlohmann::json& notes_json, const nlohmann::json& figures,
                                const CrossCheckTable& checks) {
    return {{"lesson", "lesson06_inverse_dynamics"},
            {"robot", setup.robot.name},
            {"units", "SI: rad, m, s, N m, N, J"},
            {"profile", profile_kind_name(setup.kind)},
            {"payload", setup.payload},
            {"motors", setup.motors},
            {"tcp_force", to_json_array(setup.wrench.force)},
            {"tcp_moment", to_json_array(setup.wrench.moment)},
            {"mass_from_meshes", mesh_masses_json},
            {"T", setup.T()},
            {"t", to_json_array(along.t.transpose())},
            {"phi", to_json_rows(along.phi)},
            {"kinetic_energy", to_json_array(along.kinetic.transpose())},
            {"potential_energy", to_json_array(along.potential.transpose())},
            {"equivalent_inertia", to_json_rows(along.equivalent)},
            {"instant", make_instant_json(instant)},
            {"mass_matrix_start", to_json_rows(instant.at_start.M)},
            {"q_start", to_json_array(instant.start.q)},
            {"simbody_phi_max_abs_diff", along.phi_gap},
            {"simbody_phi_max_abs", along.phi_scale},
            {"simbody_energy_max_abs_diff", along.energy_gap},
            {"simbody_mass_matrix_max_abs_diff", std::max(along.mass_gap, along.mass_gap_end)},
            {"course_notes", notes_json},
            {"figures", figures},
            {"cross_checks", checks.to_json()},
            {"all_passed", checks.all_passed()}};
}

// The chapter's outline: the motion, the pseudo-inertias, one instant in detail, the whole
// motion against Simbody and the power balance, the notes' formulas, the closed forms, the
// figures.
int run(LessonCli& cli, const Robot& robot_file, const MotionValues& typed,
        const WrenchOptions& wrench) {
    const LessonSetup setup = read_setup(robot_file, typed, wrench);
    const Robot& robot = setup.robot;
    Chapter chapter(
        "Lesson 6 — Inverse dynamics with action matrices, energy, equivalent inertia",
        fmt::format("Robot '{}' ({} joints), payload ratio p = {:g}, motors' armature {}",
                    robot.name, robot.dof(), setup.payload,
                    setup.motors ? "included" : "left out"));
    const nlohmann::json mesh_masses_json = describe_mass_from_meshes(robot, setup.mesh_density);
    print_tool_wrench(setup);

    step_the_motion(chapter, setup);
    step_pseudo_inertias(chapter, robot);
    const OneInstant instant = step_one_instant(chapter, setup);
    const MethodPieces pieces = step_method_pieces(chapter, setup, instant);
    CrossCheckTable checks;
    const AlongTheMotion along = step_along_the_motion(chapter, setup, instant, pieces, checks);
    const nlohmann::json notes_json = step_course_notes(chapter, setup, instant);
    const nlohmann::json symbolic_json = step_symbolic_forms(chapter, setup);
    const nlohmann::json figures = step_figures(chapter, cli, setup, along);
    chapter.take_away(
        "An action matrix holds a force and a moment together, so one recursion from the tool "
        "down, Φ*i = -skew{H0i J0i} + skew{Hg J0i} + Φ*i+1, gives every joint's action "
        "φi = -Φ*i • L0i. The energy checks it without any other model: the power the motors "
        "put in is what kinetic plus potential energy gain. Each motor feels the diagonal of "
        "M(q), which changes with the pose, plus its own rotor's armature.");

    nlohmann::json json =
        make_lesson_json(setup, mesh_masses_json, instant, along, notes_json, figures, checks);
    if (setup.motors) json["phi_with_motors"] = to_json_rows(along.phi_motors);
    json.update(symbolic_json);
    cli.write_json(json);
    return checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli(
        "lesson06_inverse_dynamics",
        "Lesson 6: inverse dynamics with action matrices, kinetic and potential energy, "
        "power balance and equivalent inertia along the worked example, checked on Simbody.");
    MotionOptionChoice choice;
    choice.q_final = true;
    choice.pose = true;
    choice.profile = true;
    choice.frames = true;
    choice.payload = true;
    choice.motors = true;
    choice.mass_from_meshes = true;
    const MotionOptions motion_options(cli, choice);
    WrenchOptions wrench;
    cli.app()
        .add_option("--tcp-force", wrench.tcp_force,
                    "Force the environment applies on the tool at the TCP: Fx Fy Fz (N, frame 0)")
        ->expected(1, 3)
        ->allow_extra_args();
    cli.app()
        .add_option("--tcp-moment", wrench.tcp_moment,
                    "Moment the environment applies on the tool: Cx Cy Cz (N m, frame 0)")
        ->expected(1, 3)
        ->allow_extra_args();
    return cli.run(argc, argv, [&](const Robot& robot) {
        return run(cli, robot, motion_options.read(robot), wrench);
    });
}
