// SPDX-License-Identifier: MIT
#include "symbolic/symbolic_wrist.hpp"

#include <fmt/format.h>

#include <cmath>

namespace robomech::symbolic {
namespace {

GiNaC::ex trig(bool sine, const GiNaC::symbol& x) { return sine ? GiNaC::sin(x) : GiNaC::cos(x); }

bool equal(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }

// entry == sign · trig(x) · factor for one sign and one of sin, cos: which.
std::optional<WristEntry> match_entry(const GiNaC::matrix& R, int row, int col,
                                      const GiNaC::symbol& x, const GiNaC::ex& factor) {
    for (const bool sine : {true, false})
        for (const int sign : {1, -1})
            if (equal(R(row, col), sign * trig(sine, x) * factor))
                return WristEntry{row, col, sign, sine};
    return std::nullopt;
}

// The two other entries of a column (or row) as ±sin(x)·factor and ±cos(x)·factor, for one x
// among the variables other than `except`: which x, and the two entries.
struct PairMatch {
    int variable;
    WristEntry sine, cosine;
};
std::optional<PairMatch> match_pair(const GiNaC::matrix& R, const WristEntry& middle,
                                    bool along_column, const std::vector<GiNaC::symbol>& vars,
                                    int except, const GiNaC::ex& factor) {
    std::vector<std::pair<int, int>> cells;
    for (int k = 0; k < 3; ++k) {
        if (k == (along_column ? middle.row : middle.col)) continue;
        cells.push_back(along_column ? std::make_pair(k, middle.col)
                                     : std::make_pair(middle.row, k));
    }
    for (int v = 0; v < 3; ++v) {
        if (v == except) continue;
        const auto a = match_entry(R, cells[0].first, cells[0].second, vars[v], factor);
        const auto b = match_entry(R, cells[1].first, cells[1].second, vars[v], factor);
        if (a && b && a->sine != b->sine)
            return a->sine ? PairMatch{v, *a, *b} : PairMatch{v, *b, *a};
    }
    return std::nullopt;
}

std::string signed_entry(const std::string& name, const WristEntry& e, int sign) {
    return fmt::format("{}{}({},{})", e.sign * sign > 0 ? "" : "-", name, e.row + 1, e.col + 1);
}

void write_formulas(SymbolicWristSolution& s, const std::vector<GiNaC::symbol>& vars,
                    const std::string& name) {
    for (int branch = 0; branch < 2; ++branch) {
        const int eps = branch == 0 ? 1 : -1;
        const std::string m = signed_entry(name, s.middle_entry, 1);
        const std::string plain =
            fmt::format("{}({},{})", name, s.middle_entry.row + 1, s.middle_entry.col + 1);
        const std::string root = fmt::format("{}√(1 - {}²)", eps > 0 ? "" : "-", plain);
        s.formulas[branch][s.middle] = vars[s.middle].get_name() + " = atan2(" +
                                       (s.middle_entry.sine ? m + ", " + root : root + ", " + m) +
                                       ")";
        s.formulas[branch][s.column_variable] = fmt::format(
            "{} = atan2({}, {})", vars[s.column_variable].get_name(),
            signed_entry(name, s.column_sine, eps), signed_entry(name, s.column_cosine, eps));
        s.formulas[branch][s.row_variable] =
            fmt::format("{} = atan2({}, {})", vars[s.row_variable].get_name(),
                        signed_entry(name, s.row_sine, eps), signed_entry(name, s.row_cosine, eps));
    }
}

}  // namespace

std::optional<SymbolicWristSolution> find_symbolic_wrist_solution(
    const GiNaC::matrix& R_3_6, const std::vector<GiNaC::symbol>& wrist_variables,
    const std::string& matrix_name) {
    if (wrist_variables.size() != 3 || R_3_6.rows() != 3 || R_3_6.cols() != 3) return std::nullopt;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            for (int y = 0; y < 3; ++y) {
                const auto middle = match_entry(R_3_6, row, col, wrist_variables[y], 1);
                if (!middle) continue;
                // the column's and row's shared factor: the other trig of the middle variable
                const GiNaC::ex factor = trig(!middle->sine, wrist_variables[y]);
                const auto column = match_pair(R_3_6, *middle, true, wrist_variables, y, factor);
                const auto line = match_pair(R_3_6, *middle, false, wrist_variables, y, factor);
                if (!column || !line || column->variable == line->variable) continue;
                SymbolicWristSolution s;
                s.middle = y;
                s.column_variable = column->variable;
                s.row_variable = line->variable;
                s.middle_entry = *middle;
                s.column_sine = column->sine;
                s.column_cosine = column->cosine;
                s.row_sine = line->sine;
                s.row_cosine = line->cosine;
                write_formulas(s, wrist_variables, matrix_name);
                return s;
            }
    return std::nullopt;
}

Eigen::Vector3d evaluate_wrist_solution(const SymbolicWristSolution& s,
                                        const Eigen::Matrix3d& R_3_6, int branch) {
    const double eps = branch == 0 ? 1.0 : -1.0;
    const auto value = [&](const WristEntry& e) { return e.sign * R_3_6(e.row, e.col); };
    const double m = value(s.middle_entry);
    // |m| may pass 1 by round-off: the root of a negative number would be NaN
    const double root = eps * std::sqrt(std::max(0.0, 1.0 - m * m));
    Eigen::Vector3d q;
    q[s.middle] = s.middle_entry.sine ? std::atan2(m, root) : std::atan2(root, m);
    q[s.column_variable] = std::atan2(eps * value(s.column_sine), eps * value(s.column_cosine));
    q[s.row_variable] = std::atan2(eps * value(s.row_sine), eps * value(s.row_cosine));
    return q;
}

}  // namespace robomech::symbolic
