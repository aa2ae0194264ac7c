// SPDX-License-Identifier: MIT
// The course notes' Part 2 derivation, formula by formula, as printed and as it should read, each
// judged symbolically (SymbolicReadings): the printed M36, the Euler matrix R_e, the wrist
// centre x_p and θ1, the atan2 of θ1, q5's root and the table's q2, q3 read with the notes' own h
// and w (h = d2 = q2 + 0.80 m, w = d3 = q3 + 0.50 m). The hand table NS1..NS4 itself is
// evaluated numerically (course_notes.hpp, course_notes_part2_hand_table); together they are
// printed by print_course_notes_part2 and
// print_course_notes_part2_derivation. Tests: tests/lessons/course_notes_part2_test.cpp.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "kinematics/paul_inverse_kinematics.hpp"
#include "lesson/course_notes_formula.hpp"
#include "lesson/course_notes_report.hpp"
#include "model/robot.hpp"

namespace robomech {

// Every formula here has `symbolic` readings and no numeric evaluator: its judgement holds for
// every configuration, so the state (the lesson's inverse kinematics) is not read.
std::vector<CourseNotesFormula<PaulIkResult>> course_notes_part2_derivation(
    const Robot& course_robot);

// Prints each derivation formula whose readings differ, with printed - correct as the notes
// would write it; returns them as JSON (print_course_notes). Lesson 2 calls it after
// print_course_notes_part2 (the hand table).
nlohmann::json print_course_notes_part2_derivation(const Robot& course_robot,
                                                   const PaulIkResult& paul);

}  // namespace robomech
