// SPDX-License-Identifier: MIT
// How a lesson shows a symbolic form (symbolic/): in the terminal as the notes write it, aligned
// and at most 96 columns wide, and in its JSON twice — "symbolic" in GiNaC's plain syntax, in
// the joint variables alone (a reader can evaluate it: GiNaC's parser reads it back), and
// "symbolic_latex" for the report, which renders it with KaTeX. Every form a lesson prints goes
// through a SymbolicForms, so the two never drift apart.
#pragma once

#include <ginac/ginac.h>

#include <nlohmann/json.hpp>
#include <string>

#include "model/robot.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace robomech {

// The course's names for the course robot's lengths (h = d2 = q2 + 0.80 m, w = d3 = q3 + 0.50 m,
// the notes' meaning in every lesson); di = qi + d written out for any other robot.
symbolic::SymbolStyle make_lesson_symbol_style(const Robot& robot);

// Whether a robot's forms are printed: up to symbolic::kMaxPrintedJoints joints.
bool prints_symbolic_forms(const Robot& robot);

class SymbolicForms {
public:
    explicit SymbolicForms(const symbolic::ChainSymbols& symbols) : symbols_(symbols) {}

    // Prints "name =" and the matrix, as a grid when it fits in 96 columns, else entry by entry
    // ("name(1,4) = ..."), long entries wrapped at a + or -; and keeps it for the JSON.
    void print(const std::string& name, const GiNaC::matrix& m);
    // A scalar form: "name = ...", wrapped likewise.
    void print(const std::string& name, const GiNaC::ex& e);
    // Kept for the JSON without printing.
    void keep(const std::string& name, const GiNaC::matrix& m);
    void keep(const std::string& name, const GiNaC::ex& e);

    // {"symbolic": {name: plain}, "symbolic_latex": {name: latex}}, matrices as arrays of rows;
    // merge it into the lesson's JSON document.
    nlohmann::json to_json() const;

    // The key naming every variable the forms use ("C1 = cos q1, ..., h = q2 + 0.8 m").
    std::string describe_symbols() const;

private:
    const symbolic::ChainSymbols& symbols_;
    nlohmann::json plain_ = nlohmann::json::object();
    nlohmann::json latex_ = nlohmann::json::object();
};

// One expression written as the notes write it, wrapped to `width` columns after `indent`
// spaces on the continuation lines, each continuation starting with its + or -.
std::string wrap_expression(const std::string& text, std::size_t first_width, std::size_t width,
                            std::size_t indent);

}  // namespace robomech
