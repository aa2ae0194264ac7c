// SPDX-License-Identifier: MIT
// One formula of the course notes: as printed, as it should read, the slip in one line, and an
// evaluator for each at a state. Every Part (course_notes.hpp for Parts 1-3,
// course_notes_part4.hpp, course_notes_part5.hpp) gives its formulas as a table of these, and one
// printer (course_notes_report.hpp) judges and prints any Part's table at a state.
#pragma once

#include <ginac/ginac.h>

#include <Eigen/Core>
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "symbolic/symbolic_chain.hpp"

namespace robomech {

// Both readings of a formula as expressions (symbolic/), for a judgement that no choice of
// numbers can fool: at Qin h = w, so a w printed where h belongs agrees in value there, but
// w - h does not simplify to 0.
struct SymbolicReadings {
    GiNaC::matrix printed, correct;     // of the same size (a scalar is 1x1)
    symbolic::ChainSymbols symbols;     // what they are written in (names and their definitions)
    std::vector<GiNaC::symbol> angles;  // the revolute variables, for Ci² + Si² = 1
    // What the readings cover when it is less than the formula's numbers do ("the arm, links
    // 1..3"); printed beside the difference. Empty: all of it.
    std::string scope;
};

// Entry by entry, printed - correct with every named quantity replaced by its definition and
// simplified: "" where it is 0, else the difference as the notes would write it ("(3,4): w - h"
// for a matrix, the bare expression for a scalar). Empty when they are equal.
std::vector<std::string> compare_symbolically(const SymbolicReadings& readings);

// `printed_value` and `correct_value` evaluate both readings at a state, as matrices of the same
// size (a scalar is 1x1); both are empty when the slip is in the words rather than in a formula
// that can be evaluated. `symbolic`, where given, writes both readings as expressions; the
// judgement is then symbolic (the numbers are still shown). The strings are plain UTF-8 for the
// reader.
template <typename State>
struct CourseNotesFormula {
    std::string name;     // what it computes: "M34", "case 2 time (triangular)", ...
    std::string printed;  // as printed in the notes
    std::string correct;  // as it should read (the library's formula)
    std::string slip;     // what is wrong, in one line; empty when the printed formula is right
    std::function<Eigen::MatrixXd(const State&)> printed_value;
    std::function<Eigen::MatrixXd(const State&)> correct_value;
    std::function<SymbolicReadings()> symbolic;
};

// A formula judged at one state: `difference` is the largest absolute gap between the printed and
// the correct value (0 when there is nothing to evaluate).
struct EvaluatedFormula {
    std::string name, printed, correct, slip;
    bool evaluated = false;
    Eigen::MatrixXd printed_value, correct_value;  // empty when not evaluated
    double difference = 0.0;
    bool agrees = true;  // the gap is round-off: at most kAgreementTol of max(1, |correct value|)
    std::string unit;    // of the values (" m", " s", ...), for a line that shows them
    std::string where;   // the state in words, for a line that shows the values
    // The symbolic judgement, where the formula has one: it decides whether the slip shows.
    bool judged_symbolically = false;
    std::vector<std::string> symbolic_difference;  // compare_symbolically's; empty: identical
    std::string symbolic_scope;                    // the readings' scope, empty: all of it
};

// The largest gap still read as round-off, relative to max(1, |correct value|).
inline constexpr double kCourseNotesAgreementTol = 1e-9;

template <typename State>
EvaluatedFormula evaluate_course_notes_formula(const CourseNotesFormula<State>& f,
                                               const State& state) {
    EvaluatedFormula e;
    e.name = f.name;
    e.printed = f.printed;
    e.correct = f.correct;
    e.slip = f.slip;
    if (f.symbolic) {
        e.judged_symbolically = true;
        const SymbolicReadings readings = f.symbolic();
        e.symbolic_difference = compare_symbolically(readings);
        e.symbolic_scope = readings.scope;
    }
    if (!f.printed_value) {
        e.agrees = e.judged_symbolically ? e.symbolic_difference.empty() : f.slip.empty();
        return e;
    }
    e.evaluated = true;
    e.printed_value = f.printed_value(state);
    e.correct_value = f.correct_value(state);
    e.difference = (e.printed_value - e.correct_value).cwiseAbs().maxCoeff();
    const double scale = std::max(1.0, e.correct_value.cwiseAbs().maxCoeff());
    e.agrees = e.difference <= kCourseNotesAgreementTol * scale;
    return e;
}

// Every formula of a Part's table at one state, in the table's order.
template <typename State>
std::vector<EvaluatedFormula> evaluate_course_notes(
    const std::vector<CourseNotesFormula<State>>& formulas, const State& state) {
    std::vector<EvaluatedFormula> evaluated;
    for (const CourseNotesFormula<State>& f : formulas)
        evaluated.push_back(evaluate_course_notes_formula(f, state));
    return evaluated;
}

}  // namespace robomech
