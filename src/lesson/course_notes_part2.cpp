// SPDX-License-Identifier: MIT
#include "lesson/course_notes_part2.hpp"

#include <memory>

#include "lesson/symbolic_forms.hpp"
#include "symbolic/symbolic_jacobian.hpp"

namespace robomech {
namespace {

using GiNaC::cos;
using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::sin;
using Part2Formula = CourseNotesFormula<PaulIkResult>;

// The course robot's chain in the notes' names (h, w), shared by every reading: GiNaC symbols
// equal only themselves, so both readings must be written in the same ones.
struct Part2Chain {
    symbolic::SymbolicChainPoses poses;
    std::vector<GiNaC::symbol> angles;
    matrix R_3_6;             // with the DH offsets: the correct R36
    matrix R_3_6_no_offsets;  // θ4 = q4, θ5 = q5: what the notes' M36 was meant to be
    ex C(int i) const { return cos(poses.symbols.q[i - 1]); }
    ex S(int i) const { return sin(poses.symbols.q[i - 1]); }
    ex q(int i) const { return poses.symbols.q[i - 1]; }
    ex h() const { return poses.symbols.named[0]; }
    ex w() const { return poses.symbols.named[1]; }
};

// R36 of the same wrist with its offsets θ4 = 270°, θ5 = 90° left out, in `chain`'s symbols.
matrix compute_r36_without_offsets(const Robot& course_robot, const Part2Chain& chain) {
    Robot no_offsets = course_robot;
    no_offsets.joints[3].dh.theta = 0.0;
    no_offsets.joints[4].dh.theta = 0.0;
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(no_offsets);
    GiNaC::exmap same_symbols;
    for (std::size_t i = 0; i < poses.symbols.q.size(); ++i)
        same_symbols[poses.symbols.q[i]] = chain.poses.symbols.q[i];
    return GiNaC::ex_to<matrix>(
        symbolic::rotation_of(symbolic::compute_symbolic_relative_pose(no_offsets, poses, 3, 6))
            .subs(same_symbols));
}

std::shared_ptr<const Part2Chain> make_part2_chain(const Robot& course_robot) {
    auto chain = std::make_shared<Part2Chain>();
    chain->poses = symbolic::compute_symbolic_forward_kinematics(
        course_robot, make_lesson_symbol_style(course_robot));
    chain->angles = symbolic::revolute_variables(course_robot, chain->poses.symbols);
    chain->R_3_6 = symbolic::rotation_of(
        symbolic::compute_symbolic_relative_pose(course_robot, chain->poses, 3, 6));
    chain->R_3_6_no_offsets = compute_r36_without_offsets(course_robot, *chain);
    return chain;
}

Part2Formula make_symbolic_formula(const std::string& name, const std::string& printed,
                                   const std::string& correct, const std::string& slip,
                                   std::function<SymbolicReadings()> readings) {
    Part2Formula f;
    f.name = name;
    f.printed = printed;
    f.correct = correct;
    f.slip = slip;
    f.symbolic = std::move(readings);
    return f;
}

SymbolicReadings readings(const Part2Chain& chain, const matrix& printed, const matrix& correct) {
    return {printed, correct, chain.poses.symbols, chain.angles};
}

// The notes' M36 rotation, copied entry by entry.
matrix printed_m36(const Part2Chain& c) {
    return matrix{{c.C(4) * c.C(5) * c.C(6) + c.S(4) * c.S(6),
                   -c.C(4) * c.C(5) * c.S(6) + c.C(4) * c.C(6), c.C(4) * c.S(5)},
                  {c.C(6) * c.S(4) * c.C(5) - c.C(4) * c.S(6),
                   -c.S(4) * c.S(6) * c.C(5) - c.C(4) * c.S(6), -c.S(4) * c.S(5)},
                  {c.S(5) * c.C(6), -c.S(5) * c.S(6), -c.C(5)}};
}

void add_m36(std::vector<Part2Formula>& formulas, std::shared_ptr<const Part2Chain> chain) {
    formulas.push_back(make_symbolic_formula(
        "M36",
        "M36 = [C4C5C6 + S4S6, -C4C5S6 + C4C6, C4S5; C6S4C5 - C4S6, -S4S6C5 - C4S6, -S4S5; "
        "S5C6, -S5S6, -C5]",
        "R36 = R03⁻¹ R06 with θ4 = q4 + 270°, θ5 = q5 + 90°: third column (S4C5, -C4C5, S5), "
        "third row (C5C6, -C5S6, S5)",
        "the printed M36 drops the DH offsets θ4 = q4 + 270° and θ5 = q5 + 90°",
        [chain] { return readings(*chain, printed_m36(*chain), chain->R_3_6); }));
    formulas.push_back(make_symbolic_formula(
        "M36 without the offsets", "the same M36, against the wrist with θ4 = q4, θ5 = q5",
        "Rz(q4) Rx(90°) Rz(q5) Rx(90°) Rz(q6)",
        "even without the offsets three entries of the printed M36 are wrong: (1,2) has C4C6 where "
        "S4C6 belongs, (2,2) -C4S6 where -C4C6 belongs, and (2,3) the wrong sign",
        [chain] { return readings(*chain, printed_m36(*chain), chain->R_3_6_no_offsets); }));
}

// Rx(θ1e) Ry(θ2e) Rz(θ3e), the notes' XYZ Euler matrix, in three angles of its own.
void add_euler_matrix(std::vector<Part2Formula>& formulas) {
    formulas.push_back(make_symbolic_formula(
        "R_e(2,2) and R_e(3,2)",
        "R_e = [C2C3, -C2S3, S2; C1S3 + C3S1S2, C1C3 + S1S2S3, -C2S1; S1S3 - C1C3S2, S2C3, C2C1] "
        "(Ci = cos θie)",
        "R_e = Rx(θ1e) Ry(θ2e) Rz(θ3e): R_e(2,2) = C1C3 - S1S2S3, R_e(3,2) = C3S1 + C1S2S3",
        "R_e(2,2) has + S1S2S3 where - S1S2S3 belongs, and R_e(3,2) reads S2C3 for C3S1 + C1S2S3",
        [] {
            SymbolicReadings r;
            for (int i = 1; i <= 3; ++i) r.angles.push_back(GiNaC::symbol("q" + std::to_string(i)));
            r.symbols.q = r.angles;
            const auto C = [&](int i) { return cos(r.angles[i - 1]); };
            const auto S = [&](int i) { return sin(r.angles[i - 1]); };
            r.correct = matrix{
                {C(2) * C(3), -C(2) * S(3), S(2)},
                {C(1) * S(3) + S(1) * S(2) * C(3), C(1) * C(3) - S(1) * S(2) * S(3), -S(1) * C(2)},
                {S(1) * S(3) - C(1) * S(2) * C(3), S(1) * C(3) + C(1) * S(2) * S(3), C(1) * C(2)}};
            r.printed = r.correct;
            r.printed(1, 1) = C(1) * C(3) + S(1) * S(2) * S(3);
            r.printed(2, 1) = S(2) * C(3);
            return r;
        }));
}

// x_p, θ1 and θ1's atan2: the wrist centre of M06 = [.. C1w; .. S1w; .. h].
void add_wrist_centre(std::vector<Part2Formula>& formulas,
                      std::shared_ptr<const Part2Chain> chain) {
    formulas.push_back(make_symbolic_formula(
        "x_p", "x_p = C1(Q2 + w), y_p = S1(Q2 + w)",
        "x_p = C1·w, y_p = S1·w (w = d3 = q3 + 0.50 m)",
        "x_p and y_p add Q2, the carriage's joint, to the arm length: they should read d3 = w "
        "alone",
        [chain] {
            const Part2Chain& c = *chain;
            return readings(c, matrix{{c.C(1) * (c.q(2) + c.w()), c.S(1) * (c.q(2) + c.w())}},
                            matrix{{c.C(1) * c.w(), c.S(1) * c.w()}});
        }));
    formulas.push_back(make_symbolic_formula(
        "θ1 = tan⁻¹(x_p/y_p)", "θ1 = tan⁻¹(x_p / y_p), i.e. atan2(x_p, y_p)",
        "θ1 = atan2(y_p, x_p)", "the arguments of θ1's arctangent are swapped", [chain] {
            const Part2Chain& c = *chain;
            const ex x = c.C(1) * c.w(), y = c.S(1) * c.w();
            return readings(c, matrix{{x, y}}, matrix{{y, x}});
        }));
    formulas.push_back(make_symbolic_formula(
        "θ1 = atan2(S1(Q2+w), S1(Q2+w))", "theta1 = atan2(S1(Q2+w), S1(Q2+w))",
        "atan2(S1(Q2+w), C1(Q2+w))", "the second argument should hold C1, not S1", [chain] {
            const Part2Chain& c = *chain;
            const ex r = c.q(2) + c.w();
            return readings(c, matrix{{c.S(1) * r, c.S(1) * r}}, matrix{{c.S(1) * r, c.C(1) * r}});
        }));
}

// The table's q2, q3 and q5's root, read with the notes' own h, w and R36.
void add_table_entries(std::vector<Part2Formula>& formulas,
                       std::shared_ptr<const Part2Chain> chain) {
    formulas.push_back(make_symbolic_formula(
        "q2, q3 with the notes' h and w",
        "q2 = R06(3,4) - h, q3 = ±sqrt(R06(1,4)² + R06(2,4)²) - w",
        "q2 = R06(3,4) - 0.80 m, q3 = ±r - 0.50 m (h = d2 = q2 + 0.80 m, w = d3 = q3 + 0.50 m)",
        "the table subtracts h and w, which its own M06 (C1w, S1w, h) reads as d2 and d3: in the "
        "notes' meaning R06(3,4) - h and r - w are 0; the constants 0.80 m and 0.50 m belong there",
        [chain] {
            const Part2Chain& c = *chain;
            // R06(3,4) = h and r = w, from the notes' M06
            return readings(c, matrix{{c.h() - c.h(), c.w() - c.w()}},
                            matrix{{c.h() - GiNaC::numeric(4, 5), c.w() - GiNaC::numeric(1, 2)}});
        }));
    formulas.push_back(
        make_symbolic_formula("q5's root", "q5 = atan2(R36(3,3), ±sqrt(1 - R36(3,3)))",
                              "q5 = atan2(R36(3,3), ±√(1 - R36(3,3)²)), R36(3,3) = S5",
                              "the root lacks its square: √(1 - R36(3,3)²) = |C5|", [chain] {
                                  const Part2Chain& c = *chain;
                                  const ex R33 = c.R_3_6(2, 2);
                                  return readings(c, matrix{{GiNaC::sqrt(1 - R33)}},
                                                  matrix{{GiNaC::sqrt(1 - GiNaC::pow(R33, 2))}});
                              }));
}

const CourseNotesLayout kPart2DerivationLayout{2, false, SlipLineDetail::SlipOnly, "", ""};

}  // namespace

std::vector<CourseNotesFormula<PaulIkResult>> course_notes_part2_derivation(
    const Robot& course_robot) {
    const std::shared_ptr<const Part2Chain> chain = make_part2_chain(course_robot);
    std::vector<Part2Formula> formulas;
    add_m36(formulas, chain);
    add_euler_matrix(formulas);
    add_wrist_centre(formulas, chain);
    add_table_entries(formulas, chain);
    return formulas;
}

nlohmann::json print_course_notes_part2_derivation(const Robot& course_robot,
                                                   const PaulIkResult& paul) {
    return print_course_notes(
        kPart2DerivationLayout,
        evaluate_course_notes(course_notes_part2_derivation(course_robot), paul));
}

}  // namespace robomech
