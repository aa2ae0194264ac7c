// SPDX-License-Identifier: MIT
// The wrist's joint values read off the symbolic R36, as the notes derive them by hand: in a
// spherical wrist one entry of R36 is ±S5 (or ±C5) alone, the other two entries of its column
// are ±S4·C5 and ±C4·C5 and those of its row ±S6·C5 and ±C6·C5 (the course robot: third column
// (S4C5, -C4C5, S5), third row (C5C6, -C5S6, S5)). Which entry is which, and every sign, is found
// by inspecting R36's expressions, so the atan2 table below holds for any such wrist:
//   q5 = atan2(R33, ±√(1 - R33²)),  q4 = atan2(±R13, ∓R23),  q6 = atan2(∓R32, ±R31)
// with one sign per branch: branch 1 takes C5 > 0 (the factor the column and row share),
// branch 2 C5 < 0. Tests: tests/symbolic/symbolic_wrist_test.cpp (both branches give back the
// wrist's joint values at random configurations of the course robot and of random wrists).
#pragma once

#include <ginac/ginac.h>

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace robomech::symbolic {

// entry (row, col) of R36 (0-based) = sign · trig(variable) [· the shared factor]
struct WristEntry {
    int row = 0, col = 0;
    int sign = 1;
    bool sine = true;  // sin or cos of the variable
};

struct SymbolicWristSolution {
    // Indices into the caller's wrist variables (0, 1, 2 for q4, q5, q6): the middle one is
    // alone in an entry, the column one shares that entry's column, the row one its row.
    int middle = 1, column_variable = 0, row_variable = 2;
    WristEntry middle_entry;                // ±S5 or ±C5
    WristEntry column_sine, column_cosine;  // ±S4·C5, ±C4·C5 (the factor: the other trig of q5)
    WristEntry row_sine, row_cosine;        // ±S6·C5, ±C6·C5
    // "q5 = atan2(R36(3,3), √(1 - R36(3,3)²))": [branch][wrist variable, in the caller's order].
    // Branch 0: the shared factor (C5 for the course robot) positive; branch 1: negative.
    std::array<std::array<std::string, 3>, 2> formulas;
};

// R36's structure as above, the variables given in joint order (q4, q5, q6) and `matrix_name`
// naming the entries in the formulas ("R36" -> "R36(3,3)", indices from 1 as in the notes).
// Empty when R36 has no such entry (a wrist whose axes do not meet at right angles).
std::optional<SymbolicWristSolution> find_symbolic_wrist_solution(
    const GiNaC::matrix& R_3_6, const std::vector<GiNaC::symbol>& wrist_variables,
    const std::string& matrix_name = "R36");

// The wrist variables (rad, in the caller's order) that branch 0 or 1's formulas give on a
// numeric R36: the same atan2 table, evaluated.
Eigen::Vector3d evaluate_wrist_solution(const SymbolicWristSolution& solution,
                                        const Eigen::Matrix3d& R_3_6, int branch);

}  // namespace robomech::symbolic
