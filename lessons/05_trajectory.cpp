// SPDX-License-Identifier: MIT
// Lesson 5 — Trajectory planning: the trapezoid's three cases, polynomial laws, synchronisation
// (course notes Part 4).
//
// What you learn: how a joint gets from Qin to Qfin = Qin + DQ as fast as its limits allow. The
// trapezoidal velocity profile speeds up at a, cruises at v_max and slows down at d; whether it
// reaches v_max depends on DQ against the limiting displacement S_lim = v_max²/2·(1/a + 1/d)
// (case 1 above it, case 2 below, case 3 on it). The smooth laws q = Qin + DQ·s(t/T) — the
// course's 5th-order polynomial and asymmetric law, and the cubic, cycloid and 7th-order
// polynomial — take T = max(T_v, T_a, T_d) from the peaks of s', s''. Every joint gets its own
// minimum time T_i; the slowest sets T = max T_i and the others are stretched to end with it.
// The figures show q, q̇, q̈ of the three trapezoid cases and of every joint of the worked example;
// Trajectory.mat holds Q, Qd, Qdd, t and execution_time as the course's MATLAB code writes them.
// The picture tcp_path.png shows the robot at the start (in colour) and at the end (greyed) with
// the path of the TCP between them, from forward kinematics of the synchronised Q.
// With --cartesian the tool also moves on a straight line (beyond the course). The Simbody twin,
// driven along the motion, gives the same tool path and velocity.
//
// Run: lesson05_trajectory [--profile quintic] [--frames N] [--cartesian] [--q V1..Vn]
//      [--q-final V1..Vn | --pose x y z a b c --euler XYZ] [--robot FILE] [--json FILE]
//      [--output DIR] [--no-figures]
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "figures/line_plot.hpp"
#include "io/course_units.hpp"
#include "io/trajectory_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/course_notes_part4.hpp"
#include "lesson/cross_check.hpp"
#include "lesson/json_values.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/lesson_motion.hpp"
#include "lesson/lesson_pictures.hpp"
#include "lesson/motion_options.hpp"
#include "lesson/narration.hpp"
#include "lesson/symbolic_forms.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "simbody/simbody_twin.hpp"
#include "symbolic/notes_text.hpp"
#include "symbolic/symbolic_laws.hpp"
#include "trajectory/cartesian_line.hpp"
#include "trajectory/sampling.hpp"
#include "trajectory/synchronise.hpp"
#include "trajectory/trapezoid.hpp"

namespace {

using namespace robomech;

std::string show(const Robot& robot, int i, double value, const std::string& per = "") {
    const JointType type = robot.joints[i].dh.type;
    return fmt::format("{:.4f}{}", to_course_units(type, value), course_unit(type, per));
}

std::string joint_label(const Robot& robot, int i) {
    return fmt::format("{} ({})", i + 1, robot.joints[i].name);
}

std::vector<double> to_vector(const Eigen::RowVectorXd& row) {
    return std::vector<double>(row.data(), row.data() + row.size());
}

// Where the figures and data files of one run go, and what was written.
struct Outputs {
    const LessonCli& cli;
    nlohmann::json figures = nlohmann::json::array();

    void report(const FigureFiles& files) {
        for (const std::string& path : files.written()) figures.push_back(path);
        std::cout << "Figure: " << (files.png.empty() ? files.csv : files.png)
                  << (files.plotted ? "" : "  (" + files.message + ")") << '\n';
    }
    void joint_plots(const Robot& robot, const std::string& stem, const std::string& title,
                     const Eigen::RowVectorXd& t, const Eigen::MatrixXd& series, const char* prefix,
                     JointQuantity quantity) {
        if (!cli.figures_enabled()) return;
        report(write_joint_plots(cli.output_folder(), stem, title, to_vector(t), series.transpose(),
                                 make_joint_labels(robot, prefix),
                                 make_joint_units(robot, quantity)));
    }
};

// ---- Step 1: the trapezoid's three cases on one joint ------------------------------------------

struct TrapezoidExample {
    TrapezoidCase intended;
    double S = 0.0;
    TrapezoidCase recognised;
    Profile profile;
};

// The three cases' table and their checks: each case's T against the course's formula of the
// same case evaluated by hand, the case recognised, and the rates reached at the minimum time.
nlohmann::json tabulate_trapezoid_cases(const Robot& robot, int j,
                                        std::vector<TrapezoidExample>& examples,
                                        CrossCheckTable& checks) {
    const JointLimits& limits = robot.joints[j].limits;
    const std::string name = "joint " + joint_label(robot, j);
    const double S_lim = make_limiting_displacement(limits);
    const std::vector<std::string> S_choice = {"2.4·S_lim", "0.4·S_lim", "S_lim"};
    std::vector<std::vector<std::string>> rows;
    double formula_gap = 0.0, case_mismatch = 0.0, limit_gap = 0.0;
    nlohmann::json json = nlohmann::json::array();
    for (std::size_t c = 0; c < examples.size(); ++c) {
        TrapezoidExample& e = examples[c];
        e.recognised = classify_trapezoid(e.S, limits);
        e.profile = plan_minimum_time(ProfileKind::Trapezoidal, 0.0, e.S, limits, name);
        const TrapezoidRamps& r = e.profile.ramps;
        rows.push_back({trapezoid_case_name(e.recognised),
                        fmt::format("{} = {}", S_choice[c], show(robot, j, e.S)),
                        fmt::format("{:.4f}", r.T), show(robot, j, r.V, "/s"),
                        show(robot, j, r.A, "/s²"), show(robot, j, r.D, "/s²"),
                        fmt::format("{:.4f}", r.t_a), fmt::format("{:.4f}", r.t_c),
                        fmt::format("{:.4f}", r.t_d)});
        // The time against the course's formula of the same case, evaluated by hand.
        const Part4Quantity quantity =
            e.intended == TrapezoidCase::CruiseReached ? Part4Quantity::CruiseTime
            : e.intended == TrapezoidCase::Triangular  ? Part4Quantity::TriangularTime
                                                       : Part4Quantity::BorderlineTime;
        const Part4Example at{e.S, limits.v_max, limits.a_max, limits.d_max, 0.0, 0.0};
        formula_gap =
            std::max(formula_gap, std::abs(r.T - evaluate_part4_correct_value(quantity, at)) / r.T);
        case_mismatch = std::max(case_mismatch, e.recognised == e.intended ? 0.0 : 1.0);
        const double reached_v =
            e.intended == TrapezoidCase::Triangular ? 0.0 : std::abs(r.V / limits.v_max - 1.0);
        limit_gap = std::max({limit_gap, std::abs(r.A / limits.a_max - 1.0),
                              std::abs(r.D / limits.d_max - 1.0), reached_v});
        json.push_back({{"case", trapezoid_case_name(e.recognised)},
                        {"S", e.S},
                        {"S_lim", S_lim},
                        {"T", r.T},
                        {"V_r", r.V},
                        {"A_r", r.A},
                        {"D_r", r.D},
                        {"t_a", r.t_a},
                        {"t_c", r.t_c},
                        {"t_d", r.t_d}});
    }
    print_table({"case", "S", "T [s]", "V_r", "A_r", "D_r", "t_a [s]", "t_c [s]", "t_d [s]"}, rows);
    checks.add("trapezoid T, three cases (relative)", "the Part 4 formula of each case, by hand",
               formula_gap, kTrajectoryExactTol);
    checks.add("trapezoid case of 2.4, 0.4 and 1·S_lim", "classify_trapezoid (1 = a mismatch)",
               case_mismatch, 0.0);
    checks.add("trapezoid A_r, D_r (and V_r in cases 1, 3) at T", "a_max, d_max, v_max (ratio − 1)",
               limit_gap, kTrajectoryLimitTol);
    return json;
}

// q, q̇, q̈ of the three cases on one time axis, the longest case's.
void plot_trapezoid_cases(const Robot& robot, int j, const std::vector<TrapezoidExample>& examples,
                          int nf, Outputs& outputs) {
    if (!outputs.cli.figures_enabled()) return;
    double T_longest = 0.0;
    for (const TrapezoidExample& e : examples) T_longest = std::max(T_longest, e.profile.ramps.T);
    LinePlot plot;
    plot.title = fmt::format("Lesson 5: the trapezoid's three cases, joint {} (S_lim = {})",
                             joint_label(robot, j),
                             show(robot, j, make_limiting_displacement(robot.joints[j].limits)));
    const std::string unit = robot.joints[j].dh.type == JointType::Revolute ? "rad" : "m";
    PlotPanel q, qd, qdd;
    q.y_label = "q − Qin [" + unit + "]";
    qd.y_label = "q̇ [" + unit + "/s]";
    qdd.y_label = "q̈ [" + unit + "/s²]";
    for (const TrapezoidExample& e : examples) {
        const SampledTrajectory frames = sample_profiles({e.profile}, T_longest, nf);
        if (plot.x.empty()) plot.x = to_vector(frames.t);
        const std::string label =
            fmt::format("{}, S = {}", trapezoid_case_name(e.recognised), show(robot, j, e.S));
        q.curves.push_back({label, to_vector(frames.Q.row(0))});
        qd.curves.push_back({label, to_vector(frames.Qd.row(0))});
        qdd.curves.push_back({label, to_vector(frames.Qdd.row(0))});
    }
    // The limits the profile rides on, and where case 1's ramps end.
    const JointLimits& limits = robot.joints[j].limits;
    qd.levels = {{limits.v_max, "v_max"}};
    qdd.levels = {{limits.a_max, "a_max"}, {-limits.d_max, "−d_max"}};
    const TrapezoidRamps& cruise = examples.front().profile.ramps;
    for (PlotPanel* panel : {&q, &qd, &qdd})
        panel->marks = {{cruise.t_a, "case 1: t_a"}, {cruise.t_a + cruise.t_c, "t_a + t_c"}};
    plot.panels = {q, qd, qdd};
    plot.columns = 1;
    outputs.report(write_line_plot(outputs.cli.output_folder(), "trapezoid_cases", plot));
}

nlohmann::json step_trapezoid_cases(const Robot& robot, int nf, Outputs& outputs,
                                    CrossCheckTable& checks) {
    const int j = std::min(2, robot.dof()) - 1;  // the course's joint 2, the carriage lift
    check_joint_limits(robot.joints[j].limits, "joint " + joint_label(robot, j));
    const JointLimits& limits = robot.joints[j].limits;
    const double S_lim = make_limiting_displacement(limits);
    print_paragraph(
        "The trapezoidal velocity profile speeds up at a, cruises at v_max and slows down at d. "
        "Each ramp to v_max covers v_max²/(2·its rate), so the profile reaches v_max only when "
        "the displacement S = |DQ| is at least the limiting displacement S_lim = v_max²/2·(1/a + "
        "1/d). Case 1, S > S_lim: T = S/v_max + v_max/2·(1/a + 1/d). Case 2, S < S_lim (a "
        "triangle, v_max never reached): T = sqrt(2S·(1/a + 1/d)), 2·sqrt(S/a) when a = d. Case "
        "3, S = S_lim: T = v_max·(1/a + 1/d). At the minimum time A = a_max and D = d_max.");
    std::cout << fmt::format("Joint {}: v_max = {}, a_max = {}, d_max = {}\n  →  S_lim = {}\n",
                             joint_label(robot, j), show(robot, j, limits.v_max, "/s"),
                             show(robot, j, limits.a_max, "/s²"),
                             show(robot, j, limits.d_max, "/s²"), show(robot, j, S_lim));
    std::vector<TrapezoidExample> examples = {{TrapezoidCase::CruiseReached, 2.4 * S_lim, {}, {}},
                                              {TrapezoidCase::Triangular, 0.4 * S_lim, {}, {}},
                                              {TrapezoidCase::Borderline, S_lim, {}, {}}};
    const nlohmann::json json = tabulate_trapezoid_cases(robot, j, examples, checks);
    print_paragraph(
        fmt::format("In case 2 the profile never cruises (t_c = 0) and tops out at "
                    "V_r = {} < v_max; case 3 just touches v_max.",
                    show(robot, j, examples[1].profile.ramps.V, "/s")));
    plot_trapezoid_cases(robot, j, examples, nf, outputs);
    return json;
}

// ---- Step 2: where the motion goes ------------------------------------------------------------

void step_goal_of_motion(const Robot& robot, const LessonMotion& motion) {
    std::cout << "From  " << format_joint_values(robot, motion.q_initial) << "\nto    "
              << format_joint_values(robot, motion.q_final) << "\n(" << motion.q_final_origin
              << ")\n";
}

// ---- Step 3: each joint's minimum time -------------------------------------------------------

void step_minimum_times(const Robot& robot, ProfileKind kind, const LessonMotion& motion) {
    const int n = robot.dof();
    std::vector<std::vector<std::string>> rows;
    const bool trapezoid = kind == ProfileKind::Trapezoidal;
    std::optional<ShapeExtrema> extrema;
    if (!trapezoid) {
        extrema = make_shape_extrema(kind);
        print_paragraph(fmt::format(
            "The {} law q = Qin + DQ·s(τ), τ = t/T, has q̇ = DQ/T·s'(τ) and q̈ = DQ/T²·s''(τ). Its "
            "peaks c_v = max s' = {:.6f} (at τ = {:.4f}), c_a = max s'' = {:.6f} (τ = {:.4f}) and "
            "c_d = max −s'' = {:.6f} (τ = {:.4f}) give each joint T_v = c_v·|DQ|/v_max, T_a = "
            "sqrt(c_a·|DQ|/a_max), T_d = sqrt(c_d·|DQ|/d_max), and its minimum time T_i = "
            "max(T_v, T_a, T_d). Times come from |DQ|, signs from DQ.",
            profile_kind_name(kind), extrema->velocity, extrema->tau_velocity,
            extrema->acceleration, extrema->tau_acceleration, extrema->deceleration,
            extrema->tau_deceleration));
    } else {
        print_paragraph(
            "Each joint's S = |DQ| against its own S_lim decides its case, and the "
            "case's formula gives T_i (Step 1).");
    }
    for (int i = 0; i < n; ++i) {
        const JointPlan& plan = motion.plan.joints[i];
        const JointLimits& limits = robot.joints[i].limits;
        const double DQ = motion.q_final[i] - motion.q_initial[i];
        std::vector<std::string> row = {joint_label(robot, i), show(robot, i, DQ),
                                        show(robot, i, limits.v_max, "/s"),
                                        show(robot, i, limits.a_max, "/s²")};
        if (trapezoid) {
            row.push_back(show(robot, i, make_limiting_displacement(limits)));
        } else {
            const ShapeMinimumTimes times =
                make_shape_minimum_times(*extrema, std::abs(DQ), limits);
            row.push_back(fmt::format("{:.4f}", times.T_v));
            row.push_back(fmt::format("{:.4f}", times.T_a));
            row.push_back(fmt::format("{:.4f}", times.T_d));
        }
        row.push_back(fmt::format("{:.4f}", plan.T_min));
        // The table names the time by its symbol (the header defines it); T's line spells it.
        const std::string timing = timing_case_name(plan.timing_case);
        row.push_back(trapezoid ? timing : timing.substr(0, timing.find(" (")));
        rows.push_back(row);
    }
    if (trapezoid)
        print_table({"joint", "DQ", "v_max", "a_max", "S_lim", "T_i [s]", "case"}, rows);
    else
        print_table(
            {"joint", "DQ", "v_max", "a_max", "T_v [s]", "T_a [s]", "T_d [s]", "T_i [s]", "set by"},
            rows);
    const int k = motion.plan.setting_joint;
    if (k >= 0)
        std::cout << fmt::format("T = max T_i = {:.4f} s, set by joint {}: {}.\n", motion.plan.T,
                                 joint_label(robot, k),
                                 timing_case_name(motion.plan.joints[k].timing_case));
    else
        std::cout << "Every joint is already at its goal: T = 0.\n";
}

// ---- Step 4: synchronised ---------------------------------------------------------------------

void print_synchronised(const Robot& robot, ProfileKind kind, const SynchronisedPlan& plan,
                        const SampledPeakRatios& sampled) {
    const int n = robot.dof();
    if (kind == ProfileKind::Trapezoidal)
        print_paragraph(
            "Every joint is re-planned to last T. A stretched trapezoid has a whole "
            "family of ramps to choose from; the course takes the one that minimises "
            "the product A·V (peak power per unit inertia): t_a = t_d = T/3 when a = d "
            "(ramps together 2T/3, t_a : t_d = d : a otherwise), or the feasible ramps "
            "nearest to it where T/3 would break the joint's own v_max or a_max.");
    else
        print_paragraph(
            fmt::format("Every joint is re-planned to last T: the {} law is only "
                        "stretched in time, so V_r falls as T_i/T and A_r as (T_i/T)².",
                        profile_kind_name(kind)));
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < n; ++i) {
        const JointPlan& joint = plan.joints[i];
        std::vector<std::string> row = {
            joint_label(robot, i),
            fmt::format("{:.4f} s", joint.T_min),
            show(robot, i, joint.V_r, "/s"),
            show(robot, i, joint.A_r, "/s²"),
            show(robot, i, joint.D_r, "/s²"),
            fmt::format("{:.4f}", joint.velocity_ratio),
            fmt::format("{:.4f}", joint.acceleration_ratio),
            fmt::format("{:.4f} / {:.4f}", sampled.velocity[i], sampled.acceleration[i])};
        if (kind == ProfileKind::Trapezoidal) {
            const TrapezoidRamps& r = joint.profile.ramps;
            row.push_back(fmt::format("{:.4f} / {:.4f} / {:.4f} s", r.t_a, r.t_c, r.t_d));
            row.push_back(ramp_choice_name(r.choice));
        }
        rows.push_back(row);
    }
    std::vector<std::string> header = {"joint",
                                       "T_i",
                                       "V_r",
                                       "A_r",
                                       "D_r",
                                       "V_r/v_max",
                                       "max(A_r/a, D_r/d)",
                                       "on the frames (v / a)"};
    if (kind == ProfileKind::Trapezoidal) {
        header.push_back("t_a / t_c / t_d");
        header.push_back("ramps");
    }
    print_table(header, rows);
    if (plan.setting_joint >= 0) {
        const JointPlan& setting = plan.joints[plan.setting_joint];
        print_paragraph(fmt::format(
            "Joint {} sets T and keeps its minimum-time motion: V_r/v_max = {:.4f}, "
            "max(A_r/a_max, D_r/d_max) = {:.4f}. The frames sample the law, so their peaks can "
            "only fall short of the exact ones.",
            joint_label(robot, plan.setting_joint), setting.velocity_ratio,
            setting.acceleration_ratio));
    }
}

// The frames of the synchronised motion and the peak ratios measured on them.
struct SampledMotion {
    SampledTrajectory samples;
    SampledPeakRatios sampled;
};

SampledMotion step_synchronise(const Robot& robot, ProfileKind kind, const SynchronisedPlan& plan,
                               int frames) {
    SampledMotion motion;
    motion.samples = sample_trajectory(plan, frames);
    std::vector<JointLimits> limits;
    for (const Joint& joint : robot.joints) limits.push_back(joint.limits);
    motion.sampled = measure_peak_ratios(motion.samples, limits);
    print_synchronised(robot, kind, plan, motion.sampled);
    return motion;
}

// ---- Step 5: sampled, and written for MATLAB / Octave ----------------------------------------

struct TrajectoryFiles {
    std::string mat_path, csv_path;
};

void draw_sampled_motion(const Robot& robot, ProfileKind kind, const SynchronisedPlan& plan,
                         const SampledTrajectory& samples, Outputs& outputs) {
    const std::string law = profile_kind_name(kind);
    outputs.joint_plots(robot, "trajectory_Q", "Lesson 5: Q, " + law + " profile, synchronised",
                        samples.t, samples.Q, "q", JointQuantity::Position);
    outputs.joint_plots(robot, "trajectory_Qd", "Lesson 5: Qd, " + law + " profile, synchronised",
                        samples.t, samples.Qd, "qd", JointQuantity::Velocity);
    outputs.joint_plots(robot, "trajectory_Qdd", "Lesson 5: Qdd, " + law + " profile, synchronised",
                        samples.t, samples.Qdd, "qdd", JointQuantity::Acceleration);
    if (!outputs.cli.figures_enabled()) return;
    const std::string picture = outputs.cli.output_folder() + "/tcp_path.png";
    write_tcp_path_picture(
        robot, samples.Q,
        fmt::format("Lesson 5: the TCP path, {} profile, T = {:.3f} s\nthe robot at the start "
                    "in colour, at the end greyed\nblue: the TCP's path, FK of every frame "
                    "of Q",
                    law, plan.T),
        picture);
    print_paragraph("Picture: " + picture + "  (the TCP path from the start to the end pose)");
    outputs.figures.push_back(picture);
}

TrajectoryFiles step_sampled_frames(const Robot& robot, ProfileKind kind,
                                    const SynchronisedPlan& plan, const SampledTrajectory& samples,
                                    Outputs& outputs) {
    const std::string folder = outputs.cli.output_folder();
    const TrajectoryFiles files{folder + "/Trajectory.mat", folder + "/Trajectory.csv"};
    write_trajectory_mat(files.mat_path, samples, "--output (Trajectory.mat)");
    write_trajectory_csv(files.csv_path, samples, "--output (Trajectory.csv)");
    const int frames = static_cast<int>(samples.t.size());
    print_paragraph(
        fmt::format("Q, Qd, Qdd are {} × {} arrays (joints × frames) at t_k = T·k/{}, SI units.",
                    robot.dof(), frames, frames - 1));
    print_paragraph(fmt::format(
        "MATLAB / Octave: load('{}') gives Q, Qd, Qdd, t and execution_time = {:.4f} s.",
        files.mat_path, samples.execution_time));
    print_paragraph("The same frames as CSV: " + files.csv_path);
    draw_sampled_motion(robot, kind, plan, samples, outputs);
    return files;
}

// ---- Step 3b: the laws s(τ) as the notes derive them ---------------------------------------

// τ, τ_a and τ_d of the laws, each standing for a plain symbol (tau, tau_a, tau_d) that the
// JSON strings are written in, so a reader's parser reads them back.
symbolic::ChainSymbols make_law_symbols() {
    symbolic::ChainSymbols symbols;
    const std::vector<std::pair<GiNaC::ex, std::string>> names{{symbolic::law_tau(), "tau"},
                                                               {symbolic::law_tau_a(), "tau_a"},
                                                               {symbolic::law_tau_d(), "tau_d"}};
    for (const auto& [law_symbol, plain_name] : names) {
        const GiNaC::symbol plain(plain_name);
        symbols.q.push_back(plain);
        symbols.definitions[law_symbol] = plain;
    }
    return symbols;
}

// The laws' forms: printed as the notes write them, kept for the JSON (lesson/symbolic_forms.hpp).
struct LawForms {
    const symbolic::ChainSymbols& symbols;
    SymbolicForms printed;

    void show(const std::string& name, const GiNaC::ex& e) { printed.print(name, e); }
};

// One law: s and its derivatives on each piece, then the peaks the minimum times divide by.
void print_symbolic_law(const symbolic::SymbolicLaw& law, LawForms& forms) {
    const bool pieces = law.pieces.size() > 1;
    for (const symbolic::LawPiece& piece : law.pieces) {
        const std::string on =
            pieces ? fmt::format(" on [{}, {}]",
                                 symbolic::to_notes_text(piece.tau_begin, forms.symbols),
                                 symbolic::to_notes_text(piece.tau_end, forms.symbols))
                   : "";
        forms.show(law.name + " s(τ)" + on, piece.s);
        forms.show(law.name + " s'(τ)" + on, piece.ds);
        forms.show(law.name + " s''(τ)" + on, piece.dds);
        if (!pieces) forms.show(law.name + " s'''(τ)", piece.ddds);
    }
    const std::vector<std::pair<std::string, const symbolic::LawPeak*>> peaks{
        {"c_v = max s'", &law.velocity},
        {"c_a = max s''", &law.acceleration},
        {"c_d = max -s''", &law.deceleration}};
    for (const auto& [what, peak] : peaks) {
        forms.show(law.name + " " + what, peak->value);
        forms.show(law.name + " τ at " + what.substr(0, 3), peak->tau);
    }
}

nlohmann::json step_symbolic_laws() {
    print_paragraph(
        "Each law as an expression in τ = t/T, derived from what defines it: the polynomials "
        "solve their boundary conditions (lsolve), the notes' asymmetric law fixes the "
        "coefficients of τ³, τ^(7/2), τ⁴ by s(1) = 1, s'(1) = s''(1) = 0, the trapezoid integrates "
        "its three constant accelerations. Each peak is where the next derivative vanishes (or "
        "an end): c_v, c_a, c_d are the constants T_v = c_v·DQ/v_max, T_a = sqrt(c_a·DQ/a_max) "
        "use.");
    const symbolic::ChainSymbols symbols = make_law_symbols();
    LawForms forms{symbols, SymbolicForms(symbols)};
    for (const symbolic::SymbolicLaw& law : symbolic::make_symbolic_laws())
        print_symbolic_law(law, forms);
    return forms.printed.to_json();
}

// ---- Step 6: the same motion with every law --------------------------------------------------

nlohmann::json step_every_law(const Robot& robot, const LessonMotion& motion) {
    std::vector<std::vector<std::string>> laws;
    nlohmann::json laws_json = nlohmann::json::array();
    for (const ProfileKind other : all_profile_kinds()) {
        const SynchronisedPlan p =
            plan_synchronised(robot, other, motion.q_initial, motion.q_final);
        const std::string setter = p.setting_joint >= 0 ? joint_label(robot, p.setting_joint) : "-";
        const std::string why =
            p.setting_joint >= 0 ? timing_case_name(p.joints[p.setting_joint].timing_case) : "";
        laws.push_back({profile_kind_name(other), fmt::format("{:.4f} s", p.T), setter, why});
        laws_json.push_back({{"profile", profile_kind_name(other)},
                             {"T", p.T},
                             {"setting_joint", p.setting_joint + 1}});
    }
    print_table({"law", "T", "set by joint", "its limit"}, laws);
    print_paragraph(
        "The trapezoid is the fastest: it holds each limit for as long as it can. The "
        "smooth laws pay for their continuous acceleration (and the septic for its "
        "zero jerk at both ends) with a longer T.");
    return laws_json;
}

// ---- Step 8: the tool on a straight line -------------------------------------------------------

struct LineReport {
    nlohmann::json json;
    double tcp_gap = 0.0;       // Simbody X_GT against the line's pose
    double velocity_gap = 0.0;  // Simbody v_GT against dP/ds·ṡ
    double worst_ratio = 0.0;
    std::optional<double> setting_ratio;  // none for a rest (the goal is the start)
    bool planned = false;
};

LineReport report_line(const Robot& robot, const SimbodyTwin& twin, const CartesianLine& line,
                       const std::string& title, const std::string& stem, Outputs& outputs) {
    const int n = robot.dof();
    LineReport report;
    std::cout << fmt::format(
        "{}: {:.4f} m and {:.4f}° of turn about a fixed axis; inverse "
        "kinematics: {}.\n",
        title, line.path.length, line.path.angle * 180.0 / kPi, line.ik_method);
    report.json = {{"length", line.path.length},
                   {"angle", line.path.angle},
                   {"ik_method", line.ik_method},
                   {"refused", line.refused()}};
    if (line.refused()) {
        std::cout << "  Refused, " << line_refusal_name(line.refusal) << ": " << line.message
                  << '\n';
        report.json["refusal"] = line_refusal_name(line.refusal);
        report.json["refused_sample"] = line.refused_sample;
        report.json["refused_s"] = line.refused_s;
        report.json["message"] = line.message;
        return report;
    }
    report.planned = true;
    const SampledTrajectory& frames = line.joints;
    const int nf = static_cast<int>(frames.t.size());
    if (line.setting_joint >= 0)
        std::cout << fmt::format("  T = {:.4f} s, set by joint {} reaching its {} at one sample.\n",
                                 line.T, joint_label(robot, line.setting_joint),
                                 line.setting_limit);
    else
        std::cout << "  The goal is the start pose: nothing moves, T = 0.\n";
    std::cout << "  ends at " << format_joint_values(robot, frames.Q.col(nf - 1)) << '\n';
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < n; ++i)
        rows.push_back({joint_label(robot, i), show(robot, i, frames.Q.row(i).minCoeff()),
                        show(robot, i, frames.Q.row(i).maxCoeff()),
                        fmt::format("{:.6f}", line.velocity_ratio[i]),
                        fmt::format("{:.6f}", line.acceleration_ratio[i])});
    print_table({"joint", "lowest q", "highest q", "max |q̇|/v_max", "max |q̈|/(a or d)"}, rows);
    for (int k = 0; k < nf; ++k) {
        const TwinMotion motion =
            twin.calc_motion(frames.Q.col(k), frames.Qd.col(k), frames.Qdd.col(k));
        const Eigen::Matrix4d expected = make_line_pose(line.path, line.s[k]);
        report.tcp_gap = std::max(report.tcp_gap, (motion.X_GT - expected).cwiseAbs().maxCoeff());
        const Eigen::Vector3d v = line.path.dP_ds * line.s_dot[k];
        const Eigen::Vector3d w = line.path.omega_ds * line.s_dot[k];
        report.velocity_gap =
            std::max({report.velocity_gap, (motion.v_GT - v).cwiseAbs().maxCoeff(),
                      (motion.bodies[n].w_GB - w).cwiseAbs().maxCoeff()});
    }
    report.worst_ratio =
        std::max(line.velocity_ratio.maxCoeff(), line.acceleration_ratio.maxCoeff());
    if (line.setting_joint >= 0)
        report.setting_ratio = std::max(line.velocity_ratio[line.setting_joint],
                                        line.acceleration_ratio[line.setting_joint]);
    report.json.update({{"T", line.T},
                        {"setting_joint", line.setting_joint + 1},
                        {"setting_limit", line.setting_limit},
                        {"q_final", to_json_array(frames.Q.col(nf - 1))},
                        {"max_velocity_ratio", to_json_array(line.velocity_ratio)},
                        {"max_acceleration_ratio", to_json_array(line.acceleration_ratio)},
                        {"simbody_pose_max_abs_diff", report.tcp_gap},
                        {"simbody_velocity_max_abs_diff", report.velocity_gap}});
    outputs.joint_plots(robot, stem + "_Q", "Lesson 5: " + title + ", joint positions", frames.t,
                        frames.Q, "q", JointQuantity::Position);
    outputs.joint_plots(robot, stem + "_Qd", "Lesson 5: " + title + ", joint velocities", frames.t,
                        frames.Qd, "qd", JointQuantity::Velocity);
    return report;
}

nlohmann::json step_tool_on_straight_line(const Robot& robot, ProfileKind kind,
                                          const LessonMotion& motion, const Eigen::Matrix4d& goal,
                                          int nf, const SimbodyTwin& twin, Outputs& outputs,
                                          CrossCheckTable& checks) {
    print_paragraph(
        "Beyond the course: the tool on a straight line, P(s) = (1 − s)·P_A + s·P_B, turning "
        "from R_A to R_B about one fixed axis (slerp), with s = σ(t/T) following the same law "
        "(the trapezoid with ramps of T/3). At every frame the inverse kinematics gives the "
        "joints (the solution nearest to the previous frame), q̇ = J⁻¹(θu, P_B − P_A)·ṡ and "
        "q̈ = J⁻¹((θu, P_B − P_A)·s̈ − J̇q̇); T is the shortest time that keeps every joint within "
        "its v_max and a_max (d_max while slowing down) at every frame. A line that leaves the "
        "workspace or crosses a singularity is refused at the first frame where it does.");
    CartesianLineOptions options;
    options.samples = nf;
    const CartesianLine direct = plan_cartesian_line(robot, kind, motion.q_initial, goal, options);
    LineReport first = report_line(robot, twin, direct, "From Qin's tool pose to the goal",
                                   "cartesian_line", outputs);
    nlohmann::json json = {{"from_q_initial", first.json}};
    std::vector<LineReport> planned;
    if (first.planned) planned.push_back(first);
    if (direct.refused()) {
        print_paragraph(
            "The joint-space motion is bound to no path: each joint goes its own way "
            "and the tool sweeps round the robot. A straight line between the same "
            "two poses must be followed frame by frame, and this one cannot be. The "
            "second half of the trip as a straight line:");
        const PlannedState half = evaluate_plan(motion.plan, 0.5 * motion.plan.T);
        const CartesianLine second = plan_cartesian_line(robot, kind, half.q, goal, options);
        LineReport report = report_line(robot, twin, second,
                                        "From the joint-space motion's pose at T/2 to the goal",
                                        "cartesian_line_second_half", outputs);
        json["from_half_way"] = report.json;
        if (report.planned) planned.push_back(report);
    }
    for (const LineReport& report : planned) {
        checks.add("straight line: Simbody X_GT along the frames",
                   "the line's pose P(s), slerp R(s)", report.tcp_gap, kPoseTol);
        checks.add("straight line: Simbody v_GT and ω", "(P_B − P_A)·ṡ and θu·ṡ",
                   report.velocity_gap, kPoseTol);
        checks.add("straight line: every joint's peak ratio − 1 (if > 0)", "v_max, a_max, d_max",
                   std::max(0.0, report.worst_ratio - 1.0), kTrajectoryLimitTol);
        if (report.setting_ratio)
            checks.add("straight line: the setting joint's ratio", "1",
                       std::abs(*report.setting_ratio - 1.0), kTrajectorySettingTol);
    }
    return json;
}

// The straight line's goal: the goal pose, or the tool pose at --q-final, or the worked example's.
Eigen::Matrix4d make_line_goal(const Robot& robot, const MotionValues& typed) {
    if (typed.goal_pose) return *typed.goal_pose;
    if (typed.q_final) return compute_forward_kinematics(robot, *typed.q_final).M_0_t.to_matrix();
    return worked_example_goal_pose();
}

// ---- Step 9: the Simbody twin driven along the motion, and the limits --------------------------

// Each joint's plan, column by column (for the checks and the JSON).
struct PlanColumns {
    Eigen::VectorXd T_joint, V_r, A_r, D_r, velocity_ratio, acceleration_ratio;
    nlohmann::json cases = nlohmann::json::array();
};

PlanColumns make_plan_columns(const SynchronisedPlan& plan) {
    const int n = static_cast<int>(plan.joints.size());
    PlanColumns columns{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n),
                        Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    for (int i = 0; i < n; ++i) {
        const JointPlan& joint = plan.joints[i];
        columns.T_joint[i] = joint.T_min;
        columns.V_r[i] = joint.V_r;
        columns.A_r[i] = joint.A_r;
        columns.D_r[i] = joint.D_r;
        columns.velocity_ratio[i] = joint.velocity_ratio;
        columns.acceleration_ratio[i] = joint.acceleration_ratio;
        columns.cases.push_back(timing_case_name(joint.timing_case));
    }
    return columns;
}

TwinMotionGaps step_twin_and_limits(const Robot& robot, const SimbodyTwin& twin,
                                    const LessonMotion& motion, const SampledMotion& sampled,
                                    CrossCheckTable& checks) {
    print_paragraph(
        "At every frame the twin is set to (q, q̇) and asked for its tool frame X_GT and "
        "the velocity of the tool point v_GT; ours are M0t by forward kinematics and "
        "Ṗ = W0t·P from the velocity matrices.");
    const SampledTrajectory& samples = sampled.samples;
    const int frames = static_cast<int>(samples.t.size());
    const TwinMotionGaps gaps = compare_motion_with_twin(robot, twin, samples);
    const SynchronisedPlan& plan = motion.plan;
    const PlanColumns columns = make_plan_columns(plan);
    const double worst_ratio =
        std::max(columns.velocity_ratio.maxCoeff(), columns.acceleration_ratio.maxCoeff());
    const double sampled_excess =
        std::max((sampled.sampled.velocity - columns.velocity_ratio).maxCoeff(),
                 (sampled.sampled.acceleration - columns.acceleration_ratio).maxCoeff());
    const double end_gap = (samples.Q.col(frames - 1) - motion.q_final).cwiseAbs().maxCoeff();
    checks.add(fmt::format("TCP position at {} frames", frames), "Simbody X_GT origin",
               gaps.position, kKinematicsTol);
    checks.add("tool frame M0t", "Simbody X_GT", gaps.frame, kKinematicsTol);
    checks.add("TCP velocity Ṗ = W0t·P", "Simbody v_GT", gaps.velocity, kKinematicsTol);
    checks.add("tool angular velocity ω of W0n", "Simbody w_GB of link n", gaps.angular_velocity,
               kKinematicsTol);
    checks.add("every joint's peak ratio − 1 (if > 0)", "v_max, a_max, d_max",
               std::max(0.0, worst_ratio - 1.0), kTrajectoryLimitTol);
    if (plan.setting_joint >= 0)
        checks.add(fmt::format("joint {}'s ratio (it sets T)", plan.setting_joint + 1), "1",
                   std::abs(std::max(columns.velocity_ratio[plan.setting_joint],
                                     columns.acceleration_ratio[plan.setting_joint]) -
                            1.0),
                   kTrajectorySettingTol);
    checks.add("peak ratios on the frames − exact peaks (if > 0)", "each law's exact peaks",
               std::max(0.0, sampled_excess), kTrajectoryExactTol);
    checks.add("Q at the last frame", "the goal configuration", end_gap, 0.0);
    checks.print("");
    return gaps;
}

// ---- the JSON ----------------------------------------------------------------------------------

// What the steps found, for the JSON.
struct Findings {
    nlohmann::json trapezoid_cases, all_profiles, course_notes, cartesian, symbolic_laws;
    SampledMotion sampled;
    TrajectoryFiles files;
    TwinMotionGaps gaps;
};

nlohmann::json make_lesson_json(const Robot& robot, const MotionValues& typed,
                                const LessonMotion& motion, const Findings& found,
                                const Outputs& outputs, const CrossCheckTable& checks) {
    const SynchronisedPlan& plan = motion.plan;
    const PlanColumns columns = make_plan_columns(plan);
    return {{"lesson", "lesson05_trajectory"},
            {"robot", robot.name},
            {"units", "SI: rad, m, s"},
            {"profile", profile_kind_name(typed.profile)},
            {"frames", typed.frames},
            {"q_initial", to_json_array(motion.q_initial)},
            {"q_final", to_json_array(motion.q_final)},
            {"q_final_origin", motion.q_final_origin},
            {"T_joint", to_json_array(columns.T_joint)},
            {"T", plan.T},
            {"setting_joint", plan.setting_joint + 1},
            {"V_r", to_json_array(columns.V_r)},
            {"A_r", to_json_array(columns.A_r)},
            {"D_r", to_json_array(columns.D_r)},
            {"case", columns.cases},
            {"max_velocity_ratio", to_json_array(columns.velocity_ratio)},
            {"max_acceleration_ratio", to_json_array(columns.acceleration_ratio)},
            {"sampled_velocity_ratio", to_json_array(found.sampled.sampled.velocity)},
            {"sampled_acceleration_ratio", to_json_array(found.sampled.sampled.acceleration)},
            {"simbody_tcp_max_abs_diff", std::max(found.gaps.position, found.gaps.velocity)},
            {"simbody_tcp_position_max_abs_diff", found.gaps.position},
            {"simbody_tcp_velocity_max_abs_diff", found.gaps.velocity},
            {"simbody_tool_frame_max_abs_diff", found.gaps.frame},
            {"trapezoid_cases", found.trapezoid_cases},
            {"all_profiles", found.all_profiles},
            {"course_notes_part4", found.course_notes},
            {"mat_file", found.files.mat_path},
            {"csv_file", found.files.csv_path},
            {"figures", outputs.figures},
            {"cross_checks", checks.to_json()},
            {"all_passed", checks.all_passed()}};
}

// ---- the lesson --------------------------------------------------------------------------------

int run(LessonCli& cli, const Robot& robot, const MotionValues& typed, bool cartesian) {
    const LessonMotion motion = plan_lesson_motion(robot, typed);
    const ProfileKind kind = typed.profile;
    Outputs outputs{cli};
    CrossCheckTable checks;
    Findings found;
    Chapter chapter(
        "Lesson 5 — Trajectory planning: the trapezoid's three cases, polynomial laws, "
        "synchronisation",
        fmt::format("Robot '{}' ({} joints), {} profile, {} frames", robot.name, robot.dof(),
                    profile_kind_name(kind), typed.frames));
    chapter.step("One joint, the trapezoidal velocity profile's three cases");
    found.trapezoid_cases = step_trapezoid_cases(robot, typed.frames, outputs, checks);
    chapter.step("The worked example: from Qin to the goal");
    step_goal_of_motion(robot, motion);
    chapter.step(fmt::format("Each joint's minimum time T_i ({} law)", profile_kind_name(kind)));
    step_minimum_times(robot, kind, motion);
    chapter.step("The laws s(τ) and their derivatives, symbolically");
    found.symbolic_laws = step_symbolic_laws();
    chapter.step("All joints synchronised to T: the reached V_r, A_r and the peak ratios");
    found.sampled = step_synchronise(robot, kind, motion.plan, typed.frames);
    chapter.step("Sampled on frames: Q, Qd, Qdd, and Trajectory.mat");
    found.files = step_sampled_frames(robot, kind, motion.plan, found.sampled.samples, outputs);
    chapter.step("The same motion with every law");
    found.all_profiles = step_every_law(robot, motion);
    chapter.step("The course notes, Part 4: the printed formulas");
    found.course_notes = print_course_notes_part4();
    const SimbodyTwin twin(robot);
    if (cartesian) {
        chapter.step("Beyond the course: the tool on a straight line");
        found.cartesian = step_tool_on_straight_line(
            robot, kind, motion, make_line_goal(robot, typed), typed.frames, twin, outputs, checks);
    }
    chapter.step("Cross-checks: the Simbody twin driven along the motion, and the limits");
    found.gaps = step_twin_and_limits(robot, twin, motion, found.sampled, checks);
    chapter.take_away(
        "Every law is q(t) = Qin + DQ·s(t/T): the shape s sets the peak constants c_v and c_a, "
        "the joint's limits then set the shortest T. The trapezoid reaches its cruise speed only "
        "when the move is longer than S_lim; otherwise it is a triangle. The slowest joint "
        "sets T for all, and the others are stretched to end with it, which lowers their "
        "peaks: synchronised joints start and stop together.");
    nlohmann::json json = make_lesson_json(robot, typed, motion, found, outputs, checks);
    if (cartesian) json["cartesian"] = found.cartesian;
    json.update(found.symbolic_laws);
    cli.write_json(json);
    return checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli("lesson05_trajectory",
                  "Lesson 5: trajectory planning — the trapezoid's three cases, the polynomial, "
                  "asymmetric and cycloidal laws, synchronisation, Trajectory.mat; checked on "
                  "Simbody.");
    MotionOptionChoice choice;
    choice.q_final = true;
    choice.pose = true;
    choice.profile = true;
    choice.frames = true;
    choice.default_frames = 501;
    choice.frames_help = "Frames along the motion";
    const MotionOptions motion_options(cli, choice);
    bool cartesian = false;
    cli.app().add_flag("--cartesian", cartesian,
                       "Also move the tool on a straight line to the goal (beyond the course)");
    return cli.run(argc, argv, [&](const Robot& robot) {
        return run(cli, robot, motion_options.read(robot), cartesian);
    });
}
