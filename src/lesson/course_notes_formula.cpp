// SPDX-License-Identifier: MIT
#include "lesson/course_notes_formula.hpp"

#include <stdexcept>

#include "symbolic/evaluate.hpp"
#include "symbolic/notes_text.hpp"
#include "symbolic/radicals.hpp"
#include "symbolic/trig_simplify.hpp"

namespace robomech {

std::vector<std::string> compare_symbolically(const SymbolicReadings& readings) {
    const GiNaC::matrix &printed = readings.printed, &correct = readings.correct;
    if (printed.rows() != correct.rows() || printed.cols() != correct.cols())
        throw std::logic_error("compare_symbolically: the two readings differ in size");
    std::vector<std::string> differences;
    const bool scalar = printed.rows() == 1 && printed.cols() == 1;
    for (unsigned r = 0; r < printed.rows(); ++r) {
        for (unsigned c = 0; c < printed.cols(); ++c) {
            const GiNaC::ex in_q =
                symbolic::simplify_trig(symbolic::simplify_radicals(symbolic::expand_definitions(
                                            printed(r, c) - correct(r, c), readings.symbols)),
                                        readings.angles);
            if (in_q.is_zero()) continue;
            const std::string text = symbolic::to_notes_text(
                symbolic::simplify_trig(symbolic::collapse_definitions(in_q, readings.symbols),
                                        readings.angles),
                readings.symbols);
            differences.push_back(scalar ? text
                                         : "(" + std::to_string(r + 1) + "," +
                                               std::to_string(c + 1) + "): " + text);
        }
    }
    return differences;
}

}  // namespace robomech
