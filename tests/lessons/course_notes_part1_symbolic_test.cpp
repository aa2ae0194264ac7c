// SPDX-License-Identifier: MIT
// The notes' Part 1 matrices judged symbol by symbol: each printed matrix, transcribed as an
// expression, agrees in value with the numeric transcription; each correct one with the library;
// and each slip's text is what the symbolic difference says: the correct matrix is the printed
// one with exactly the substitution the slip names (w -> h, C4 -> S4 and S4 -> -C4, ...).
#include <catch2/catch.hpp>
#include <iostream>
#include <sstream>

#include "io/robot_file.hpp"
#include "lesson/course_notes.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"
#include "symbolic/evaluate.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {

using Part1Formula = CourseNotesFormula<Part1State>;

const Part1Formula& formula_named(const std::vector<Part1Formula>& formulas,
                                  const std::string& name) {
    for (const Part1Formula& f : formulas)
        if (f.name == name) return f;
    FAIL("no Part 1 formula " << name);
    throw std::logic_error("unreachable");
}

// The printed reading with `slip` substituted (all at once), which the slip says gives the
// correct matrix, held to the library's correct reading; and the slip must show.
void check_slip_is_substitution(const std::vector<Part1Formula>& formulas, const std::string& name,
                                const GiNaC::exmap& slip) {
    CAPTURE(name);
    const Part1Formula& f = formula_named(formulas, name);
    REQUIRE(f.symbolic);
    const SymbolicReadings readings = f.symbolic();
    CHECK_FALSE(compare_symbolically(readings).empty());
    const GiNaC::matrix corrected = GiNaC::ex_to<GiNaC::matrix>(readings.printed.subs(slip));
    const SymbolicReadings against{corrected, readings.correct, readings.symbols, readings.angles};
    const std::vector<std::string> left = compare_symbolically(against);
    CAPTURE(left);
    CHECK(left.empty());
}

}  // namespace

TEST_CASE("Part 1's symbolic readings equal the numeric ones at random configurations",
          "[course_notes][symbolic]") {
    const Robot robot = load_default_robot();
    const std::vector<Part1Formula> formulas = course_notes_part1_frames(robot);
    REQUIRE(formulas.size() == 11);
    test::RandomStates random(1201);
    for (const Part1Formula& f : formulas) {
        CAPTURE(f.name);
        REQUIRE(f.symbolic);
        const SymbolicReadings readings = f.symbolic();
        for (int k = 0; k < 50; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Part1State state{q, compute_forward_kinematics(robot, q)};
            const Eigen::MatrixXd printed =
                symbolic::evaluate(readings.printed, readings.symbols, q);
            const Eigen::MatrixXd correct =
                symbolic::evaluate(readings.correct, readings.symbols, q);
            CHECK((printed - f.printed_value(state)).cwiseAbs().maxCoeff() <= kKinematicsTol);
            CHECK((correct - f.correct_value(state)).cwiseAbs().maxCoeff() <= kKinematicsTol);
        }
    }
}

TEST_CASE("Part 1's matrices marked right are identical symbolically", "[course_notes][symbolic]") {
    const std::vector<Part1Formula> formulas = course_notes_part1_frames(load_default_robot());
    for (const std::string name : {"M01", "M23", "M56", "M03"}) {
        CAPTURE(name);
        const Part1Formula& f = formula_named(formulas, name);
        CHECK(f.slip.empty());
        CHECK(compare_symbolically(f.symbolic()).empty());
    }
}

TEST_CASE("Each Part 1 slip is the substitution its text names", "[course_notes][symbolic]") {
    const std::vector<Part1Formula> formulas = course_notes_part1_frames(load_default_robot());
    const SymbolicReadings any = formula_named(formulas, "M12").symbolic();
    const GiNaC::symbol &q4 = any.symbols.q[3], &q5 = any.symbols.q[4];
    const GiNaC::ex h = any.symbols.named[0], w = any.symbols.named[1];
    // θ4 = q4 + 270°: cos θ4 = S4, sin θ4 = -C4; θ5 = q5 + 90°: cos θ5 = -S5, sin θ5 = C5.
    const GiNaC::exmap offset_4{{cos(q4), sin(q4)}, {sin(q4), -cos(q4)}};
    const GiNaC::exmap offset_5{{cos(q5), -sin(q5)}, {sin(q5), cos(q5)}};
    GiNaC::exmap offsets_4_5 = offset_4;
    offsets_4_5.insert(offset_5.begin(), offset_5.end());

    SECTION("M12: w where h belongs") {
        check_slip_is_substitution(formulas, "M12", {{w, h}});
        CHECK(compare_symbolically(formula_named(formulas, "M12").symbolic()) ==
              std::vector<std::string>{"(3,4): -h + w"});
    }
    SECTION("M34, M45: the offsets left out") {
        check_slip_is_substitution(formulas, "M34", offset_4);
        check_slip_is_substitution(formulas, "M45", offset_5);
    }
    SECTION("M04, M05, M06 carry the M34 and M45 slips, and nothing else") {
        check_slip_is_substitution(formulas, "M04", offset_4);
        check_slip_is_substitution(formulas, "M05", offsets_4_5);
        check_slip_is_substitution(formulas, "M06", offsets_4_5);
    }
    SECTION("M02: the first entry's sign") {
        const SymbolicReadings readings = formula_named(formulas, "M02").symbolic();
        const std::vector<std::string> difference = compare_symbolically(readings);
        REQUIRE(difference.size() == 1);
        CHECK(difference[0] == "(1,1): 2*S1");
    }
}

TEST_CASE("At Qin, where h = w, the notes' M12 slip is reported symbolically",
          "[course_notes][symbolic]") {
    const Robot robot = load_default_robot();
    const Eigen::VectorXd q = worked_example_q_initial();
    const Part1State state{q, compute_forward_kinematics(robot, q)};
    // The numbers cannot see it: h = q2 + 0.8 = 0.9 = q3 + 0.5 = w.
    const std::vector<Part1Formula> formulas = course_notes_part1_frames(robot);
    const Part1Formula& M12 = formula_named(formulas, "M12");
    CHECK((M12.printed_value(state) - M12.correct_value(state)).cwiseAbs().maxCoeff() <=
          kKinematicsTol);
    std::ostringstream out;
    std::streambuf* old = std::cout.rdbuf(out.rdbuf());
    const nlohmann::json json = print_course_notes_part1(robot, state);
    std::cout.rdbuf(old);
    const std::string text = out.str();
    CAPTURE(text);
    CHECK_THAT(text, Contains("Course notes, Part 1, M12"));
    CHECK_THAT(text, Contains("printed - correct:\n    (3,4): -h + w"));
    bool listed = false;
    for (const nlohmann::json& entry : json)
        if (entry.at("name") == "M12") listed = entry.at("symbolic_difference").size() == 1;
    CHECK(listed);
}
