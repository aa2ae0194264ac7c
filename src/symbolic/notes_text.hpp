// SPDX-License-Identifier: MIT
// The symbolic forms written out three ways: as the notes write them (C1, S1, h, decimals:
// "-C1*S4*w + 0.1"), in LaTeX for the report (C_{1} S_{4}), and in GiNaC's plain syntax in the
// joint variables alone ("cos(q1)*(4/5+q2)"), which GiNaC's parser reads back and a lesson's
// JSON carries so that a reader can evaluate it.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "symbolic/symbolic_chain.hpp"

namespace robomech::symbolic {

// The most joints whose chain a lesson prints symbolically: beyond seven the entries of M0t run
// to hundreds of terms, which teach nothing on a page (the library computes them all the same).
constexpr int kMaxPrintedJoints = 7;

// Ci and Si for cos(qi) and sin(qi), the named lengths by name, exact decimals as decimals and
// any other fraction to six significant digits (to_plain keeps it exact).
std::string to_notes_text(const GiNaC::ex& e, const ChainSymbols& symbols);
// The same in LaTeX: C_{1} S_{4}, the decimals kept (0.8, not \frac{4}{5}).
std::string to_latex(const GiNaC::ex& e, const ChainSymbols& symbols);
// The definitions substituted, in GiNaC's own syntax: parse_plain reads it back.
std::string to_plain(const GiNaC::ex& e, const ChainSymbols& symbols);
// Reads a to_plain string (in q1..qn) back into an expression of symbols.q.
GiNaC::ex parse_plain(const std::string& text, const ChainSymbols& symbols);

// Each entry of m written by `write_entry` (to_notes_text, to_latex or to_plain), row by row.
std::vector<std::vector<std::string>> write_entries(
    const GiNaC::matrix& m, const ChainSymbols& symbols,
    std::string (*write_entry)(const GiNaC::ex&, const ChainSymbols&));

}  // namespace robomech::symbolic
