// SPDX-License-Identifier: MIT
// The bad-input catalogue, command lines (docs/bad-input.md): every case run through the real
// lesson programs. Each must exit with code 2 before any step is printed, with one message that
// names the argument and what is allowed. The course robot: q1, q4, q5, q6 revolute in
// [-180, 180]°, q2 in [0, 1] m and q3 in [0, 0.9] m prismatic; v_max 90°/s for q1, 240°/s for q6
// and 0.5 m/s for q2; a_max 480°/s² for q6.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "hardening_support.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/motion_options.hpp"

namespace robomech::test {
namespace {

using Arguments = std::vector<std::string>;

// The lessons with a --q option: all of them; the motion lessons also take --q-final, --pose and
// --profile (lesson/motion_options.hpp).
const std::vector<int> kLessonsWithQ = {1, 2, 3, 4, 5, 6, 7};
const std::vector<int> kMotionLessons = {5, 6, 7};
const Arguments kQin = {"-90", "0.1", "0.4", "60", "50", "20"};

Arguments with(Arguments arguments, const Arguments& more) {
    arguments.insert(arguments.end(), more.begin(), more.end());
    return arguments;
}

}  // namespace

TEST_CASE("command line: an unknown option, in every lesson", "[hardening][command_line]") {
    for (const LessonProgram& program : all_lessons()) {
        CAPTURE(program.name);
        expect_refused_argument(program.number, {"--frobnicate"},
                                {"--frobnicate", "Run with --help for the options."});
    }
}

TEST_CASE("command line: a wrong count of joint values", "[hardening][command_line]") {
    for (const int number : kLessonsWithQ) {
        CAPTURE(number);
        expect_refused_argument(number, {"--q", "0", "0.1", "0.2"},
                                {"--q: expected 6 values (one per joint of 'cylindrical': "
                                 "degrees for revolute, metres for prismatic), got 3"});
    }
    for (const int number : kMotionLessons) {
        expect_refused_argument(number, {"--q-final", "0", "0.5"},
                                {"--q-final: expected 6 values", "got 2"});
    }
    for (const int number : {3, 4})
        expect_refused_argument(number, {"--qd", "1"},
                                {"--qd: expected 6 values", "°/s for revolute"});
    expect_refused_argument(4, {"--qdd", "1", "2", "3", "4", "5", "6", "7"},
                            {"--qdd: expected 6 values", "°/s² for revolute", "got 7"});
}

TEST_CASE("command line: a joint value that is not a number", "[hardening][command_line]") {
    for (const int number : kLessonsWithQ) {
        CAPTURE(number);
        expect_refused_argument(
            number, {"--q", "-90", "zero", "0.4", "60", "50", "20"},
            {"--q value 2: 'zero' is not a finite number (joint 2 is prismatic: "
             "a number in its range [0, 1] m)"});
    }
    expect_refused_argument(3, with({"--qd", "10", "0", "0", "0", "0", "fast"}, {}),
                            {"--qd value 6: 'fast' is not a finite number (joint 6 is revolute: a "
                             "number within ±240°/s)"});
    expect_refused_argument(4, {"--qdd", "0", "0", "0", "0", "0", "1,5"},
                            {"--qdd value 6: '1,5' is not a finite number"});
    expect_refused_argument(
        2, {"--pose", "0.5", "0.5", "1m", "180", "0", "0"},
        {"--pose value 3: '1m' is not a finite number (--pose takes x y z in m, "
         "then three Euler angles in degrees)"});
    expect_refused_argument(3, {"--tiny", "small"}, {"--tiny: 'small' is not a finite number"});
    expect_refused_argument(7, {"--payload", "half"},
                            {"--payload: 'half' is not a finite number",
                             "--payload takes a number: Payload ratio p in [0, 1]"});
    expect_refused_argument(
        7, {"--step-ratio", "1/100"},
        {"--step-ratio: '1/100' is not a finite number", "--step-ratio takes a number: "});
}

TEST_CASE("command line: NaN or infinity as a value", "[hardening][command_line]") {
    for (const int number : kLessonsWithQ) {
        CAPTURE(number);
        expect_refused_argument(
            number, {"--q", "nan", "0.1", "0.4", "60", "50", "20"},
            {"--q value 1: 'nan' is not a finite number (joint 1 is revolute: a "
             "number in its range [-180, 180]°)"});
        expect_refused_argument(number, {"--q", "-90", "0.1", "0.4", "60", "50", "inf"},
                                {"--q value 6: 'inf' is not a finite number"});
        // A leading minus makes it look like an option to the parser.
        expect_refused_argument(
            number, {"--q", "-90", "0.1", "0.4", "60", "50", "-inf"},
            {"The following argument was not expected: -inf", "a value is a finite number"});
    }
    expect_refused_argument(3, {"--qd", "0", "0", "0", "0", "0", "inf"},
                            {"--qd value 6: 'inf' is not a finite number"});
    expect_refused_argument(2,
                            {"--matrix", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1",
                             "nan", "0", "0", "0", "1"},
                            {"--matrix value 12: 'nan' is not a finite number"});
    expect_refused_argument(3, {"--damping", "inf"}, {"--damping: 'inf' is not a finite number"});
    expect_refused_argument(
        6, {"--payload", "nan"},
        {"--payload: 'nan' is not a finite number", "--payload takes a number: "});
    expect_refused_argument(
        7, {"--payload", "nan"},
        {"--payload: 'nan' is not a finite number", "--payload takes a number: "});
    expect_refused_argument(7, {"--step-ratio", "nan"},
                            {"--step-ratio: 'nan' is not a finite number"});
    expect_refused_argument(7, {"--step-ratio", "inf"},
                            {"--step-ratio: 'inf' is not a finite number"});
}

TEST_CASE("command line: a joint value outside its range", "[hardening][command_line]") {
    for (const int number : kLessonsWithQ) {
        CAPTURE(number);
        expect_refused_argument(
            number, {"--q", "-90", "1.2", "0.4", "60", "50", "20"},
            {"--q: joint 2 (prismatic) value 1.2 m is outside its range [0, 1] m"});
        expect_refused_argument(number, {"--q", "-190", "0.1", "0.4", "60", "50", "20"},
                                {"--q: joint 1 (revolute) value -190° is outside its range "
                                 "[-180, 180]°"});
    }
    for (const int number : kMotionLessons) {
        expect_refused_argument(number, {"--q-final", "0", "0.5", "-0.1", "0", "0", "0"},
                                {"--q-final: joint 3 (prismatic) value -0.1 m is outside its range "
                                 "[0, 0.9] m"});
    }
    for (const int number : {3, 4}) {
        expect_refused_argument(
            number, {"--qd", "0", "0.6", "0", "0", "0", "0"},
            {"--qd: joint 2 (prismatic) value 0.6 m/s is outside its limit ±0.5 m/s"});
    }
    expect_refused_argument(
        4, {"--qdd", "0", "0", "0", "0", "0", "-500"},
        {"--qdd: joint 6 (revolute) value -500°/s² is outside its limit ±480°/s²"});
}

TEST_CASE("command line: an Euler convention that does not exist", "[hardening][command_line]") {
    for (const int number : {2, 5, 6, 7}) {
        CAPTURE(number);
        expect_refused_argument(
            number, {"--pose", "0.5", "0.5", "1", "180", "0", "0", "--euler", "XYX"},
            {"--euler: unknown Euler convention 'XYX': expected XYZ, ZXZ or ZYZ"});
    }
}

TEST_CASE("command line: a goal matrix that is not a rigid transformation",
          "[hardening][command_line]") {
    // Scaled, sheared, mirrored (det -1).
    const std::vector<Arguments> matrices = {
        {"2", "0", "0", "0.5", "0", "1", "0", "0.5", "0", "0", "1", "1", "0", "0", "0", "1"},
        {"1", "0.3", "0", "0.5", "0", "1", "0", "0.5", "0", "0", "1", "1", "0", "0", "0", "1"},
        {"1", "0", "0", "0.5", "0", "1", "0", "0.5", "0", "0", "-1", "1", "0", "0", "0", "1"},
    };
    for (const Arguments& matrix : matrices) {
        CAPTURE(matrix);
        expect_refused_argument(2, with({"--matrix"}, matrix),
                                {"--matrix: the rotation is not orthonormal with det +1 (largest "
                                 "deviation ",
                                 ", allowed 1e-09)"});
    }
    expect_refused_argument(2,
                            {"--matrix", "1", "0", "0", "0.5", "0", "1", "0", "0.5", "0", "0", "1",
                             "1", "0", "0", "1", "1"},
                            {"--matrix: the last row of a pose must be 0 0 0 1, got 0 0 1 1"});
    expect_refused_argument(2, {"--matrix", "1", "0", "0"},
                            {"--matrix: expected 16 values", "got 3"});
}

TEST_CASE("command line: --frames 0, negative or too many", "[hardening][command_line]") {
    // One set of bounds for every lesson (lesson/motion_options.hpp): lesson 6's central
    // differences need 3 frames.
    const std::string fewest = std::to_string(kMinLessonFrames),
                      most = std::to_string(kMaxLessonFrames);
    const std::string range =
        "--frames: must be a whole number from " + fewest + " to " + most + ", got ";
    const std::string allowed = "(" + fewest + " to " + most + ")";
    for (const int lesson : {5, 6, 7}) {
        CAPTURE(lesson);
        expect_refused_argument(lesson, {"--frames", "0"}, {range + "0"});
        expect_refused_argument(lesson, {"--frames", "-5"}, {range + "-5"});
        expect_refused_argument(lesson, {"--frames", std::to_string(kMinLessonFrames - 1)},
                                {range + std::to_string(kMinLessonFrames - 1)});
        expect_refused_argument(lesson, {"--frames", std::to_string(kMaxLessonFrames + 1)},
                                {range + std::to_string(kMaxLessonFrames + 1)});
        const std::string takes = "--frames takes a whole number: ";
        expect_refused_argument(lesson, {"--frames", "ten"},
                                {"--frames: 'ten' is not a whole number", takes, allowed});
        expect_refused_argument(lesson, {"--frames", "2.5"},
                                {"--frames: '2.5' is not a whole number", takes, allowed});
    }
}

TEST_CASE("command line: a payload outside [0, 1]", "[hardening][command_line]") {
    for (const int number : {6, 7}) {
        CAPTURE(number);
        expect_refused_argument(number, {"--payload", "1.5"},
                                {"--payload: the payload ratio must lie in [0, 1], got 1.5"});
        expect_refused_argument(number, {"--payload", "-0.25"},
                                {"--payload: the payload ratio must lie in [0, 1], got -0.25"});
    }
}

TEST_CASE("command line: a wrench of the wrong length, a density that is not one",
          "[hardening][command_line]") {
    expect_refused_argument(6, {"--tcp-force", "1", "2"},
                            {"--tcp-force: expected 3 values (x y z in frame 0), got 2"});
    expect_refused_argument(6, {"--tcp-moment", "1", "nan", "3"},
                            {"--tcp-moment value 2: 'nan' is not a finite number"});
    for (const int number : {6, 7}) {
        CAPTURE(number);
        expect_refused_argument(
            number, {"--mass-from-meshes", "0"},
            {"--mass-from-meshes: expected a density in [1, 1e5] kg/m³, got 0"});
        expect_refused_argument(number, {"--mass-from-meshes", "dense"},
                                {"--mass-from-meshes: 'dense' is not a finite number"});
    }
}

TEST_CASE("command line: an unknown profile or solver, a step ratio out of range",
          "[hardening][command_line]") {
    for (const int number : kMotionLessons) {
        expect_refused_argument(
            number, {"--profile", "linear"},
            {"--profile: unknown profile 'linear', expected one of trapezoidal|"});
    }
    expect_refused_argument(
        7, {"--solver", "ode15s"},
        {"unknown ODE solver 'ode15s': expected dopri5 (ode45), rkck54 (ode23), "
         "rkf78, abm (ode113), rk4 or euler"});
    expect_refused_argument(7, {"--step-ratio", "0"},
                            {"--step-ratio: must lie in [0.0001, 1], got 0"});
    expect_refused_argument(7, {"--step-ratio", "1e-9"},
                            {"--step-ratio: must lie in [0.0001, 1], got 1e-09"});
    expect_refused_argument(7, {"--step-ratio", "2"},
                            {"--step-ratio: must lie in [0.0001, 1], got 2"});
    for (const int number : {3, 4}) {
        expect_refused_argument(number, {"--tiny", "0"}, {"--tiny: '0' must be a positive number"});
        expect_refused_argument(number, {"--damping", "-1"},
                                {"--damping: '-1' must be a positive number"});
    }
}

TEST_CASE("command line: a goal given twice", "[hardening][command_line]") {
    const Arguments pose = {"--pose", "0.5", "0.5", "1", "180", "0", "0"};
    expect_refused_argument(2,
                            with(pose, {"--matrix", "1", "0", "0", "0", "0", "1", "0", "0", "0",
                                        "0", "1", "1", "0", "0", "0", "1"}),
                            {"--pose and --matrix: give the goal one way, not both"});
    for (const int number : kMotionLessons)
        expect_refused_argument(number, with(pose, with({"--q-final"}, kQin)),
                                {"--pose and --q-final: give the goal one way, not both"});
}

TEST_CASE("command line: a --json path in a folder that does not exist, in every lesson",
          "[hardening][command_line]") {
    const ScratchFolder folder("json");
    const std::string path = folder.file("missing/out.json");
    for (const LessonProgram& program : all_lessons()) {
        CAPTURE(program.name);
        expect_refused_argument(program.number, {"--json", path},
                                {"--json: folder '" + folder.file("missing") + "' of '" + path +
                                 "' does not exist; give a path in an existing, writable folder"});
    }
    CHECK_FALSE(std::filesystem::exists(folder.file("missing")));
}

TEST_CASE("command line: a --json path that cannot be written, in every lesson",
          "[hardening][command_line]") {
    const ScratchFolder folder("json");
    const std::string file = folder.write("plain.txt", "a file, not a folder\n");
    for (const LessonProgram& program : all_lessons()) {
        CAPTURE(program.name);
        // Under a file; a folder given as the file; in a folder where no file can be created,
        // even by root (/proc).
        expect_refused_argument(
            program.number, {"--json", file + "/out.json"},
            {"--json: '" + file + "' of '" + file + "/out.json' is not a folder"});
        expect_refused_argument(
            program.number, {"--json", folder.path()},
            {"--json: '" + folder.path() + "' is a folder, expected a file name"});
        expect_refused_argument(
            program.number, {"--json", "/proc/robomech.json"},
            {"--json: folder '/proc' of '/proc/robomech.json' is not writable (",
             "give a path in a writable folder"});
    }
}

TEST_CASE("command line: an --output folder that cannot be created, in every lesson",
          "[hardening][command_line]") {
    const ScratchFolder folder("output");
    const std::string file = folder.write("plain.txt", "a file, not a folder\n");
    for (const LessonProgram& program : all_lessons()) {
        CAPTURE(program.name);
        const RunOutcome outcome = run_limited(program.path, {"--output", file + "/figures"});
        CAPTURE(outcome.err);
        CHECK(outcome.exit_code == 2);
        CHECK_THAT(outcome.err,
                   Catch::Matchers::Contains("--output: '" + file + "' (the existing part of '" +
                                             file + "/figures') is not a folder"));
        CHECK(outcome.out.find("Step 1") == std::string::npos);
        const RunOutcome in_proc =
            run_limited(program.path, {"--output", "/proc/robomech-figures"});
        CAPTURE(in_proc.err);
        CHECK(in_proc.exit_code == 2);
        CHECK_THAT(in_proc.err,
                   Catch::Matchers::Contains("--output: folder '/proc' (the existing "
                                             "part of '/proc/robomech-figures') is not "
                                             "writable"));
    }
}

}  // namespace robomech::test
