// SPDX-License-Identifier: MIT
// The symbolic judgement of a notes formula: a slip that vanishes at the chosen numbers (w where
// h belongs, at Qin where h = w = 0.9 m) is still found and printed as its difference; a
// printed formula equal to the correct one only after Ci² + Si² = 1 is judged identical.
#include <catch2/catch.hpp>
#include <iostream>
#include <sstream>

#include "io/robot_file.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/course_notes_report.hpp"
#include "lesson/symbolic_forms.hpp"

using namespace robomech;

namespace {

struct NoState {};

// h and w of the course robot, from its symbolic chain.
symbolic::SymbolicChainPoses course_chain() {
    const Robot robot = load_default_robot();
    return symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
}

// GiNaC symbols are equal only to themselves: the readings use `chain`'s, which must be the
// chain whose definitions judge them.
CourseNotesFormula<NoState> make_formula(const symbolic::SymbolicChainPoses& chain,
                                         const std::string& slip, GiNaC::ex printed,
                                         GiNaC::ex correct) {
    CourseNotesFormula<NoState> f;
    f.name = "d";
    f.printed = "printed";
    f.correct = "correct";
    f.slip = slip;
    // Equal in value at the state the numbers are taken at (h = w there).
    f.printed_value = [](const NoState&) { return Eigen::MatrixXd::Constant(1, 1, 0.9); };
    f.correct_value = f.printed_value;
    f.symbolic = [=] {
        return SymbolicReadings{GiNaC::matrix{{printed}}, GiNaC::matrix{{correct}}, chain.symbols,
                                symbolic::revolute_variables(load_default_robot(), chain.symbols)};
    };
    return f;
}

std::string printed_lines(const CourseNotesFormula<NoState>& f, nlohmann::json& json) {
    std::ostringstream out;
    std::streambuf* old = std::cout.rdbuf(out.rdbuf());
    CourseNotesLayout layout;
    layout.part = 1;
    json = print_course_notes(layout, evaluate_course_notes<NoState>({f}, NoState{}));
    std::cout.rdbuf(old);
    return out.str();
}

}  // namespace

TEST_CASE("a slip that vanishes at the numbers is found symbolically") {
    const symbolic::SymbolicChainPoses chain = course_chain();
    const GiNaC::ex h = chain.symbols.named[0], w = chain.symbols.named[1];
    nlohmann::json json;
    const std::string text = printed_lines(make_formula(chain, "w where h belongs", w, h), json);
    CAPTURE(text);
    CHECK(text.find("w where h belongs") != std::string::npos);
    CHECK(text.find("printed - correct: -h + w") != std::string::npos);
    REQUIRE(json[0]["symbolic_difference"].size() == 1);
}

TEST_CASE("a printed formula equal after C² + S² = 1 is identical, and no slip shows") {
    const symbolic::SymbolicChainPoses chain = course_chain();
    const GiNaC::symbol& q1 = chain.symbols.q[0];
    const GiNaC::ex h = chain.symbols.named[0];
    const GiNaC::ex printed = h * GiNaC::pow(GiNaC::cos(q1), 2) + h * GiNaC::pow(GiNaC::sin(q1), 2);
    nlohmann::json json;
    const std::string text = printed_lines(make_formula(chain, "", printed, h), json);
    CHECK(text.find("Course notes") == std::string::npos);
    CHECK(json[0]["symbolic_difference"].empty());
}

TEST_CASE("a formula marked right whose readings differ symbolically is a transcription error") {
    const symbolic::SymbolicChainPoses chain = course_chain();
    const GiNaC::ex h = chain.symbols.named[0], w = chain.symbols.named[1];
    nlohmann::json json;
    const std::string text = printed_lines(make_formula(chain, "", w, h), json);
    CAPTURE(text);
    CHECK(text.find("readings differ (a") != std::string::npos);
}
