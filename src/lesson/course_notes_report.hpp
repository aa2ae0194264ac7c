// SPDX-License-Identifier: MIT
// The one printer of the course notes' formulas: it judges a Part's table at a state
// (course_notes_formula.hpp) and prints what the notes get wrong there, in the same words for
// every Part ("Course notes, Part <part>, <name>: ..."), and returns the formulas as JSON. Lessons
// 1 (Part 1), 2 (Part 2), 3 and 4 (Part 3), 5 (Part 4) and 6 (Part 5) print their notes through
// it, each with one call of its Part's print_course_notes_part* function.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lesson/course_notes_formula.hpp"

namespace robomech {

// What a slip says after "Course notes, Part <part>, <name>: ", each labelled part on lines of
// its own ("    right    ...").
enum class SlipLineDetail {
    SlipOnly,           // "<slip>."
    LargestEntry,       // "<slip>." / "off by   1.3660 in the largest entry; the correct <name> is
                        //  printed above"
    BothValues,         // "printed <printed> gives <value><unit>" / "right <correct> gives ..." /
                        //  "at <where>" / "why <slip>." (scalars)
    JointsAndToolMiss,  // "the printed formulas give <where>" / "misses the goal by <difference>
                        //  in M0t's largest entry" / "why <slip>." (Part 2)
};

// How one Part is printed; each Part's file holds its own as data.
struct CourseNotesLayout {
    int part = 0;
    bool overview_table = false;  // "quantity | as printed | here" (agrees, off by, wording) first
    SlipLineDetail detail = SlipLineDetail::SlipOnly;
    std::string when_none_shows;  // printed when no slip shows at this state; "" prints nothing
    std::string
        right_ones_intro;  // when given, one paragraph "<intro>: <names of the right ones>."
};

// A slip is reported when it shows at this state: a slip of wording always, an evaluated one when
// the printed value does not agree; a formula marked right whose readings differ is reported as
// a transcription error. Every line is wrapped at kNarrationWidth. Returns one JSON object per
// formula, in the table's order: name, printed, correct, slip, difference, printed_value and
// correct_value (a number for a 1x1 value, rows for a matrix, null when there is nothing to
// evaluate).
nlohmann::json print_course_notes(const CourseNotesLayout& layout,
                                  const std::vector<EvaluatedFormula>& formulas);

// The one slip's text, its lines wrapped, without a final newline; empty when the formula's slip
// does not show.
std::string make_slip_line(const CourseNotesLayout& layout, const EvaluatedFormula& formula);

}  // namespace robomech
