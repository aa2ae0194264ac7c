// SPDX-License-Identifier: MIT
// The one printer of the course notes (print_course_notes): every formula of every Part's table
// goes through it at a random state of the course robot (none is left out, each one with
// evaluators is evaluated), each slip that shows is named in one line, and a formula made wrong on
// purpose is reported, whether or not it is marked as a slip.
#include <catch2/catch.hpp>
#include <iostream>
#include <regex>
#include <sstream>

#include "io/robot_file.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/course_notes_part4.hpp"
#include "lesson/course_notes_part5.hpp"
#include "lesson/course_notes_report.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

// What a call wrote on std::cout, and what it returned.
struct Printed {
    std::string out;
    nlohmann::json json;
};

template <typename Print>
Printed capture(Print print) {
    std::ostringstream out;
    std::streambuf* const saved = std::cout.rdbuf(out.rdbuf());
    Printed printed;
    try {
        printed.json = print();
    } catch (...) {
        std::cout.rdbuf(saved);
        throw;
    }
    std::cout.rdbuf(saved);
    printed.out = out.str();
    return printed;
}

// The printer's output holds one entry per formula of the table, in order, each formula with
// evaluators evaluated; each slip it reports starts a line "Course notes, Part <part>, <name>: ".
template <typename State>
void check_every_formula_printed(int part, const std::vector<CourseNotesFormula<State>>& table,
                                 const Printed& printed) {
    REQUIRE(printed.json.size() == table.size());
    std::size_t reported = 0;
    for (std::size_t k = 0; k < table.size(); ++k) {
        const CourseNotesFormula<State>& f = table[k];
        const nlohmann::json& entry = printed.json.at(k);
        CAPTURE(part, f.name);
        CHECK(entry.at("name") == f.name);
        CHECK(entry.at("printed") == f.printed);
        CHECK(entry.at("slip") == f.slip);
        CHECK(entry.at("printed_value").is_null() == !f.printed_value);
        CHECK(entry.at("correct_value").is_null() == !f.correct_value);
        const std::string head =
            "Course notes, Part " + std::to_string(part) + ", " + f.name + ": ";
        if (printed.out.find(head) != std::string::npos) ++reported;
        // A formula marked right agrees at the state, so it is never reported.
        if (f.slip.empty()) CHECK(printed.out.find(head) == std::string::npos);
    }
    // The Parts' slips show at every state the tests draw (course_notes*_test.cpp), so each is
    // named.
    std::size_t slips = 0;
    for (const CourseNotesFormula<State>& f : table) slips += f.slip.empty() ? 0 : 1;
    CHECK(reported == slips);
}

}  // namespace

TEST_CASE("The notes printer prints every formula of every Part", "[course_notes]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(4242);
    for (int trial = 0; trial < 5; ++trial) {
        const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot),
                              qdd = random.accelerations(robot);
        CAPTURE(trial, q, qd, qdd);
        const Part1State part1{q, compute_forward_kinematics(robot, q)};
        check_every_formula_printed(1, course_notes_part1_frames(robot), capture([&] {
                                        return print_course_notes_part1(robot, part1);
                                    }));

        const PaulIkResult paul =
            solve_paul_inverse_kinematics(robot, part1.poses.M_0_t.to_matrix(), q);
        check_every_formula_printed(2, course_notes_part2_hand_table(robot),
                                    capture([&] { return print_course_notes_part2(robot, paul); }));

        const Part5State s = make_part5_state(robot, q, qd, qdd);
        const Part3State part3{q, qd, qdd, s.poses, s.screws, s.velocities, s.accelerations};
        check_every_formula_printed(3, course_notes_part3_velocity(robot), capture([&] {
                                        return print_course_notes_part3_velocity(robot, part3);
                                    }));
        check_every_formula_printed(3, course_notes_part3_acceleration(robot), capture([&] {
                                        return print_course_notes_part3_acceleration(robot, part3);
                                    }));
        check_every_formula_printed(5, course_notes_part5_dynamics(robot),
                                    capture([&] { return print_course_notes_part5(robot, s); }));
    }
    // Part 4's formulas are each evaluated at an example of their own.
    const std::vector<Part4Formula> part4 = course_notes_part4_formulas();
    std::vector<CourseNotesFormula<Part4Example>> table(part4.begin(), part4.end());
    check_every_formula_printed(4, table, capture([] { return print_course_notes_part4(); }));
}

TEST_CASE("The notes printer reports a formula made wrong on purpose", "[course_notes]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(4343);
    const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
    const Part5State s = make_part5_state(robot, q, qd, random.accelerations(robot));
    const Part3State state{q, qd, s.qdd, s.poses, s.screws, s.velocities, s.accelerations};
    const CourseNotesLayout layout{3, true, SlipLineDetail::SlipOnly, "", ""};

    std::vector<CourseNotesFormula<Part3State>> table = course_notes_part3_velocity(robot);
    REQUIRE(table.front().slip.empty());  // "screw matrices in frame 0", printed right
    const Printed right =
        capture([&] { return print_course_notes(layout, evaluate_course_notes(table, state)); });
    CHECK(right.out.find("Course notes, Part 3, screw matrices in frame 0") == std::string::npos);
    CHECK(right.json.at(0).at("difference").get<double>() <= kKinematicsTol);

    // One entry of the printed screw matrices off by 1e-3: marked as a slip, it is named with it.
    // The numbers alone judge it here (its symbolic readings would decide otherwise).
    table.front().symbolic = nullptr;
    const auto right_value = table.front().printed_value;
    table.front().printed_value = [right_value](const Part3State& x) -> Eigen::MatrixXd {
        Eigen::MatrixXd value = right_value(x);
        value(5, 2) += 1e-3;
        return value;
    };
    table.front().slip = "deliberately wrong";
    const Printed wrong =
        capture([&] { return print_course_notes(layout, evaluate_course_notes(table, state)); });
    CHECK(wrong.out.find("Course notes, Part 3, screw matrices in frame 0: deliberately wrong.") !=
          std::string::npos);
    CHECK(wrong.out.find("off by 0.001") != std::string::npos);  // the table's verdict
    CHECK(wrong.json.at(0).at("difference").get<double>() == Approx(1e-3).margin(kKinematicsTol));

    // The same error in a formula still marked right is a transcription error, reported too.
    table.front().slip.clear();
    const EvaluatedFormula judged = evaluate_course_notes_formula(table.front(), state);
    CHECK_FALSE(judged.agrees);
    // The line is wrapped at the narration's width: read it with its breaks as spaces.
    const std::string line =
        std::regex_replace(make_slip_line(layout, judged), std::regex("\\s+"), " ");
    CHECK(line.find("Course notes, Part 3, screw matrices in frame 0: marked right, but its two "
                    "readings differ here by 0.001") == 0);

    // A slip of wording has nothing to evaluate and is always named.
    const EvaluatedFormula wording = evaluate_course_notes_formula(table.back(), state);
    CHECK_FALSE(wording.evaluated);
    CHECK_FALSE(make_slip_line(layout, wording).empty());
}
