// SPDX-License-Identifier: MIT
// Each lesson's formulas and tables for the report (report/lesson_sections).
#include "report/lesson_sections.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "io/course_units.hpp"
#include "math/units.hpp"
#include "report/html.hpp"

namespace robomech {
namespace {

using nlohmann::json;

// ---- reading the lesson's JSON without trusting its shape -----------------------------------

const json* member(const json& document, const char* key) {
    if (!document.is_object()) return nullptr;
    const auto it = document.find(key);
    return it == document.end() ? nullptr : &*it;
}

std::optional<double> read_number(const json* value) {
    if (!value || !value->is_number()) return std::nullopt;
    return value->get<double>();
}

std::optional<Eigen::VectorXd> read_vector(const json* value) {
    if (!value || !value->is_array()) return std::nullopt;
    Eigen::VectorXd v(static_cast<Eigen::Index>(value->size()));
    for (std::size_t k = 0; k < value->size(); ++k) {
        if (!(*value)[k].is_number()) return std::nullopt;
        v[static_cast<Eigen::Index>(k)] = (*value)[k].get<double>();
    }
    return v;
}

std::optional<Eigen::MatrixXd> read_matrix(const json* value) {
    if (!value || !value->is_array() || value->empty() || !(*value)[0].is_array())
        return std::nullopt;
    const std::size_t rows = value->size(), cols = (*value)[0].size();
    Eigen::MatrixXd M(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    for (std::size_t r = 0; r < rows; ++r) {
        const json& row = (*value)[r];
        if (!row.is_array() || row.size() != cols) return std::nullopt;
        for (std::size_t c = 0; c < cols; ++c) {
            if (!row[c].is_number()) return std::nullopt;
            M(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = row[c].get<double>();
        }
    }
    return M;
}

std::string read_text(const json* value) {
    return value && value->is_string() ? value->get<std::string>() : std::string();
}

// ---- course units -------------------------------------------------------------------------

bool is_revolute(const Robot& robot, int i) {
    return i < robot.dof() && robot.joints[i].dh.type == JointType::Revolute;
}

// A joint value (or rate, with per = "/s", "/s²") in course units with its unit.
std::string joint_value(const Robot& robot, int i, double si_value, const std::string& per = "",
                        int digits = 6) {
    if (i >= robot.dof()) return html::number(si_value, digits);
    const JointType type = robot.joints[i].dh.type;
    return html::number(to_course_units(type, si_value), digits) + " " + course_unit(type, per);
}

std::string action_unit(const Robot& robot, int i) { return is_revolute(robot, i) ? "N m" : "N"; }

std::string joint_label(const std::string& symbol, int i) {
    return fmt::format("{}{}", symbol, i + 1);
}

std::string degrees(double radians) { return html::number(radians * kDegreesPerRadian, 6) + "°"; }

std::string vector_text(const Eigen::VectorXd& v, const std::string& unit, int digits = 6) {
    std::string text = "(";
    for (Eigen::Index k = 0; k < v.size(); ++k)
        text += (k ? ", " : "") + html::number(v[k], digits);
    return text + ")" + (unit.empty() ? "" : " " + unit);
}

// A row of joint values, one cell per joint.
std::vector<std::string> joint_cells(const Robot& robot, const Eigen::VectorXd& values,
                                     const std::string& per = "") {
    std::vector<std::string> cells;
    for (Eigen::Index i = 0; i < values.size(); ++i)
        cells.push_back(joint_value(robot, static_cast<int>(i), values[i], per));
    return cells;
}

std::vector<std::string> joint_header(const Robot& robot, const std::string& first,
                                      const std::string& symbol = "q") {
    std::vector<std::string> header = {first};
    for (int i = 0; i < robot.dof(); ++i) header.push_back(joint_label(symbol, i));
    return header;
}

std::string subheading(const std::string& text) { return "<h3>" + html::escape(text) + "</h3>\n"; }

std::string key_values(const std::vector<std::pair<std::string, std::string>>& pairs) {
    std::string out = "<dl class=\"facts\">";
    for (const auto& [key, value] : pairs)
        out += "<dt>" + html::escape(key) + "</dt><dd>" + value + "</dd>";
    return out + "</dl>\n";
}

// One table of joint values, a row per quantity: {"q", q, ""}, {"q̇", qd, "/s"}, ... Rows whose
// values are missing or of the wrong size are left out.
struct JointRow {
    std::string name;
    std::optional<Eigen::VectorXd> values;
    std::string per;
};

std::string joint_rows_table(const Robot& robot, const std::vector<JointRow>& joint_rows) {
    std::vector<std::vector<std::string>> rows;
    for (const JointRow& joint_row : joint_rows) {
        if (!joint_row.values || joint_row.values->size() != robot.dof()) continue;
        std::vector<std::string> row = {html::escape(joint_row.name)};
        for (const std::string& cell : joint_cells(robot, *joint_row.values, joint_row.per))
            row.push_back(cell);
        rows.push_back(row);
    }
    return rows.empty() ? "" : html::table(joint_header(robot, ""), rows, "numbers");
}

// ---- lesson 1 -----------------------------------------------------------------------------

// θi or di of a DH row: the constant, or "qi ± constant" when it is the joint's variable.
std::string dh_variable_or_constant(bool is_variable, int i, double constant_in_units,
                                    const std::string& unit_suffix) {
    const std::string value = html::number(constant_in_units, 6) + unit_suffix;
    if (!is_variable) return value;
    const std::string q = joint_label("q", i);
    if (constant_in_units == 0.0) return q;
    return q + (constant_in_units < 0 ? " − " + html::number(-constant_in_units, 6) + unit_suffix
                                      : " + " + value);
}

// The lesson's DH convention ("standard" or "modified"); the report's robot's when the lesson
// does not say.
bool uses_standard_dh(const SectionContext& context, const json& j) {
    const std::string convention = read_text(member(j, "dh_convention"));
    if (convention.empty()) return context.robot.convention == DhConvention::Standard;
    return convention == "standard";
}

std::string lesson01_body(const SectionContext& context, const json& j) {
    const bool standard = uses_standard_dh(context, j);
    const json* M_0_i = member(j, "M0i");
    const std::size_t n = M_0_i && M_0_i->is_array() ? M_0_i->size() : 0;
    std::string out;
    out += html::formulas(
        standard ? std::vector<std::string>{"M(i−1,i) = Rz(θi) · Tz(di) · Tx(ai) · Rx(αi)   "
                                            "(standard DH, distal)",
                                            "θi = qi + θi,0 (revolute joint),   di = qi + di,0 "
                                            "(prismatic joint)",
                                            "M0i = M01 · M12 · … · M(i−1,i),   M0t = M0n · Mnt"}
                 : std::vector<std::string>{
                       "M(i−1,i) = Rx(αi−1) · Tx(ai−1) · Rz(θi) · Tz(di)   (modified DH, proximal)",
                       "θi = qi + θi,0 (revolute joint),   di = qi + di,0 (prismatic joint)",
                       "M0i = M01 · M12 · … · M(i−1,i),   M0t = M0n · Mnt"});
    if (const std::string table = make_dh_table(j); !table.empty()) {
        out += subheading("The DH table");
        out += table;
    }
    if (const auto M = read_matrix(member(j, "Mnt")))
        out += html::matrix(n > 0 && n < 10 ? fmt::format("M{}t", n) : "Mnt", *M);
    const auto q = read_vector(member(j, "q"));
    out += subheading("Forward kinematics at q");
    out += joint_rows_table(context.robot, {{"q", q, ""}});
    std::string matrices;
    if (n > 0) {
        if (const auto M = read_matrix(&M_0_i->back()))
            matrices += html::matrix(n < 10 ? fmt::format("M0{}", n) : "M0n", *M);
    }
    if (const auto M = read_matrix(member(j, "M0t"))) matrices += html::matrix("M0t", *M);
    if (!matrices.empty()) out += "<div class=\"matrices\">" + matrices + "</div>\n";
    std::vector<std::pair<std::string, std::string>> facts;
    if (const auto p = read_vector(member(j, "tcp_position")))
        facts.push_back({"TCP position (frame 0)", vector_text(*p, "m")});
    if (const json* euler = member(j, "euler"); euler && euler->is_object()) {
        for (const auto& [convention, angles] : euler->items()) {
            if (const auto a = read_vector(&angles); a && a->size() == 3)
                facts.push_back({"Euler " + convention + " (φ, θ, ψ), branch 1",
                                 "(" + degrees((*a)[0]) + ", " + degrees((*a)[1]) + ", " +
                                     degrees((*a)[2]) + ")"});
        }
    }
    out += key_values(facts);
    // Every frame, for whoever checks a hand calculation step by step.
    const json* M_prev = member(j, "M_prev_i");
    if (M_0_i && M_prev && M_0_i->is_array() && M_prev->is_array()) {
        std::string all;
        for (std::size_t i = 0; i < M_0_i->size() && i < M_prev->size(); ++i) {
            const auto A = read_matrix(&(*M_prev)[i]);
            const auto B = read_matrix(&(*M_0_i)[i]);
            if (A) all += html::matrix(fmt::format("M({},{})", i, i + 1), *A);
            if (B) all += html::matrix(fmt::format("M0{}", i + 1), *B);
        }
        out += "<details><summary>Every M(i−1,i) and M0i</summary><div class=\"matrices\">" + all +
               "</div></details>\n";
    }
    return out;
}

// ---- lesson 2 -----------------------------------------------------------------------------

// A table of IK solutions from lesson 2's JSON: one column per solution (named by `name_of`,
// the one the motion takes marked), rows q1..qn, admissible, the pose errors.
std::string ik_solutions_table(const Robot& robot, const json& solutions, int nearest,
                               const std::function<std::string(std::size_t)>& name_of) {
    std::vector<std::string> header = {""};
    for (std::size_t k = 0; k < solutions.size(); ++k) {
        std::string name = name_of(k);
        if (static_cast<int>(k) == nearest) name += " (taken by the motion)";
        header.push_back(html::escape(name));
    }
    std::vector<std::vector<std::string>> rows(static_cast<std::size_t>(robot.dof()));
    std::vector<std::string> admissible = {"admissible"},
                             pose_error = {"pose error |FK(q) − goal|"},
                             simbody_error = {"Simbody |X_GT(q) − goal|"};
    for (int i = 0; i < robot.dof(); ++i)
        rows[static_cast<std::size_t>(i)].push_back(joint_label("q", i));
    for (const json& solution : solutions) {
        const auto q = read_vector(member(solution, "q"));
        for (int i = 0; i < robot.dof(); ++i)
            rows[static_cast<std::size_t>(i)].push_back(
                q && q->size() == robot.dof() ? joint_value(robot, i, (*q)[i]) : "—");
        const json* ok = member(solution, "admissible");
        admissible.push_back(ok && ok->is_boolean()
                                 ? (ok->get<bool>() ? "yes" : "<span class=\"bad\">no</span>")
                                 : "—");
        const auto e = read_number(member(solution, "pose_error"));
        pose_error.push_back(e ? html::scientific(*e) : "—");
        const auto s = read_number(member(solution, "simbody_pose_error"));
        simbody_error.push_back(s ? html::scientific(*s) : "—");
    }
    rows.push_back(admissible);
    rows.push_back(pose_error);
    rows.push_back(simbody_error);
    return html::table(header, rows, "numbers");
}

// The several-starts search of a robot outside every family: its count and its table.
std::string search_section(const Robot& robot, const json& j) {
    const json* search = member(j, "search");
    if (!search) return "";
    const json* solutions = member(*search, "solutions");
    if (!solutions || !solutions->is_array()) return "";
    std::string out = subheading(fmt::format("Several starts: {} distinct solution{} found",
                                             solutions->size(), solutions->size() == 1 ? "" : "s"));
    const auto starts = read_number(member(*search, "starts"));
    out += html::paragraph(fmt::format(
        "The same descent run from {} starts (the current configuration, then a fixed spread "
        "over the joint ranges); each distinct solution it reached once. A count found by a "
        "search is a lower bound.",
        starts ? static_cast<int>(*starts) : 0));
    if (solutions->empty()) return out;
    return out + ik_solutions_table(robot, *solutions, -1,
                                    [](std::size_t k) { return fmt::format("NS{}", k + 1); });
}

std::string lesson02_body(const SectionContext& context, const json& j) {
    const Robot& robot = context.robot;
    std::string out;
    const std::string method = read_text(member(j, "method"));
    const bool numerical = method.find("numerical") != std::string::npos;
    if (numerical) {
        out += "<p class=\"note\">" +
               html::escape(
                   "Paul's closed form does not apply to this robot" +
                   (context.paul_mismatch.empty() ? std::string() : ": " + context.paul_mismatch) +
                   ". The lesson falls back to the numerical inverse kinematics (damped "
                   "least squares), which gives one solution, the one reached from the "
                   "current configuration.") +
               "</p>\n";
        out +=
            html::formulas({"e = (rotation error as a rotation vector, position error) in frame 0",
                            "Δq = Jᵀ (J Jᵀ + λ² 1)⁻¹ e,   λ adapted (Levenberg-Marquardt)",
                            "stop when max |FK(q) − M0t goal| < 1e-12"});
    } else {
        out += html::formulas(
            {"M06 = M0t · M6t⁻¹,   Pw = origin of M06 (the wrist centre)",
             "r = √(xw² + yw²):   q1 = atan2(yw, xw) for +r,   atan2(yw, xw) + 180° for −r",
             "q2 = zw − h,   q3 = ±r − w   (h = d2,0, w = d3,0)",
             "R36 = R03⁻¹ · R06 = R03ᵀ · R06  →  q4, q5, q6 (ZYZ, two branches ±θ5)"});
    }
    if (const auto goal = read_matrix(member(j, "goal"))) out += html::matrix("M0t goal", *goal);
    if (const auto w = read_vector(member(j, "wrist_centre")))
        out += key_values({{"wrist centre Pw (frame 0)", vector_text(*w, "m")}});
    const json* solutions = member(j, "solutions");
    if (!solutions || !solutions->is_array() || solutions->empty()) return out;
    const int nearest = member(j, "nearest") && (*member(j, "nearest")).is_number_integer()
                            ? member(j, "nearest")->get<int>()
                            : -1;
    out += subheading(numerical ? "The numerical solution" : "The four solutions");
    out += ik_solutions_table(robot, *solutions, nearest, [numerical](std::size_t k) {
        return numerical ? std::string("numerical") : fmt::format("NS{}", k + 1);
    });
    if (numerical) out += search_section(robot, j);
    if (const json* singular = member(j, "wrist_singular");
        singular && singular->is_boolean() && singular->get<bool>())
        out += html::paragraph(
            "The wrist is singular (joints 4 and 6 aligned): q4 keeps its "
            "current value and q6 takes the rest of the rotation.");
    return out;
}

// ---- lessons 3 and 4 ----------------------------------------------------------------------

std::string lesson03_body(const SectionContext& context, const json& j) {
    const Robot& robot = context.robot;
    std::string out;
    out += html::formulas(
        {"L0i = M0,i−1 · L(i) · M0,i−1⁻¹   (the screw matrix of joint i in frame 0)",
         "W0i = W0,i−1 + L0i · q̇i,   Ṁ0i = W0i · M0i", "Ṗ = W0n · P,   ω = axial(W0n)",
         "J(:, i) = [ axial(L0i) ; L0i · P ],   (ω, Ṗ) = J · q̇"});
    out += joint_rows_table(
        robot, {{"q", read_vector(member(j, "q")), ""}, {"q̇", read_vector(member(j, "qd")), "/s"}});
    if (const auto J = read_matrix(member(j, "jacobian")); J && J->rows() == 6) {
        out += subheading("The Jacobian at q (rows ωx, ωy, ωz, vx, vy, vz; SI)");
        std::vector<std::string> header = {""};
        for (Eigen::Index c = 0; c < J->cols(); ++c) header.push_back(fmt::format("q{}", c + 1));
        static const char* const kRows[] = {"ωx", "ωy", "ωz", "vx", "vy", "vz"};
        std::vector<std::vector<std::string>> rows;
        for (int r = 0; r < 6; ++r) {
            std::vector<std::string> row = {kRows[r]};
            for (Eigen::Index c = 0; c < J->cols(); ++c) row.push_back(html::number((*J)(r, c), 5));
            rows.push_back(row);
        }
        out += html::table(header, rows, "numbers");
    }
    std::vector<std::pair<std::string, std::string>> facts;
    if (const auto det = read_number(member(j, "det_jacobian")))
        facts.push_back({"det J", html::number(*det)});
    if (const json* p = member(j, "jacobian_properties")) {
        if (const auto c = read_number(member(*p, "condition_number")))
            facts.push_back({"condition number σ1/σr", html::number(*c)});
        if (const auto m = read_number(member(*p, "manipulability")))
            facts.push_back({"manipulability √det(J Jᵀ)", html::number(*m)});
    }
    if (const auto v = read_vector(member(j, "tcp_velocity")))
        facts.push_back({"TCP velocity Ṗ (frame 0)", vector_text(*v, "m/s")});
    if (const auto w = read_vector(member(j, "tcp_angular_velocity")))
        facts.push_back({"tool angular velocity ω (frame 0)", vector_text(*w, "rad/s")});
    if (const json* inverse = member(j, "inverse_velocity")) {
        if (const auto r = read_number(member(*inverse, "residual")))
            facts.push_back({"inverse velocity q̇ = J⁻¹(ω, Ṗ): residual (" +
                                 read_text(member(*inverse, "method")) + ")",
                             html::scientific(*r)});
    }
    out += key_values(facts);
    return out;
}

std::string lesson04_body(const SectionContext& context, const json& j) {
    const Robot& robot = context.robot;
    std::string out;
    out += html::formulas(
        {"H(i−1,i) = L0i · q̈i + (L0i · q̇i)²",
         "H0i = H0,i−1 + H(i−1,i) + 2 · W0,i−1 · W(i−1,i),   M̈0i = H0i · M0i",
         "the course's route: H0i = H0,i−1 + M0,i−1 · M̈(i−1,i) · M(i,0) + 2 · W0,i−1 · W(i−1,i)",
         "P̈ = H0n · P,   α = axial(H0n − W0n²)"});
    out += joint_rows_table(robot, {{"q", read_vector(member(j, "q")), ""},
                                    {"q̇", read_vector(member(j, "qd")), "/s"},
                                    {"q̈", read_vector(member(j, "qdd")), "/s²"}});
    const json* H = member(j, "H0i");
    if (H && H->is_array() && !H->empty())
        if (const auto M = read_matrix(&H->back()))
            out += html::matrix(robot.dof() < 10 ? fmt::format("H0{}", robot.dof()) : "H0n", *M);
    std::vector<std::pair<std::string, std::string>> facts;
    if (const auto a = read_vector(member(j, "tcp_acceleration")))
        facts.push_back({"TCP acceleration P̈ (frame 0)", vector_text(*a, "m/s²")});
    if (const auto a = read_vector(member(j, "tcp_angular_acceleration")))
        facts.push_back({"tool angular acceleration α (frame 0)", vector_text(*a, "rad/s²")});
    if (const auto a = read_vector(member(j, "jdot_qd")))
        facts.push_back({"J̇ · q̇", vector_text(*a, "(rad/s², m/s²)")});
    if (const auto d = read_number(member(j, "routes_max_abs_diff")))
        facts.push_back({"the two routes to H0i differ by", html::scientific(*d)});
    out += key_values(facts);
    return out;
}

// ---- lesson 5 -----------------------------------------------------------------------------

// Every joint's own minimum time T_i, its trapezoid case, and the peaks it reaches at T.
std::string lesson05_joint_table(const Robot& robot, const json& j) {
    const auto q_initial = read_vector(member(j, "q_initial"));
    const auto q_final = read_vector(member(j, "q_final"));
    if (!q_initial || !q_final || q_initial->size() != robot.dof() ||
        q_final->size() != robot.dof())
        return "";
    const auto T_joint = read_vector(member(j, "T_joint"));
    const auto V_r = read_vector(member(j, "V_r"));
    const auto A_r = read_vector(member(j, "A_r"));
    const auto D_r = read_vector(member(j, "D_r"));
    const auto v_ratio = read_vector(member(j, "max_velocity_ratio"));
    const auto a_ratio = read_vector(member(j, "max_acceleration_ratio"));
    const json* cases = member(j, "case");
    const auto at = [](const std::optional<Eigen::VectorXd>& v, int i) -> std::optional<double> {
        if (!v || i >= v->size()) return std::nullopt;
        return (*v)[i];
    };
    std::vector<std::vector<std::string>> rows;
    for (int i = 0; i < robot.dof(); ++i) {
        const auto cell = [&](const std::optional<double>& value, const std::string& per) {
            return value ? joint_value(robot, i, *value, per, 5) : std::string("—");
        };
        rows.push_back({joint_label("q", i), joint_value(robot, i, (*q_initial)[i]),
                        joint_value(robot, i, (*q_final)[i]),
                        joint_value(robot, i, (*q_final)[i] - (*q_initial)[i]),
                        at(T_joint, i) ? html::number(*at(T_joint, i), 5) + " s" : "—",
                        cases && cases->is_array() && static_cast<std::size_t>(i) < cases->size()
                            ? html::escape(read_text(&(*cases)[static_cast<std::size_t>(i)]))
                            : "—",
                        cell(at(V_r, i), "/s"), cell(at(A_r, i), "/s²"), cell(at(D_r, i), "/s²"),
                        at(v_ratio, i) ? html::number(*at(v_ratio, i), 4) : "—",
                        at(a_ratio, i) ? html::number(*at(a_ratio, i), 4) : "—"});
    }
    return subheading("Every joint: its own minimum time T_i and the reached peaks at T") +
           html::table({"joint", "Qin", "Qfin", "DQ", "T_i", "set by", "V_r", "A_r", "D_r",
                        "V_r / v_max", "max(A_r/a, D_r/d)"},
                       rows, "numbers");
}

// The same motion timed by every law the lesson knows.
std::string lesson05_profiles_table(const json& j) {
    const json* laws = member(j, "all_profiles");
    if (!laws || !laws->is_array()) return "";
    std::vector<std::vector<std::string>> rows;
    for (const json& law : *laws) {
        const auto t = read_number(member(law, "T"));
        const json* joint = member(law, "setting_joint");
        rows.push_back(
            {html::escape(read_text(member(law, "profile"))), t ? html::number(*t, 5) + " s" : "—",
             joint && joint->is_number_integer() ? std::to_string(joint->get<int>()) : "—"});
    }
    return subheading("The same motion with every law") +
           html::table({"profile", "T", "set by joint"}, rows, "numbers");
}

// The trapezoid's three cases, each on one joint (SI).
std::string lesson05_trapezoid_cases_table(const json& j) {
    const json* cases_demo = member(j, "trapezoid_cases");
    if (!cases_demo || !cases_demo->is_array()) return "";
    std::vector<std::vector<std::string>> rows;
    for (const json& c : *cases_demo) {
        std::vector<std::string> row = {html::escape(read_text(member(c, "case")))};
        for (const char* key : {"S", "S_lim", "T", "V_r", "A_r", "D_r", "t_a", "t_c", "t_d"}) {
            const auto value = read_number(member(c, key));
            row.push_back(value ? html::number(*value, 5) : "—");
        }
        rows.push_back(row);
    }
    return subheading("The trapezoid's three cases on one joint (SI)") +
           html::table({"case", "S", "S_lim", "T", "V_r", "A_r", "D_r", "t_a", "t_c", "t_d"}, rows,
                       "numbers");
}

std::string lesson05_body(const SectionContext& context, const json& j) {
    std::string out;
    out += html::formulas({"S = |DQ|,   S_lim = v_max²/2 · (1/a + 1/d)",
                           "case 1, S > S_lim:  T = S/v_max + v_max/2 · (1/a + 1/d)",
                           "case 2, S < S_lim:  T = √(2S · (1/a + 1/d)),   V = √(2S / (1/a + 1/d))",
                           "case 3, S = S_lim:  T = v_max · (1/a + 1/d)",
                           "synchronised: T = max_i T_i, every joint re-planned to end at T"});
    const std::string profile = read_text(member(j, "profile"));
    const auto T = read_number(member(j, "T"));
    const json* setting = member(j, "setting_joint");
    std::vector<std::pair<std::string, std::string>> facts;
    if (!profile.empty()) facts.push_back({"profile", html::escape(profile)});
    if (T) facts.push_back({"execution time T", html::number(*T) + " s"});
    if (setting && setting->is_number_integer() && setting->get<int>() > 0)
        facts.push_back({"set by", fmt::format("joint {}", setting->get<int>())});
    const std::string origin = read_text(member(j, "q_final_origin"));
    if (!origin.empty()) facts.push_back({"goal configuration", html::escape(origin)});
    out += key_values(facts);
    out += lesson05_joint_table(context.robot, j);
    out += lesson05_profiles_table(j);
    out += lesson05_trapezoid_cases_table(j);
    return out;
}

// ---- lessons 6 and 7 ----------------------------------------------------------------------

std::string lesson06_body(const SectionContext& context, const json& j) {
    const Robot& robot = context.robot;
    std::string out;
    out += html::formulas(
        {"J0i = M0i · J(i) · M0iᵀ   (pseudo-inertia of link i in frame 0)",
         "Φ*i = −skew{H0i · J0i} + skew{Hg · J0i} + Φ*i+1,   Φ*n+1 = 0",
         "φi = −Φ*i • L0i   (torque for a revolute joint, force for a prismatic one)",
         "E = ½ Σ trace{W0i · J0i · W0iᵀ},   Σ φi · q̇i = d(E + U)/dt"});
    std::vector<std::pair<std::string, std::string>> facts;
    const auto T = read_number(member(j, "T"));
    if (const std::string profile = read_text(member(j, "profile")); !profile.empty())
        facts.push_back({"profile", html::escape(profile)});
    if (T) facts.push_back({"execution time T", html::number(*T) + " s"});
    if (const auto p = read_number(member(j, "payload")))
        facts.push_back({"payload ratio", html::number(*p)});
    out += key_values(facts);
    const auto t = read_vector(member(j, "t"));
    const auto phi = read_matrix(member(j, "phi"));
    const auto phi_motors = read_matrix(member(j, "phi_with_motors"));
    if (t && phi && phi->rows() == robot.dof() && phi->cols() == t->size() && t->size() >= 2) {
        // The start, the middle and the end of the motion, and the peaks over it.
        const Eigen::Index last = t->size() - 1;
        const std::vector<Eigen::Index> samples = {0, last / 2, last};
        std::vector<std::string> header = {"joint"};
        for (const Eigen::Index k : samples)
            header.push_back("φ at t = " + html::number((*t)[k], 4) + " s");
        header.push_back("peak |φ|");
        if (phi_motors && phi_motors->rows() == phi->rows())
            header.push_back("peak |φ| with motors' armature");
        std::vector<std::vector<std::string>> rows;
        for (int i = 0; i < robot.dof(); ++i) {
            std::vector<std::string> row = {joint_label("φ", i)};
            for (const Eigen::Index k : samples)
                row.push_back(html::number((*phi)(i, k), 5) + " " + action_unit(robot, i));
            row.push_back(html::number(phi->row(i).cwiseAbs().maxCoeff(), 5) + " " +
                          action_unit(robot, i));
            if (phi_motors && phi_motors->rows() == phi->rows())
                row.push_back(html::number(phi_motors->row(i).cwiseAbs().maxCoeff(), 5) + " " +
                              action_unit(robot, i));
            rows.push_back(row);
        }
        out += subheading("The joint actions along the motion (links only)");
        out += html::table(header, rows, "numbers");
    }
    // M(q) where the lesson shows it: the instant of its step 3, where q̈ ≠ 0.
    static const json no_instant;
    const json* instant_or_null = member(j, "instant");
    const json& instant = instant_or_null ? *instant_or_null : no_instant;
    const auto t_instant = read_number(member(instant, "t"));
    if (const auto M = read_matrix(member(instant, "mass_matrix")); M && t_instant)
        out += html::matrix("M(q) at t = " + html::number(*t_instant, 4) + " s", *M);
    return out;
}

std::string lesson07_body(const SectionContext& context, const json& j) {
    const Robot& robot = context.robot;
    std::string out;
    out +=
        html::formulas({"M(q) · q̈ = F(q, q̇) + φ   (F: gravity, Coriolis and centrifugal actions)",
                        "the planned φ(t) of lesson 6 fed open loop, integrated from Qin at rest",
                        "free motion (no gravity, φ = 0): E + U stays constant"});
    std::vector<std::pair<std::string, std::string>> facts;
    if (const std::string solver = read_text(member(j, "solver")); !solver.empty())
        facts.push_back({"integrator", html::escape(solver)});
    if (const auto T = read_number(member(j, "T")))
        facts.push_back({"duration T", html::number(*T) + " s"});
    if (const json* steps = member(j, "steps"); steps && steps->is_number())
        facts.push_back({"integration steps", html::number(steps->get<double>())});
    if (const auto drift = read_number(member(j, "free_motion_energy_drift")))
        facts.push_back({"energy drift of the free motion (relative)", html::scientific(*drift)});
    if (const auto payload = read_number(member(j, "payload")))
        facts.push_back({"payload ratio p", html::number(*payload)});
    if (const json* motors = member(j, "motors"); motors && motors->is_boolean())
        facts.push_back({"motors' armature", motors->get<bool>() ? "included" : "left out"});
    if (const json* unstable = member(j, "open_loop_unstable");
        unstable && unstable->is_boolean() && unstable->get<bool>())
        facts.push_back({"open-loop motion",
                         "unstable: its tracking error is the integrator's, shown to shrink with "
                         "the solver's tolerance; Simbody's integrator compared on the "
                         "computed-torque loop"});
    out += key_values(facts);
    if (const auto error = read_vector(member(j, "tracking_error_max"));
        error && error->size() == robot.dof()) {
        out += subheading("Tracking error of the open-loop motion");
        std::vector<std::vector<std::string>> rows;
        for (int i = 0; i < robot.dof(); ++i)
            rows.push_back({joint_label("q", i), joint_value(robot, i, (*error)[i])});
        out += html::table({"joint", "max |q integrated − q planned|"}, rows, "numbers");
    }
    const auto M = read_matrix(member(j, "mass_matrix_start"));
    const auto F = read_vector(member(j, "F_start"));
    std::string matrices;
    if (M) matrices += html::matrix("M(Qin)", *M);
    if (F) matrices += html::matrix("F(Qin, 0)", *F);
    if (!matrices.empty()) out += "<div class=\"matrices\">" + matrices + "</div>\n";
    return out;
}

}  // namespace

std::string make_dh_table(const json& lesson01_json) {
    const json* dh_table = member(lesson01_json, "dh_table");
    if (!dh_table || !dh_table->is_array() || dh_table->empty()) return "";
    const bool standard = read_text(member(lesson01_json, "dh_convention")) != "modified";
    std::vector<std::vector<std::string>> rows;
    for (std::size_t k = 0; k < dh_table->size(); ++k) {
        const json& row = (*dh_table)[k];
        const std::string type_name = read_text(member(row, "type"));
        const bool revolute = type_name == "revolute";
        const JointType type = revolute ? JointType::Revolute : JointType::Prismatic;
        const auto theta = read_number(member(row, "theta")), d = read_number(member(row, "d"));
        const auto a = read_number(member(row, "a")), alpha = read_number(member(row, "alpha"));
        const auto q_min = read_number(member(row, "q_min")),
                   q_max = read_number(member(row, "q_max"));
        if ((!revolute && type_name != "prismatic") || !theta || !d || !a || !alpha || !q_min ||
            !q_max)
            return "";  // a table the report cannot read is left out, not half shown
        const int i = static_cast<int>(k);
        rows.push_back({std::to_string(i + 1), html::escape(read_text(member(row, "joint"))),
                        html::escape(type_name),
                        dh_variable_or_constant(revolute, i, *theta * kDegreesPerRadian, "°"),
                        dh_variable_or_constant(!revolute, i, *d, " m"), html::number(*a, 6) + " m",
                        html::number(*alpha * kDegreesPerRadian, 6) + "°",
                        "[" + html::number(to_course_units(type, *q_min), 6) + ", " +
                            html::number(to_course_units(type, *q_max), 6) + "] " +
                            course_unit(type)});
    }
    return html::table({"i", "joint", "type", "θi", "di", standard ? "ai" : "ai−1",
                        standard ? "αi" : "αi−1", "range of qi"},
                       rows, "numbers");
}

std::string make_lesson_body(const SectionContext& context, const std::string& lesson_name,
                             const json& lesson_json) {
    const auto starts = [&](const char* prefix) { return lesson_name.rfind(prefix, 0) == 0; };
    if (starts("lesson01_")) return lesson01_body(context, lesson_json);
    if (starts("lesson02_")) return lesson02_body(context, lesson_json);
    if (starts("lesson03_")) return lesson03_body(context, lesson_json);
    if (starts("lesson04_")) return lesson04_body(context, lesson_json);
    if (starts("lesson05_")) return lesson05_body(context, lesson_json);
    if (starts("lesson06_")) return lesson06_body(context, lesson_json);
    if (starts("lesson07_")) return lesson07_body(context, lesson_json);
    return "";
}

}  // namespace robomech
