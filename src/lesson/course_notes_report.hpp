// SPDX-License-Identifier: MIT
// The notes' Part 3 formulas next to the library's: a table of each formula as printed and how it
// fares at the lesson's state (agrees, off by how much, or a slip of wording), then one line per
// slip. Lessons 3 and 4 print their formulas through it.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "lesson/course_notes.hpp"

namespace robomech {

// Prints the table and the slip lines; returns them as JSON (name, printed, correct, slip,
// difference).
nlohmann::json print_part3_formulas(const std::vector<PrintedPart3Formula>& formulas,
                                    const Part3State& state);

}  // namespace robomech
