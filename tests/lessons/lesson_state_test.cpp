// SPDX-License-Identifier: MIT
// The state options of lessons 3 and 4: course units in, SI out, the lesson's defaults where an
// option is left out, and errors that name the option.
#include "lesson/lesson_state.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "lesson/course_notes.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {
constexpr double kDeg = kPi / 180.0;
}

TEST_CASE("Lesson state: defaults where nothing is given", "[lesson_state]") {
    const Robot robot = load_default_robot();
    const LessonState state = parse_lesson_state(robot, LessonStateTexts{});
    CHECK(state.q == default_lesson_configuration(robot));
    CHECK(state.qd == default_lesson_velocities(robot));
    CHECK(state.qdd == default_lesson_accelerations(robot));
    CHECK_FALSE(state.qd_given);
    CHECK_FALSE(state.qdd_given);
    CHECK(state.inverse.tiny == kDefaultTiny);
    CHECK(state.inverse.max_damping == kDefaultMaxDamping);
}

TEST_CASE("Lesson state: course units in, SI out", "[lesson_state]") {
    const Robot robot = load_default_robot();
    LessonStateTexts texts;
    texts.q = {"30", "0.2", "0.3", "10", "20", "-40"};
    texts.qd = {"5", "0.01", "-0.02", "10", "0", "-3"};
    texts.qdd = {"-2", "0.1", "0", "4", "1", "0.5"};
    texts.tiny = "0.002";
    texts.damping = "0.05";
    const LessonState state = parse_lesson_state(robot, texts);
    CHECK(state.q[0] == Approx(30 * kDeg).epsilon(1e-15));
    CHECK(state.q[1] == 0.2);
    CHECK(state.q[5] == Approx(-40 * kDeg).epsilon(1e-15));
    CHECK(state.qd[0] == Approx(5 * kDeg).epsilon(1e-15));
    CHECK(state.qd[2] == -0.02);
    CHECK(state.qdd[3] == Approx(4 * kDeg).epsilon(1e-15));
    CHECK(state.qdd[1] == 0.1);
    CHECK(state.qd_given);
    CHECK(state.qdd_given);
    CHECK(state.inverse.tiny == 0.002);
    CHECK(state.inverse.max_damping == 0.05);
}

TEST_CASE("Lesson state: a wrong count or a bad number names its option", "[lesson_state]") {
    const Robot robot = load_default_robot();
    LessonStateTexts texts;
    texts.qd = {"1", "2"};
    CHECK_THROWS_AS(parse_lesson_state(robot, texts), InputError);
    CHECK_THROWS_WITH(parse_lesson_state(robot, texts), Contains("--qd"));
    texts = {};
    texts.qdd = {"1", "2", "3", "4", "5", "nan"};
    CHECK_THROWS_WITH(parse_lesson_state(robot, texts), Contains("--qdd"));
    texts = {};
    texts.tiny = "-1";
    CHECK_THROWS_WITH(parse_lesson_state(robot, texts), Contains("--tiny"));
    texts = {};
    texts.damping = "0";
    CHECK_THROWS_WITH(parse_lesson_state(robot, texts), Contains("--damping"));
}
