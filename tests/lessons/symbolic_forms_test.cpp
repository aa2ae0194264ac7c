// SPDX-License-Identifier: MIT
// A lesson's symbolic forms: the JSON's plain strings read back to the same numbers, the
// terminal form stays within 96 columns, long expressions wrap at a term.
#include "lesson/symbolic_forms.hpp"

#include <catch2/catch.hpp>
#include <iostream>
#include <sstream>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/notes_text.hpp"

using namespace robomech;

namespace {

// What `print` writes to the terminal.
template <typename Print>
std::string captured(Print print) {
    std::ostringstream out;
    std::streambuf* old = std::cout.rdbuf(out.rdbuf());
    print();
    std::cout.rdbuf(old);
    return out.str();
}

}  // namespace

TEST_CASE("the JSON's plain M0t evaluates to M0t, and every printed line fits 96 columns") {
    const Robot robot = load_default_robot();
    const auto poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    SymbolicForms forms(poses.symbols);
    const std::string text = captured([&] {
        for (int i = 1; i <= robot.dof(); ++i) forms.print("M0" + std::to_string(i), poses.M_0[i]);
        forms.print("M0t", poses.M_0_t);
    });
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        CAPTURE(line);
        CHECK(line.size() <= 96);
    }
    const nlohmann::json json = forms.to_json();
    REQUIRE(json.contains("symbolic_latex"));
    test::RandomStates random(8);
    for (int k = 0; k < 20; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::Matrix4d M_0_t = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) {
                const std::string plain = json["symbolic"]["M0t"][r][c];
                CAPTURE(k, r, c, plain);
                CHECK(std::abs(symbolic::evaluate(symbolic::parse_plain(plain, poses.symbols),
                                                  poses.symbols, q) -
                               M_0_t(r, c)) <= kKinematicsTol);
            }
    }
}

TEST_CASE("wrap_expression breaks before a term and keeps every piece") {
    const std::string text = "C1*C5*C6 + S1*C4*S6 + S1*S4*S5*C6 - 0.1*C1*S5 + C1*w";
    const std::string wrapped = wrap_expression(text, 20, 24, 4);
    std::istringstream lines(wrapped);
    std::string joined, line;
    int count = 0;
    while (std::getline(lines, line)) {
        CHECK(line.size() <= 24);
        joined += (count++ ? " " : "") + line.substr(line.find_first_not_of(' '));
    }
    CHECK(count > 1);
    CHECK(joined == text);
}

TEST_CASE("the lesson's names are the notes' h and w for the course robot only") {
    const Robot robot = load_default_robot();
    CHECK(make_lesson_symbol_style(robot).prismatic_length_names.at(1) == "h");
    test::RandomStates random(9);
    CHECK(make_lesson_symbol_style(random.chain(3)).prismatic_length_names.empty());
    CHECK(prints_symbolic_forms(random.chain(symbolic::kMaxPrintedJoints)));
    CHECK_FALSE(prints_symbolic_forms(random.chain(symbolic::kMaxPrintedJoints + 1)));
}
