// SPDX-License-Identifier: MIT
// Lesson 2 — Inverse kinematics by Paul's method: all four solutions (course notes Part 2).
//
// What you learn: how the goal pose of the tool is turned back into joint values. Removing the
// tool offset gives the pose of frame 6 and the wrist centre, where the wrist's three axes meet;
// its height gives q2, its distance from the column and its direction give q3 and q1 (twice: with
// a positive radius, or with the base turned by 180° and a negative one); the wrist's rotation
// R36 = R03⁻¹ R06 then gives q4, q5, q6 (twice again: the two branches of q5). Each of the four
// solutions is checked by forward kinematics, against the joint ranges, and on the Simbody twin.
// The picture, output/lesson02_inverse_kinematics/ik_solutions.png, shows the four solutions side
// by side (NS1..NS4, inadmissible ones greyed), each reaching the same tool frame, the wrist
// enlarged in an inset where the wrist branches differ. A robot outside every closed-form family
// is solved numerically, from the current configuration and then from several starts, which list
// the distinct solutions found and how many (ik_search_solutions.png tiles them).
//
// Run: lesson02_inverse_kinematics [--pose x y z a b c --euler XYZ|ZXZ|ZYZ | --matrix m11 .. m44]
//      [--q V1 .. V6] [--robot FILE] [--json FILE] [--output DIR] [--no-figures]
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "io/course_units.hpp"
#include "io/pose_input.hpp"
#include "kinematics/arm_configuration.hpp"
#include "kinematics/closed_form_inverse_kinematics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/joint_distance.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/course_notes_part2.hpp"
#include "lesson/cross_check.hpp"
#include "lesson/json_values.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/lesson_pictures.hpp"
#include "lesson/motion_options.hpp"
#include "lesson/narration.hpp"
#include "lesson/symbolic_forms.hpp"
#include "math/euler_angles.hpp"
#include "math/homogeneous.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "simbody/simbody_twin.hpp"
#include "symbolic/symbolic_jacobian.hpp"
#include "symbolic/symbolic_wrist.hpp"
#include "velocity/numerical_inverse_kinematics.hpp"

namespace {

using namespace robomech;

std::string show_value(const Robot& robot, int i, double value) {
    const JointType type = robot.joints[i].dh.type;
    return fmt::format("{:.4f}{}", to_course_units(type, value), course_unit(type));
}

std::string describe_admissibility(const IkSolution& solution) {
    std::string text = solution.admissible ? "yes" : "no: q";
    for (std::size_t v = 0; v < solution.violations.size(); ++v)
        text += (v ? ", q" : "") + std::to_string(solution.violations[v].joint);
    return text;
}

// Up to four solutions side by side, as the notes print NS1..NS4; more, one row each, the units
// in the header and the chosen one starred, so that eight rows of six joints fit 96 columns.
// `labels`: a name per solution (the toolbox's letters), or none.
void print_solution_table(const Robot& robot, const std::vector<IkSolution>& solutions, int nearest,
                          const std::vector<std::string>& labels = {}) {
    const auto name = [&](std::size_t k) {
        return fmt::format("NS{}{}", k + 1, static_cast<int>(k) == nearest ? " (chosen)" : "");
    };
    std::vector<std::vector<std::string>> rows;
    if (solutions.size() > 4) {
        std::vector<std::string> header = {""};
        for (int i = 0; i < robot.dof(); ++i)
            header.push_back(fmt::format("q{} ({})", i + 1, course_unit(robot.joints[i].dh.type)));
        header.insert(header.end(), {"admissible", "pose error"});
        for (std::size_t k = 0; k < solutions.size(); ++k) {
            std::vector<std::string> row = {fmt::format("NS{}{}{}", k + 1,
                                                        labels.empty() ? "" : " " + labels[k],
                                                        static_cast<int>(k) == nearest ? "*" : "")};
            for (int i = 0; i < robot.dof(); ++i)
                row.push_back(fmt::format(
                    "{:.4f}", to_course_units(robot.joints[i].dh.type, solutions[k].q[i])));
            row.insert(row.end(), {describe_admissibility(solutions[k]),
                                   fmt::format("{:.1e}", solutions[k].pose_error)});
            rows.push_back(row);
        }
        print_table(header, rows);
        if (nearest >= 0) std::cout << fmt::format("* NS{}, chosen\n", nearest + 1);
        return;
    }
    std::vector<std::string> header = {""};
    for (std::size_t k = 0; k < solutions.size(); ++k) header.push_back(name(k));
    for (int i = 0; i < robot.dof(); ++i) {
        std::vector<std::string> row = {fmt::format("q{}", i + 1)};
        for (const auto& solution : solutions) row.push_back(show_value(robot, i, solution.q[i]));
        rows.push_back(row);
    }
    std::vector<std::string> admissible = {"admissible"}, error = {"pose error"};
    for (const auto& solution : solutions) {
        admissible.push_back(describe_admissibility(solution));
        error.push_back(fmt::format("{:.1e}", solution.pose_error));
    }
    rows.push_back(admissible);
    rows.push_back(error);
    if (!labels.empty())
        rows.push_back([&] {
            std::vector<std::string> row = {"toolbox"};
            row.insert(row.end(), labels.begin(), labels.end());
            return row;
        }());
    print_table(header, rows);
}

// The Robotics Toolbox's letters (l/r, u/d, n/f, as its ikine_a takes them) for each solution of
// a PUMA-type arm found by the spherical-wrist closed form; none for any other robot.
std::vector<std::string> toolbox_configuration_labels(const Robot& robot,
                                                      const ClosedFormIkResult& result) {
    if (result.family.family != IkFamily::SphericalWrist) return {};
    std::vector<std::string> labels;
    try {
        for (const IkSolution& solution : result.solutions)
            labels.push_back(to_arm_configuration(robot, solution.q).to_string());
    } catch (const InputError&) {
        return {};  // not six revolute joints in the standard convention
    }
    return labels;
}

// The tool pose the solution reaches on the Simbody twin, against the goal: max abs difference.
double simbody_tool_pose_error(const SimbodyTwin& twin, const Eigen::VectorXd& q,
                               const Eigen::Matrix4d& goal) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    return (twin.calc_motion(q, zero, zero).X_GT - goal).cwiseAbs().maxCoeff();
}

// A robot outside the closed form's family: damped least squares from the current configuration.
NumericalIkResult step_numerical_solution(Chapter& chapter, const Robot& robot,
                                          const Eigen::Matrix4d& goal,
                                          const Eigen::VectorXd& q_current,
                                          const std::string& mismatch) {
    chapter.step("Paul's closed form does not apply: numerical inverse kinematics");
    print_paragraph(
        "Paul's method is written for the course robot's family (R-P-P with a "
        "spherical wrist), and the other closed forms (spherical wrist, three parallel axes, "
        "SCARA) do not fit this robot either: " +
        mismatch +
        ". The goal is solved numerically instead: damped least squares on the tool "
        "Jacobian, q ← q + Jᵀ(J Jᵀ + λ²1)⁻¹ e, starting from the current configuration, "
        "inside the joint ranges.");
    print_matrix("M0t goal", goal);
    const NumericalIkResult result = solve_numerical_inverse_kinematics(robot, goal, q_current);
    std::cout << fmt::format("{} after {} iterations ({} restarts): pose error {:.2e}\n",
                             result.converged ? "Converged" : "Did NOT converge", result.iterations,
                             result.restarts_used, result.solution.pose_error);
    std::cout << "q = " << format_joint_values(robot, result.solution.q) << '\n';
    return result;
}

// Descents from several starts (the current configuration, then a seeded spread over the
// ranges): the distinct solutions they reach, and how many.
NumericalIkSearchResult step_several_starts(Chapter& chapter, const Robot& robot,
                                            const Eigen::Matrix4d& goal,
                                            const Eigen::VectorXd& q_current) {
    const NumericalIkSearchResult search =
        search_numerical_inverse_kinematics(robot, goal, q_current);
    chapter.step("Several starts: the distinct solutions the search finds");
    print_paragraph(fmt::format(
        "One descent finds the solution near its start. The same descent run from {} starts "
        "(the current configuration, then a fixed spread over the joint ranges) converged {} "
        "times; kept are the descents that reproduce the goal to {:.0e}, once each (revolute "
        "joints modulo 360°).",
        search.starts, search.converged_descents, kPoseTol));
    std::cout << fmt::format("Found {} distinct solution{}.\n", search.solutions.size(),
                             search.solutions.size() == 1 ? "" : "s");
    if (!search.solutions.empty())
        print_solution_table(robot, search.solutions,
                             choose_nearest_admissible(robot, search.solutions, q_current));
    print_paragraph(
        "A count found by a search is a lower bound: a closed form lists every solution, a "
        "search only those its starts lead to.");
    return search;
}

// What the numerical search solved, in symbols: the tool pose M0t(q) written in Ci, Si, set
// equal to the goal — the equations a closed form would solve by hand, here too many or too
// coupled for Paul's steps. Returns "symbolic" / "symbolic_latex" for the JSON (empty beyond
// symbolic::kMaxPrintedJoints joints).
nlohmann::json step_equations_solved(Chapter& chapter, const Robot& robot) {
    if (!prints_symbolic_forms(robot)) return nlohmann::json::object();
    chapter.step("The equations it solved, in symbols: M0t(q) = M0t goal");
    const symbolic::SymbolicChainPoses chain =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    SymbolicForms forms(chain.symbols);
    print_paragraph("In the robot's symbols (" + forms.describe_symbols() +
                    "), each entry of M0t(q) must equal the goal's; the search above solved "
                    "them numerically.");
    forms.print("M0t", chain.M_0_t);
    return forms.to_json();
}

struct NumericalCrossCheck {
    CrossCheckTable checks;
    double simbody_pose_error = 0.0;
    std::vector<double> search_simbody_pose_errors;  // per distinct solution of the search
};

NumericalCrossCheck step_numerical_cross_check(Chapter& chapter, const Robot& robot,
                                               const Eigen::Matrix4d& goal,
                                               const NumericalIkResult& result,
                                               const NumericalIkSearchResult& search) {
    chapter.step("Cross-check on the Simbody twin");
    NumericalCrossCheck cross_check;
    const SimbodyTwin twin(robot);
    cross_check.simbody_pose_error = simbody_tool_pose_error(twin, result.solution.q, goal);
    cross_check.checks.add("numerical solution: X_GT(q) - goal", "Simbody tool frame",
                           cross_check.simbody_pose_error, kPoseTol);
    for (std::size_t k = 0; k < search.solutions.size(); ++k) {
        cross_check.search_simbody_pose_errors.push_back(
            simbody_tool_pose_error(twin, search.solutions[k].q, goal));
        cross_check.checks.add(fmt::format("search solution NS{}: X_GT(q) - goal", k + 1),
                               "Simbody tool frame", cross_check.search_simbody_pose_errors[k],
                               kPoseTol);
    }
    cross_check.checks.print("");
    return cross_check;
}

nlohmann::json draw_numerical_search_picture(const LessonCli& cli, const Robot& robot,
                                             const Eigen::VectorXd& q_current,
                                             const NumericalIkResult& result,
                                             const NumericalIkSearchResult& search,
                                             const Eigen::Matrix4d& goal) {
    nlohmann::json figures = nlohmann::json::array();
    if (!cli.figures_enabled()) return figures;
    const std::string picture = cli.output_folder() + "/ik_solutions.png";
    write_numerical_ik_picture(robot, q_current, result, goal, picture);
    print_paragraph("\nPicture: " + picture +
                    " (where the search started, greyed, and what it found; the goal frame as "
                    "arrows)");
    figures.push_back(picture);
    if (search.solutions.empty()) return figures;
    const std::string tiled = cli.output_folder() + "/ik_search_solutions.png";
    write_ik_solutions_picture(robot, search.solutions,
                               choose_nearest_admissible(robot, search.solutions, q_current), goal,
                               tiled);
    print_paragraph("Picture: " + tiled + " (every distinct solution the starts found)");
    figures.push_back(tiled);
    return figures;
}

// The search's distinct solutions for the JSON, SI units.
nlohmann::json to_search_json(const NumericalIkSearchResult& search,
                              const NumericalCrossCheck& cross_check) {
    nlohmann::json solutions = nlohmann::json::array();
    for (std::size_t k = 0; k < search.solutions.size(); ++k)
        solutions.push_back({{"q", to_json_array(search.solutions[k].q)},
                             {"admissible", search.solutions[k].admissible},
                             {"pose_error", search.solutions[k].pose_error},
                             {"simbody_pose_error", cross_check.search_simbody_pose_errors[k]}});
    return {{"starts", search.starts},
            {"converged_descents", search.converged_descents},
            {"count", search.solutions.size()},
            {"solutions", solutions}};
}

void write_numerical_json(const LessonCli& cli, const Robot& robot, const Eigen::Matrix4d& goal,
                          const NumericalIkResult& result, const NumericalIkSearchResult& search,
                          const NumericalCrossCheck& cross_check, const nlohmann::json& figures,
                          const nlohmann::json& symbolic) {
    nlohmann::json document = {{"lesson", "lesson02_inverse_kinematics"},
                               {"robot", robot.name},
                               {"units", "SI: rad, m"},
                               {"method", "numerical (damped least squares)"},
                               {"goal", to_json_rows(goal)},
                               {"converged", result.converged},
                               {"solutions",
                                {{{"q", to_json_array(result.solution.q)},
                                  {"admissible", result.solution.admissible},
                                  {"pose_error", result.solution.pose_error},
                                  {"simbody_pose_error", cross_check.simbody_pose_error},
                                  {"singular", false}}}},
                               {"nearest", result.converged && result.solution.admissible ? 0 : -1},
                               {"search", to_search_json(search, cross_check)},
                               {"figures", figures},
                               {"cross_checks", cross_check.checks.to_json()},
                               {"all_passed", cross_check.checks.all_passed()}};
    document.update(symbolic);
    cli.write_json(document);
}

// The outline for a robot outside Paul's family.
int run_numerical(Chapter& chapter, const LessonCli& cli, const Robot& robot,
                  const Eigen::Matrix4d& goal, const Eigen::VectorXd& q_current,
                  const std::string& mismatch) {
    const NumericalIkResult result =
        step_numerical_solution(chapter, robot, goal, q_current, mismatch);
    const NumericalIkSearchResult search = step_several_starts(chapter, robot, goal, q_current);
    const nlohmann::json symbolic = step_equations_solved(chapter, robot);
    const NumericalCrossCheck cross_check =
        step_numerical_cross_check(chapter, robot, goal, result, search);
    const nlohmann::json figures =
        draw_numerical_search_picture(cli, robot, q_current, result, search, goal);
    chapter.take_away(
        "Without a closed form, a numerical search walks the Jacobian from the current "
        "configuration to the goal: it finds one solution, the one near where it starts. Run "
        "from several starts it finds others, but how many it finds is not how many there are. "
        "A converged search is checked like a closed form, by putting its joints back through "
        "the forward kinematics.");
    write_numerical_json(cli, robot, goal, result, search, cross_check, figures, symbolic);
    if (!result.converged)
        throw InputError("the numerical inverse kinematics found no configuration for the goal (" +
                         result.reason + ")");
    return cross_check.checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

// The goal from --matrix, from --pose with --euler (read by the shared motion options), or the
// worked example's (course robot only).
Eigen::Matrix4d read_goal_pose(const Robot& robot, const std::optional<Eigen::Matrix4d>& pose,
                               const std::vector<std::string>& matrix_text) {
    if (pose && !matrix_text.empty())
        throw InputError("--pose and --matrix: give the goal one way, not both");
    if (!pose && matrix_text.empty() && !is_course_robot(robot))
        throw InputError(
            "--pose or --matrix: the worked example's goal is for the course robot; "
            "give a goal pose for '" +
            robot.name + "'");
    if (!matrix_text.empty()) return parse_pose_matrix(matrix_text, "--matrix");
    if (pose) return *pose;
    return worked_example_goal_pose();
}

// Step 1: the goal, and the configuration the robot is in now.
void step_goal_pose(Chapter& chapter, const Robot& robot, const Eigen::Matrix4d& goal,
                    const Eigen::VectorXd& q_current) {
    chapter.step("The goal pose of the tool, M0t");
    print_matrix("M0t", goal);
    const EulerAngles goal_euler =
        to_euler_angles(EulerConvention::XYZ, goal.topLeftCorner<3, 3>());
    std::cout << fmt::format("Euler XYZ of the goal: ({:.4f}°, {:.4f}°, {:.4f}°)\n",
                             goal_euler.branch_1[0] * kDegreesPerRadian,
                             goal_euler.branch_1[1] * kDegreesPerRadian,
                             goal_euler.branch_1[2] * kDegreesPerRadian);
    print_paragraph(
        "Current configuration (decides the free joints at a singularity, and which solution "
        "the motion takes): " +
        format_joint_values(robot, q_current));
}

// Step 2: remove the tool, which leaves the last frame and the wrist centre.
void step_remove_tool(Chapter& chapter, const Robot& robot, const PaulIkResult& result) {
    const PaulSteps& steps = result.steps;
    chapter.step("Remove the tool: M06 = M0t · M6t⁻¹ and the wrist centre");
    print_matrix("M6t", robot.M_n_t.to_matrix());
    print_matrix("M06", steps.M_0_n);
    print_paragraph(fmt::format(
        "Wrist centre Pw = ({:.4f}, {:.4f}, {:.4f}) m: radius r = sqrt(x² + y²) = {:.4f} m, "
        "height z = {:.4f} m",
        steps.wrist_centre.x(), steps.wrist_centre.y(), steps.wrist_centre.z(), steps.radius,
        steps.height));
    if (result.on_base_axis)
        std::cout << "The wrist centre lies on Z0: q1 is free and keeps its current value.\n";
}

// Step 3: the arm, both branches of the radius. h and w in the notes' meaning: the carriage
// height d2 = q2 + d2(0) and the signed arm length d3 = q3 + d3(0).
void step_arm_joints(Chapter& chapter, const Robot& robot, const PaulSteps& steps) {
    chapter.step("q1, q2, q3 from the wrist centre");
    const double d2_at_zero = robot.joints[1].dh.d, d3_at_zero = robot.joints[2].dh.d;
    print_paragraph(fmt::format(
        "Joint 2 lifts the carriage along Z0: the wrist centre's height is h = d2 = q2 + {:.2f} m. "
        "Joint 3 slides the arm radially: its length is w = d3 = q3 + {:.2f} m. So h = z and "
        "w = ±r, while q1 points the arm at the wrist centre: q1 = atan2(y, x) for w = +r, and "
        "atan2(y, x) + 180° for w = -r.",
        d2_at_zero, d3_at_zero));
    for (const PaulArmBranch& arm : steps.arm)
        std::cout << fmt::format(
            "  {} radius: q1 = {:.4f}°, q2 = {:.4f} - {:.2f} = {:.4f} m,\n"
            "                   q3 = {}{:.4f} - {:.2f} = {:.4f} m\n",
            arm.radius_sign > 0 ? "positive" : "negative", arm.q_arm[0] * kDegreesPerRadian,
            steps.height, d2_at_zero, arm.q_arm[1], arm.radius_sign > 0 ? "" : "-", steps.radius,
            d3_at_zero, arm.q_arm[2]);
}

// Step 4: the wrist, from the rotation the arm leaves to it.
void step_wrist_joints(Chapter& chapter, const PaulIkResult& result) {
    chapter.step("q4, q5, q6 from R36 = R03⁻¹ R06");
    print_paragraph(
        "With q1, q2, q3 known, R03 is known, and what the wrist must still turn is "
        "R36 = R03⁻¹ R06 = R03ᵀ R06. For this wrist R36 = Rz(θ4) Ry(-θ5) Rz(-θ6) Rx(180° + α6): "
        "ZYZ Euler angles, with θ4 = q4 + 270° and θ5 = q5 + 90° from the DH table, and two "
        "branches (θ5 and -θ5).");
    for (const PaulArmBranch& arm : result.steps.arm) {
        std::cout << (arm.radius_sign > 0 ? "Positive radius:\n" : "Negative radius:\n");
        print_matrix("R03⁻¹", arm.R_0_3.transpose());
        print_matrix("R36", arm.R_3_6);
    }
    if (result.wrist_singular)
        std::cout << "The wrist is singular (q5 = ±90°: joints 4 and 6 aligned): only q4 ± q6 is "
                     "defined; q4 keeps its current value and q6 takes the rest.\n";
}

// The wrist centre (frame 5's origin) in symbols, and how the arm's joints follow from it.
void print_symbolic_wrist_centre(const Robot& robot, const symbolic::SymbolicChainPoses& chain,
                                 SymbolicForms& forms) {
    GiNaC::matrix P_w(3, 1);
    for (unsigned r = 0; r < 3; ++r) P_w(r, 0) = chain.M_0[5](r, 3);
    forms.print("Pw", P_w);
    const bool named = is_course_robot(robot);
    const std::string h = named ? "h" : "d2", w = named ? "w" : "d3";
    print_paragraph(fmt::format(
        "Pw = (xw, yw, zw) of the goal gives {0} = zw and {1} = ±√(xw² + yw²): q1 = atan2(yw, xw) "
        "with {1} = +√(xw² + yw²), or q1 = atan2(yw, xw) + 180° with {1} = -√(xw² + yw²); then "
        "q2 = {0} - {2:.2f} m and q3 = {1} - {3:.2f} m.",
        h, w, robot.joints[1].dh.d, robot.joints[2].dh.d));
}

// "C5" when the wrist's column and row share cos q5 (the course robot's), "S5" for sin q5.
std::string shared_factor_name(const symbolic::SymbolicWristSolution& wrist,
                               int first_wrist_joint) {
    return fmt::format("{}{}", wrist.middle_entry.sine ? "C" : "S",
                       first_wrist_joint + wrist.middle + 1);
}

// The notes' two distinct columns in the lesson's numbering: their NS1 = NS3 is the +r arm with
// -√ (the factor negative), their NS2 = NS4 the -r arm with +√.
void print_notes_column_order(const std::vector<int>& arm_of, const std::vector<int>& branch_of) {
    std::string notes_1 = "?", notes_2 = "?";
    for (std::size_t k = 0; k < arm_of.size(); ++k) {
        if (arm_of[k] == 0 && branch_of[k] == 1) notes_1 = fmt::format("NS{}", k + 1);
        if (arm_of[k] == 1 && branch_of[k] == 0) notes_2 = fmt::format("NS{}", k + 1);
    }
    print_paragraph(fmt::format(
        "The notes' columns in the lesson's order: their NS1 and NS3 (the same formulas: +r, "
        "-√) are the lesson's {}, their NS2 and NS4 (-r, +√) the lesson's {}; the lesson's NS1, "
        "NS2 are +r and NS3, NS4 -r, each with both wrist branches.",
        notes_1, notes_2));
}

// The wrist's atan2 table read off R36, and which branch each of NS1..NS4 is.
nlohmann::json print_symbolic_ik_table(const Robot& robot,
                                       const symbolic::SymbolicWristSolution& wrist,
                                       const PaulIkResult& result) {
    const double d3_at_zero = robot.joints[2].dh.d;
    const std::string arm_text[2] = {
        fmt::format("q1 = atan2(yw, xw), q3 = √(xw² + yw²) - {:.2f} m", d3_at_zero),
        fmt::format("q1 = atan2(yw, xw) + 180°, q3 = -√(xw² + yw²) - {:.2f} m", d3_at_zero)};
    std::cout << "Arm +r: " << arm_text[0] << "\nArm -r: " << arm_text[1] << '\n';
    const std::string factor_name = shared_factor_name(wrist, 3);
    for (int branch = 0; branch < 2; ++branch) {
        std::cout << fmt::format("Wrist branch {} ({} {} 0):\n", branch + 1, factor_name,
                                 branch == 0 ? ">" : "<");
        for (const std::string& formula : wrist.formulas[branch])
            std::cout << "  " << formula << '\n';
    }
    std::vector<std::string> header = {""}, arms = {"arm"}, branches = {"wrist branch"};
    std::vector<int> arm_of, branch_of;
    nlohmann::json table = nlohmann::json::array();
    for (std::size_t k = 0; k < result.solutions.size(); ++k) {
        const double q_middle = result.solutions[k].q[3 + wrist.middle];
        const double factor = wrist.middle_entry.sine ? std::cos(q_middle) : std::sin(q_middle);
        arm_of.push_back(k < 2 ? 0 : 1);
        branch_of.push_back(factor >= 0.0 ? 0 : 1);
        header.push_back(fmt::format("NS{}", k + 1));
        arms.push_back(arm_of.back() == 0 ? "+r" : "-r");
        branches.push_back(fmt::format("{} ({} {} 0)", branch_of.back() + 1, factor_name,
                                       branch_of.back() == 0 ? ">" : "<"));
        table.push_back({{"name", header.back()},
                         {"arm", arm_text[arm_of.back()]},
                         {"wrist", wrist.formulas[branch_of.back()]}});
    }
    print_table(header, {arms, branches});
    print_notes_column_order(arm_of, branch_of);
    return table;
}

// The forms of step 5, printed; the atan2 table as JSON.
nlohmann::json print_symbolic_derivation(const Robot& robot, const PaulIkResult& result,
                                         const symbolic::SymbolicChainPoses& chain,
                                         SymbolicForms& forms) {
    std::cout << forms.describe_symbols() << '\n';
    print_symbolic_wrist_centre(robot, chain, forms);
    const GiNaC::matrix R_0_3 = symbolic::rotation_of(chain.M_0[3]);
    forms.print("R03⁻¹ = R03ᵀ", R_0_3.transpose());
    const GiNaC::matrix R_3_6 =
        symbolic::rotation_of(symbolic::compute_symbolic_relative_pose(robot, chain, 3, 6));
    forms.print("R36", R_3_6);
    const auto wrist = symbolic::find_symbolic_wrist_solution(
        R_3_6, {chain.symbols.q[3], chain.symbols.q[4], chain.symbols.q[5]});
    if (!wrist) {
        std::cout << "R36 has no entry that is ±sin or ±cos of one wrist joint alone: the wrist's "
                     "atan2 table is left to the numbers above.\n";
        return nlohmann::json::array();
    }
    return print_symbolic_ik_table(robot, *wrist, result);
}

// Step 5: the derivation in symbols, as the notes write it (corrected). Returns the JSON's
// "symbolic" and "symbolic_latex" (SymbolicForms) and "symbolic_ik_table".
nlohmann::json step_symbolic_derivation(Chapter& chapter, const Robot& robot,
                                        const PaulIkResult& result) {
    chapter.step("The derivation in symbols: Pw, R03⁻¹, R36 and the atan2 table");
    const symbolic::SymbolicChainPoses chain =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    SymbolicForms forms(chain.symbols);
    const nlohmann::json ik_table = print_symbolic_derivation(robot, result, chain, forms);
    nlohmann::json symbolic = forms.to_json();
    symbolic["symbolic_ik_table"] = ik_table;
    return symbolic;
}

// Step 6: the four solutions, and the one a motion from the current configuration goes to
// (-1 when none is admissible).
int step_four_solutions(Chapter& chapter, const Robot& robot, const PaulIkResult& result,
                        const Eigen::VectorXd& q_current) {
    chapter.step("The four solutions");
    const int nearest = choose_nearest_admissible(robot, result.solutions, q_current);
    print_solution_table(robot, result.solutions, nearest);
    if (nearest >= 0)
        print_paragraph(fmt::format(
            "\nThe motion of lesson 5 goes to NS{}: of the admissible solutions, the one the "
            "slowest joint reaches first from the current configuration.",
            nearest + 1));
    return nearest;
}

// Step 7 (the course robot only): where the notes' hand table gives another answer.
void step_course_hand_table(Chapter& chapter, const Robot& robot, const PaulIkResult& result) {
    chapter.step("The course notes' hand table");
    print_course_notes_part2(robot, result);
    print_course_notes_part2_derivation(robot, result);
}

// How close the numerical solver, started from the current configuration, lands on one of the
// closed form's solutions, in joint values (rad or m): it stops at a pose error of 1e-12, which
// the Jacobian's conditioning may amplify in the joint values.
constexpr double kNumericalMatchesClosedFormTol = 1e-8;

struct ClosedFormCrossCheck {
    CrossCheckTable checks;
    std::vector<double> simbody_pose_errors;  // per solution
};

// Each solution's tool pose by our forward kinematics and on the Simbody twin, two rows each.
ClosedFormCrossCheck check_solutions_on_twin(const Robot& robot, const Eigen::Matrix4d& goal,
                                             const std::vector<IkSolution>& solutions) {
    const SimbodyTwin twin(robot);
    ClosedFormCrossCheck cross_check;
    for (std::size_t k = 0; k < solutions.size(); ++k) {
        const IkSolution& solution = solutions[k];
        const double simbody_error = simbody_tool_pose_error(twin, solution.q, goal);
        cross_check.checks.add(fmt::format("NS{}: FK(q) - goal", k + 1), "our forward kinematics",
                               solution.pose_error, kPoseTol);
        cross_check.checks.add(fmt::format("NS{}: X_GT(q) - goal", k + 1), "Simbody tool frame",
                               simbody_error, kPoseTol);
        cross_check.simbody_pose_errors.push_back(simbody_error);
    }
    return cross_check;
}

// Last step: each solution's tool pose by our forward kinematics and on the Simbody twin, and
// the numerical solver against the closed form.
ClosedFormCrossCheck step_closed_form_cross_check(Chapter& chapter, const Robot& robot,
                                                  const Eigen::Matrix4d& goal,
                                                  const PaulIkResult& result,
                                                  const Eigen::VectorXd& q_current) {
    chapter.step("Cross-check: each solution on the Simbody twin");
    ClosedFormCrossCheck cross_check = check_solutions_on_twin(robot, goal, result.solutions);
    // The numerical solver, started from the current configuration, must land on one of the
    // closed form's solutions. At a singularity those are families (q4 ± q6 at the wrist, q1 on
    // the base axis) whose free joint the closed form takes from the configuration it is given:
    // asked from where the solver landed, it takes it as the solver did. Elsewhere the free
    // joints do not exist and the four solutions are the ones above.
    const NumericalIkResult numerical = solve_numerical_inverse_kinematics(robot, goal, q_current);
    const PaulIkResult closed_form_there =
        solve_paul_inverse_kinematics(robot, goal, numerical.solution.q);
    const double numerical_gap = compute_distance_to_nearest_solution(
        robot, closed_form_there.solutions, numerical.solution.q);
    cross_check.checks.add("numerical IK from the current q", "nearest of NS1..NS4 (joint values)",
                           numerical_gap, kNumericalMatchesClosedFormTol);
    cross_check.checks.print("");
    return cross_check;
}

// The picture: the four solutions side by side.
nlohmann::json draw_ik_solutions_picture(const LessonCli& cli, const Robot& robot,
                                         const Eigen::Matrix4d& goal, const PaulIkResult& result,
                                         int nearest) {
    nlohmann::json figures = nlohmann::json::array();
    if (!cli.figures_enabled()) return figures;
    const std::string picture = cli.output_folder() + "/ik_solutions.png";
    write_ik_solutions_picture(robot, result.solutions, nearest, goal, picture);
    print_paragraph("\nPicture: " + picture +
                    " (NS1..NS4 side by side, inadmissible ones greyed, the goal frame drawn, the "
                    "wrist enlarged)");
    figures.push_back(picture);
    return figures;
}

void write_closed_form_json(const LessonCli& cli, const Robot& robot, const Eigen::Matrix4d& goal,
                            const Eigen::VectorXd& q_current, const PaulIkResult& result,
                            int nearest, const ClosedFormCrossCheck& cross_check,
                            const nlohmann::json& figures, const nlohmann::json& symbolic) {
    nlohmann::json solutions = nlohmann::json::array();
    for (std::size_t k = 0; k < result.solutions.size(); ++k) {
        const IkSolution& solution = result.solutions[k];
        solutions.push_back({{"q", to_json_array(solution.q)},
                             {"admissible", solution.admissible},
                             {"pose_error", solution.pose_error},
                             {"simbody_pose_error", cross_check.simbody_pose_errors[k]},
                             {"singular", solution.singular}});
    }
    nlohmann::json document = {{"lesson", "lesson02_inverse_kinematics"},
                               {"robot", robot.name},
                               {"units", "SI: rad, m"},
                               {"method", "closed form (Paul)"},
                               {"goal", to_json_rows(goal)},
                               {"q_current", to_json_array(q_current)},
                               {"wrist_centre", to_json_array(result.steps.wrist_centre)},
                               {"wrist_singular", result.wrist_singular},
                               {"on_base_axis", result.on_base_axis},
                               {"solutions", solutions},
                               {"nearest", nearest},
                               {"figures", figures},
                               {"cross_checks", cross_check.checks.to_json()},
                               {"all_passed", cross_check.checks.all_passed()}};
    // The symbolic forms (GiNaC's plain syntax and LaTeX) and the atan2 table beside the numbers.
    document.update(symbolic);
    cli.write_json(document);
}

// Why no solution is admissible: each joint range a solution leaves, once.
std::string describe_unreachable_goal(const Robot& robot,
                                      const std::vector<IkSolution>& solutions) {
    std::string reasons;
    for (const IkSolution& solution : solutions)
        for (const JointViolation& violation : solution.violations)
            if (reasons.find(describe_violation(robot, violation)) == std::string::npos)
                reasons += "\n  " + describe_violation(robot, violation);
    return "the goal pose cannot be reached inside the joint ranges:" + reasons;
}

// ---- A robot of another closed-form family: spherical wrist, three parallel axes, SCARA.

void step_family(Chapter& chapter, const IkFamilyMatch& family) {
    chapter.step("The robot's family: " + family.method);
    print_paragraph("Why: " + family.reason + ". Its inverse kinematics has a closed form, " +
                    "and every solution is listed (docs/inverse-kinematics.md).");
}

// The point the arm places, from the goal and the tool.
void step_family_wrist_centre(Chapter& chapter, const Robot& robot,
                              const ClosedFormIkResult& result) {
    const ClosedFormSteps& steps = result.steps;
    chapter.step("Remove the tool: M0n = M0t · Mnt⁻¹ and the wrist centre");
    print_matrix("Mnt", robot.M_n_t.to_matrix());
    print_matrix("M0n", steps.M_0_n);
    print_paragraph(fmt::format(
        "The point the arm must place, fixed in frame n at ({:.4f}, {:.4f}, {:.4f}) m, is at "
        "Pw = ({:.4f}, {:.4f}, {:.4f}) m in frame 0.",
        steps.wrist_centre_in_n.x(), steps.wrist_centre_in_n.y(), steps.wrist_centre_in_n.z(),
        steps.wrist_centre.x(), steps.wrist_centre.y(), steps.wrist_centre.z()));
}

// The arm's equations reduced to one polynomial, its coefficients and real roots.
void step_family_polynomial(Chapter& chapter, const ArmPolynomial& polynomial) {
    chapter.step("The arm's equations: one polynomial in joint 3's variable");
    const std::string variable =
        polynomial.half_angle
            ? fmt::format("t = tan((q3 - {:.4f}°)/2)", polynomial.shift * kDegreesPerRadian)
            : std::string("q3 (m)");
    print_paragraph("Joint 1 is removed by what it leaves unchanged, joint 2 by eliminating it: " +
                    polynomial.elimination + ". The variable is " + variable + ".");
    std::string terms;
    for (std::size_t k = 0; k < polynomial.coefficients.size(); ++k)
        terms += fmt::format("{}{:+.6e}·x^{}", k ? " " : "", polynomial.coefficients[k], k);
    std::cout << "P(x) = " << terms << " = 0\n";
    std::string roots;
    for (const RealRoot& root : polynomial.roots)
        roots += fmt::format("{}{:.8f}{}", roots.empty() ? "" : ", ", root.value,
                             root.double_root ? " (double)" : "");
    std::cout << "Real roots: " << (roots.empty() ? "none" : roots) << '\n';
}

// Each arm solution, R03⁻¹ and what is left to the wrist.
void step_family_arm_and_wrist(Chapter& chapter, const Robot& robot,
                               const ClosedFormIkResult& result) {
    chapter.step("The arm solutions, R03⁻¹ and R36 = R03ᵀ R06, and the wrist's branches");
    for (std::size_t k = 0; k < result.steps.arm.size(); ++k) {
        const ClosedFormArmBranch& arm = result.steps.arm[k];
        Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.dof());
        q.head<3>() = arm.q_arm;
        std::cout << fmt::format("Arm solution {}: q1 = {}, q2 = {}, q3 = {}{}\n", k + 1,
                                 show_value(robot, 0, q[0]), show_value(robot, 1, q[1]),
                                 show_value(robot, 2, q[2]),
                                 arm.full_stretch ? " (full stretch)" : "");
        print_matrix("R03⁻¹", arm.R_0_3.transpose());
        print_matrix("R36", arm.R_3_6);
    }
    if (result.wrist_singular)
        print_paragraph(
            "The wrist is singular for some solutions (axes 4 and 6 in line): only "
            "q4 ± q6 is defined; q4 keeps its current value.");
    if (result.shoulder_singular)
        print_paragraph("The wrist centre lies on joint 1's axis: q1 is free and keeps its value.");
}

int step_family_solutions(Chapter& chapter, const Robot& robot, const ClosedFormIkResult& result,
                          const Eigen::VectorXd& q_current) {
    chapter.step(fmt::format("All {} solutions", result.solutions.size()));
    const int nearest = choose_nearest_admissible(robot, result.solutions, q_current);
    const std::vector<std::string> labels = toolbox_configuration_labels(robot, result);
    print_solution_table(robot, result.solutions, nearest, labels);
    for (std::size_t k = 0; k < result.branches.size(); ++k)
        std::cout << fmt::format("NS{}: {}\n", k + 1, result.branches[k]);
    if (!labels.empty())
        print_paragraph(
            "The letters after NS1..NS8 are the Robotics Toolbox's names for a PUMA-type arm's "
            "solutions (the config string its ikine_a takes): l/r the arm left or right of the "
            "shoulder, u/d the elbow up or down, n/f the wrist not flipped or flipped.");
    if (nearest >= 0)
        print_paragraph(fmt::format(
            "\nThe motion of lesson 5 goes to NS{}: of the admissible solutions, the one the "
            "slowest joint reaches first from the current configuration.",
            nearest + 1));
    return nearest;
}

ClosedFormCrossCheck step_family_cross_check(Chapter& chapter, const Robot& robot,
                                             const Eigen::Matrix4d& goal,
                                             const ClosedFormIkResult& result,
                                             const Eigen::VectorXd& q_current) {
    chapter.step("Cross-check: each solution on the Simbody twin");
    ClosedFormCrossCheck cross_check = check_solutions_on_twin(robot, goal, result.solutions);
    const NumericalIkResult numerical = solve_numerical_inverse_kinematics(robot, goal, q_current);
    if (numerical.converged) {
        const ClosedFormIkResult there =
            solve_closed_form_inverse_kinematics(robot, goal, numerical.solution.q);
        cross_check.checks.add(
            "numerical IK from the current q", "nearest closed-form solution",
            compute_distance_to_nearest_solution(robot, there.solutions, numerical.solution.q),
            kNumericalMatchesClosedFormTol);
    }
    cross_check.checks.print("");
    return cross_check;
}

void write_family_json(const LessonCli& cli, const Robot& robot, const Eigen::Matrix4d& goal,
                       const Eigen::VectorXd& q_current, const ClosedFormIkResult& result,
                       int nearest, const ClosedFormCrossCheck& cross_check,
                       const nlohmann::json& figures) {
    nlohmann::json solutions = nlohmann::json::array();
    for (std::size_t k = 0; k < result.solutions.size(); ++k) {
        const IkSolution& solution = result.solutions[k];
        solutions.push_back({{"q", to_json_array(solution.q)},
                             {"admissible", solution.admissible},
                             {"pose_error", solution.pose_error},
                             {"simbody_pose_error", cross_check.simbody_pose_errors[k]},
                             {"singular", solution.singular},
                             {"branch", result.branches[k]}});
    }
    const std::vector<std::string> labels = toolbox_configuration_labels(robot, result);
    for (std::size_t k = 0; k < labels.size(); ++k)
        solutions[k]["toolbox_configuration"] = labels[k];
    nlohmann::json document = {{"lesson", "lesson02_inverse_kinematics"},
                               {"robot", robot.name},
                               {"units", "SI: rad, m"},
                               {"method", result.family.method},
                               {"family_reason", result.family.reason},
                               {"goal", to_json_rows(goal)},
                               {"q_current", to_json_array(q_current)},
                               {"wrist_centre", to_json_array(result.steps.wrist_centre)},
                               {"wrist_singular", result.wrist_singular},
                               {"on_base_axis", result.shoulder_singular},
                               {"full_stretch", result.full_stretch},
                               {"solutions", solutions},
                               {"nearest", nearest},
                               {"figures", figures},
                               {"cross_checks", cross_check.checks.to_json()},
                               {"all_passed", cross_check.checks.all_passed()}};
    if (result.steps.polynomial) {
        document["polynomial"] = {{"coefficients", result.steps.polynomial->coefficients},
                                  {"half_angle", result.steps.polynomial->half_angle},
                                  {"shift", result.steps.polynomial->shift}};
    }
    cli.write_json(document);
}

// The outline for a robot of the spherical-wrist, three-parallel-axes or SCARA family.
int run_closed_form_family(const LessonCli& cli, const Robot& robot, const Eigen::Matrix4d& goal,
                           const Eigen::VectorXd& q_current, const IkFamilyMatch& family) {
    const ClosedFormIkResult result = solve_closed_form_inverse_kinematics(robot, goal, q_current);
    if (result.solutions.empty())
        throw InputError("the goal pose cannot be reached: " + result.failure);
    if (choose_nearest_admissible(robot, result.solutions, q_current) < 0)
        throw InputError(describe_unreachable_goal(robot, result.solutions));
    Chapter chapter(
        fmt::format("Lesson 2 — Inverse kinematics in closed form: all {} solutions",
                    result.solutions.size()),
        fmt::format("Robot '{}' ({} joints), from {}", robot.name, robot.dof(), robot.source));
    step_family(chapter, family);
    step_goal_pose(chapter, robot, goal, q_current);
    step_family_wrist_centre(chapter, robot, result);
    if (result.steps.polynomial) step_family_polynomial(chapter, *result.steps.polynomial);
    step_family_arm_and_wrist(chapter, robot, result);
    const int nearest = step_family_solutions(chapter, robot, result, q_current);
    const ClosedFormCrossCheck cross_check =
        step_family_cross_check(chapter, robot, goal, result, q_current);
    nlohmann::json figures = nlohmann::json::array();
    if (cli.figures_enabled()) {
        const std::string picture = cli.output_folder() + "/ik_solutions.png";
        write_ik_solutions_picture(robot, result.solutions, nearest, goal, picture);
        print_paragraph("\nPicture: " + picture + " (every solution, inadmissible ones greyed)");
        figures.push_back(picture);
    }
    chapter.take_away(
        "A closed form lists every solution: the arm's equations reduce to one polynomial whose "
        "real roots are the arm's branches, and each branch leaves the wrist a rotation it meets "
        "in two ways. The joint ranges decide which are admissible; the nearest admissible one "
        "is the one to drive to.");
    write_family_json(cli, robot, goal, q_current, result, nearest, cross_check, figures);
    return cross_check.checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

// The chapter's outline: one step per printed section.
int run(const LessonCli& cli, const MotionOptions& motion_options,
        const std::vector<std::string>& matrix_text, const Robot& robot) {
    const IkFamilyMatch family = detect_ik_family(robot);
    const MotionValues values = motion_options.read(robot);
    const Eigen::Matrix4d goal = read_goal_pose(robot, values.goal_pose, matrix_text);
    const Eigen::VectorXd& q_current = values.q_initial;
    const auto open_chapter = [&](const std::string& title) {
        return Chapter(title, fmt::format("Robot '{}' ({} joints), from {}", robot.name,
                                          robot.dof(), robot.source));
    };
    if (family.family == IkFamily::None) {
        Chapter chapter =
            open_chapter("Lesson 2 — Inverse kinematics without a closed form: a numerical search");
        return run_numerical(chapter, cli, robot, goal, q_current, family.reason);
    }
    if (family.family != IkFamily::CourseRobot)
        return run_closed_form_family(cli, robot, goal, q_current, family);
    // A goal no admissible solution reaches is bad input: said first, before any narration.
    const PaulIkResult result = solve_paul_inverse_kinematics(robot, goal, q_current);
    if (choose_nearest_admissible(robot, result.solutions, q_current) < 0)
        throw InputError(describe_unreachable_goal(robot, result.solutions));

    Chapter chapter =
        open_chapter("Lesson 2 — Inverse kinematics by Paul's method: all four solutions");
    step_goal_pose(chapter, robot, goal, q_current);
    step_remove_tool(chapter, robot, result);
    step_arm_joints(chapter, robot, result.steps);
    step_wrist_joints(chapter, result);
    const nlohmann::json symbolic = step_symbolic_derivation(chapter, robot, result);
    const int nearest = step_four_solutions(chapter, robot, result, q_current);
    if (is_course_robot(robot)) step_course_hand_table(chapter, robot, result);
    const ClosedFormCrossCheck cross_check =
        step_closed_form_cross_check(chapter, robot, goal, result, q_current);
    const nlohmann::json figures = draw_ik_solutions_picture(cli, robot, goal, result, nearest);
    chapter.take_away(
        "A spherical wrist splits the problem in two: the wrist centre fixes the arm's joints, "
        "R36 = R03ᵀ R the wrist's. Each split has two branches, so a goal has up to four "
        "solutions; the joint ranges decide which are admissible, and the nearest admissible one "
        "is the one to drive to. At a wrist singularity (the axes of joints 4 and 6 in line) the "
        "goal is still reached, but only q4 + q6 (or q4 - q6) is fixed: a whole family of "
        "joint values gives one pose.");
    write_closed_form_json(cli, robot, goal, q_current, result, nearest, cross_check, figures,
                           symbolic);
    return cross_check.checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli("lesson02_inverse_kinematics",
                  "Lesson 2: inverse kinematics by Paul's method, all four solutions, checked on "
                  "the Simbody twin.");
    // --q and --pose/--euler are the motion options every lesson shares; --matrix is this
    // lesson's own.
    MotionOptionChoice choice;
    choice.q_help = "Current configuration (default: the worked example's Qin)";
    choice.pose = true;
    choice.pose_help =
        "Goal of the tool: x y z (m) and three Euler angles (degrees) "
        "(default: the worked example's goal)";
    const MotionOptions motion_options(cli, choice);
    std::vector<std::string> matrix_text;
    cli.app()
        .add_option("--matrix", matrix_text,
                    "Goal of the tool as a 4x4 matrix, 16 numbers row by row")
        ->expected(1, 16)
        ->allow_extra_args();
    return cli.run(argc, argv, [&](const Robot& robot) {
        return run(cli, motion_options, matrix_text, robot);
    });
}
