// SPDX-License-Identifier: MIT
// Every lesson's default run, as a student reads it in an 80-to-100-column terminal: no line is
// wider than kNarrationWidth. The output folder is a temporary one, so the figure lines are
// measured with the default folder's name in its place (a folder the user picks is the user's).
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>

#include "lesson/narration.hpp"
#include "support/run_program.hpp"

namespace {

struct Lesson {
    std::string name, executable;
};

const std::vector<Lesson> kLessons = {
    {"lesson01_dh_frames", LESSON01_DH_FRAMES_EXE},
    {"lesson02_inverse_kinematics", LESSON02_INVERSE_KINEMATICS_EXE},
    {"lesson03_velocity", LESSON03_VELOCITY_EXE},
    {"lesson04_acceleration", LESSON04_ACCELERATION_EXE},
    {"lesson05_trajectory", LESSON05_TRAJECTORY_EXE},
    {"lesson06_inverse_dynamics", LESSON06_INVERSE_DYNAMICS_EXE},
    {"lesson07_forward_dynamics", LESSON07_FORWARD_DYNAMICS_EXE},
};

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

}  // namespace

TEST_CASE("display_width counts what a terminal shows", "[lessons][narration]") {
    using robomech::display_width;
    CHECK(display_width("") == 0);
    CHECK(display_width("M0t") == 3);
    CHECK(display_width("q̇1 = 30°/s") == 10);  // the dot above combines with the q
    CHECK(display_width("Φ*i • L0i") == 9);
    CHECK(display_width("√(1 - R33²)") == 11);
}

TEST_CASE("No line of any lesson's default output is wider than 96 columns",
          "[lessons][narration]") {
    for (const Lesson& lesson : kLessons) {
        const std::string folder = robomech::test::make_temporary_folder("width_" + lesson.name);
        const auto result = robomech::test::run_program(lesson.executable, {"--output", folder});
        CAPTURE(lesson.name, result.err);
        REQUIRE(result.exit_code == 0);
        std::istringstream lines(replace_all(result.out, folder, "output/" + lesson.name));
        int number = 0;
        for (std::string line; std::getline(lines, line);) {
            ++number;
            CAPTURE(number, line);
            CHECK(robomech::display_width(line) <= robomech::kNarrationWidth);
        }
        CHECK(number > 20);
        std::filesystem::remove_all(folder);
    }
}
