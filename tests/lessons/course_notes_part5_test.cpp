// SPDX-License-Identifier: MIT
// The notes' Part 5 formulas on many random states of the course robot: every formula printed
// right agrees with the library to round-off, every printed slip differs at every state.
#include "lesson/course_notes_part5.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "lesson/course_notes_report.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("Course notes Part 5 (dynamics): right formulas agree, slips differ", "[course_notes]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(5150);
    const auto formulas = course_notes_part5_dynamics(robot);
    REQUIRE(formulas.size() == 13);
    int slips = 0;
    for (const CourseNotesFormula<Part5State>& f : formulas) {
        CAPTURE(f.name, f.slip);
        if (!f.slip.empty()) ++slips;
        if (!f.printed_value) {
            CHECK_FALSE(f.slip.empty());  // a wording slip has nothing to evaluate
            continue;
        }
        double smallest = 1e300, largest_relative = 0.0;
        for (int k = 0; k < 100; ++k) {
            const Part5State s =
                make_part5_state(robot, random.configuration(robot), random.velocities(robot),
                                 random.accelerations(robot));
            const Eigen::MatrixXd correct = f.correct_value(s);
            const double gap = (f.printed_value(s) - correct).cwiseAbs().maxCoeff();
            smallest = std::min(smallest, gap);
            largest_relative =
                std::max(largest_relative, gap / std::max(1.0, correct.cwiseAbs().maxCoeff()));
        }
        if (f.slip.empty())
            CHECK(largest_relative < robomech::kDynamicsTol);
        else
            CHECK(smallest > 1e-6);
    }
    CHECK(slips == 8);
}

TEST_CASE("Course notes Part 5: the evaluation flags exactly the slips that show",
          "[course_notes]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(77);
    const Part5State s = make_part5_state(robot, random.configuration(robot),
                                          random.velocities(robot), random.accelerations(robot));
    const auto formulas = course_notes_part5_dynamics(robot);
    const std::vector<EvaluatedFormula> evaluated = evaluate_course_notes(formulas, s);
    REQUIRE(evaluated.size() == formulas.size());
    for (const EvaluatedFormula& e : evaluated) {
        CAPTURE(e.name);
        CHECK(e.agrees == e.slip.empty());
    }
}
