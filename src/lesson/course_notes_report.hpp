// SPDX-License-Identifier: MIT
// The notes' printed formulas next to the library's: a table of each formula as printed and how
// it fares at the lesson's state (agrees, off by how much, or a slip of wording), then one line
// per slip. Lessons 3, 4 (Part 3) and 6 (Part 5) print their formulas through it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lesson/course_notes.hpp"

namespace robomech {

// A printed formula evaluated at one state: `difference` is the largest absolute gap between the
// printed and the library's value (0 when there is nothing to evaluate).
struct EvaluatedFormula {
    std::string name, printed, correct, slip;
    bool evaluated = false;
    double difference = 0.0;
    bool agrees = true;  // the gap is round-off: at most 1e-9 of max(1, |library's value|)
};

template <typename State>
std::vector<EvaluatedFormula> evaluate_printed_formulas(
    const std::vector<PrintedStateFormula<State>>& formulas, const State& state) {
    std::vector<EvaluatedFormula> evaluated;
    for (const PrintedStateFormula<State>& f : formulas) {
        EvaluatedFormula e{f.name, f.printed, f.correct, f.slip};
        if (f.printed_value) {
            const Eigen::MatrixXd correct = f.correct_value(state);
            e.evaluated = true;
            e.difference = (f.printed_value(state) - correct).cwiseAbs().maxCoeff();
            const double scale = std::max(1.0, correct.cwiseAbs().maxCoeff());
            e.agrees = e.difference <= 1e-9 * scale;
        } else {
            e.agrees = f.slip.empty();
        }
        evaluated.push_back(e);
    }
    return evaluated;
}

// Prints the table and the slip lines ("Course notes, Part <part>, <name>: <slip>."); returns
// them as JSON (name, printed, correct, slip, difference).
nlohmann::json print_course_notes_formulas(int part, const std::vector<EvaluatedFormula>& formulas);

inline nlohmann::json print_part3_formulas(const std::vector<PrintedPart3Formula>& formulas,
                                           const Part3State& state) {
    return print_course_notes_formulas(3, evaluate_printed_formulas(formulas, state));
}

}  // namespace robomech
