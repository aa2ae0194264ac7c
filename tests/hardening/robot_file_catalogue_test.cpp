// SPDX-License-Identifier: MIT
// The bad-input catalogue, robot files (docs/bad-input.md): each case is a robot file written to
// a scratch folder and passed to a real lesson with --robot. The lesson must exit with code 2
// and print one message naming the file, the line, the field and what is allowed. The loader's
// own unit tests (tests/io/robot_file_errors_test.cpp) check every message in detail; these
// check that each case reaches a student as that message and exit code 2, not as a crash.
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "hardening_support.hpp"
#include "io/robot_file.hpp"
#include "io/robot_file_helpers.hpp"

namespace robomech::test {
namespace {

namespace fs = std::filesystem;

// The lesson used for robot files: lesson 1 loads the robot first and fails fast.
constexpr int kLoader = 1;

// Writes `text` as bad.yaml and runs lesson 1 on it; every `says` must be in the message, which
// starts "<folder>/bad.yaml:LINE: ".
RunOutcome expect_refused_robot(const std::string& text, const std::vector<std::string>& says,
                                const ScratchFolder& folder) {
    const std::string path = folder.write("bad.yaml", text);
    std::vector<std::string> with_path;
    for (const std::string& text_said : says) {
        // "@:" stands for the file's path in the expected text.
        const bool names_file = text_said.rfind("@:", 0) == 0;
        with_path.push_back(names_file ? path + text_said.substr(1) : text_said);
    }
    return expect_refused_argument(kLoader, {"--robot", path}, with_path);
}

RunOutcome expect_refused_robot(const std::string& text, const std::vector<std::string>& says) {
    const ScratchFolder folder("robot");
    return expect_refused_robot(text, says, folder);
}

std::string field_at(int line, const std::string& field) {
    return "@:" + std::to_string(line) + ": field '" + field + "'";
}

}  // namespace

TEST_CASE("robot file: a file that is not YAML", "[hardening][robot_file]") {
    expect_refused_robot(replace_line(kLineRange, "    range: [-180, 180"),
                         {"@:", ": not valid YAML: end of sequence flow not found", "(column "});
    expect_refused_robot(std::string("\x01\xff\xfe\x00 binary", 12),
                         {"@:1: the file is not valid UTF-8 text (byte 0xff at column 2)"});
    // yaml-cpp 0.7 alone loops forever on this one (found by tests/fuzz).
    expect_refused_robot("[a],\n", {"@:1: not valid YAML: a ',' outside a list [ ] or a map { } "
                                    "(column 4)"});
}

TEST_CASE("robot file: an empty file", "[hardening][robot_file]") {
    expect_refused_robot("", {"@:1: the file is empty",
                              "expected a robot description: a map with name, dh_convention, "
                              "angle_unit and joints"});
    expect_refused_robot("# a comment, nothing else\n", {"@:1: the file is empty"});
}

TEST_CASE("robot file: each required field missing", "[hardening][robot_file]") {
    struct Missing {
        int line_removed;
        int line_named;  // the line of the map the field belongs to
        std::string field;
    };
    const std::vector<Missing> cases = {
        {kLineName, 1, "name"},
        {kLineConvention, 1, "dh_convention"},
        {kLineAngleUnit, 1, "angle_unit"},
        {kLineType, kLineJointName, "joints[0].type"},
        {kLineTheta, kLineJointName, "joints[0].theta"},
        {kLineD, kLineJointName, "joints[0].d"},
        {kLineA, kLineJointName, "joints[0].a"},
        {kLineAlpha, kLineJointName, "joints[0].alpha"},
        {kLineRange, kLineJointName, "joints[0].range"},
        {kLineVMax, kLineJointName, "joints[0].v_max"},
        {kLineAMax, kLineJointName, "joints[0].a_max"},
        {kLineMass, kLineMass, "joints[0].link.mass"},
        {kLineCom, kLineMass, "joints[0].link.com"},
        {kLineInertia, kLineMass, "joints[0].link.inertia"},
    };
    for (const Missing& c : cases) {
        CAPTURE(c.field);
        expect_refused_robot(remove_line(c.line_removed),
                             {field_at(c.line_named, c.field) + ": required field is missing"});
    }
    const std::vector<std::string> lines = minimal_robot_lines();
    expect_refused_robot(join_lines({lines.begin(), lines.begin() + kLineJoints - 1}),
                         {field_at(1, "joints") + ": required field is missing"});
    std::vector<std::string> no_link(lines.begin(), lines.begin() + kLineLink - 1);
    expect_refused_robot(join_lines(no_link), {field_at(kLineJointName, "joints[0].link") +
                                               ": required field is missing"});
    expect_refused_robot(
        replace_line(kLineInertia, "      inertia: {xx: 1, zz: 1}"),
        {field_at(kLineInertia, "joints[0].link.inertia.yy") + ": required field is missing"});
    expect_refused_robot(
        append("      visual: [{colour: [1, 0, 0]}]\n"),
        {field_at(kLineAppended, "joints[0].link.visual[0].mesh") + ": required field is missing"});
    expect_refused_robot(
        append("payload: {mass: 1, com: [0, 0, 0]}\n"),
        {field_at(kLineAppended, "payload.inertia") + ": required field is missing"});
}

TEST_CASE("robot file: values of the wrong type", "[hardening][robot_file]") {
    expect_refused_robot(replace_line(kLineMass, "      mass: heavy"),
                         {field_at(kLineMass, "joints[0].link.mass") +
                          ": expected a mass in [0.001, 1e5] kg, got \"heavy\""});
    expect_refused_robot(
        replace_line(kLineCom, "      com: 0.25"),
        {field_at(kLineCom, "joints[0].link.com") + ": expected a list of 3 numbers, got 0.25"});
    expect_refused_robot(replace_line(kLineName, "name: {first: a}"),
                         {field_at(kLineName, "name") + ": expected a text (a name), got a map"});
    expect_refused_robot(replace_line(kLineRange, "    range: [low, 180]"),
                         {field_at(kLineRange, "joints[0].range[0]") +
                          ": expected an angle in [-3600, 3600]°, got \"low\""});
}

TEST_CASE("robot file: an unknown joint type", "[hardening][robot_file]") {
    expect_refused_robot(replace_line(kLineType, "    type: spherical"),
                         {field_at(kLineType, "joints[0].type") +
                          ": expected one of: revolute, prismatic; got \"spherical\""});
}

TEST_CASE("robot file: an unknown DH convention", "[hardening][robot_file]") {
    expect_refused_robot(replace_line(kLineConvention, "dh_convention: proximal"),
                         {field_at(kLineConvention, "dh_convention") +
                          ": expected one of: standard, modified; got \"proximal\""});
}

TEST_CASE("robot file: no joints", "[hardening][robot_file]") {
    const std::vector<std::string> lines = minimal_robot_lines();
    expect_refused_robot(
        join_lines({lines.begin(), lines.begin() + kLineJoints - 1}) + "joints: []\n",
        {field_at(kLineJoints, "joints") + ": expected a list of 1 to 50 joints, got 0"});
}

TEST_CASE("robot file: more than 50 joints", "[hardening][robot_file]") {
    expect_refused_robot(chain_robot(kMaxJoints + 1),
                         {field_at(5, "joints") + ": expected a list of 1 to 50 joints, got 51"});
}

TEST_CASE("robot file: vectors of the wrong length", "[hardening][robot_file]") {
    expect_refused_robot(replace_line(kLineGravity, "gravity: [0, -9.81]"),
                         {field_at(kLineGravity, "gravity") +
                          ": expected a list of 3 numbers, got a list of 2 items"});
    expect_refused_robot(replace_line(kLineCom, "      com: [0, 0, 0, 0]"),
                         {field_at(kLineCom, "joints[0].link.com") +
                          ": expected a list of 3 numbers, got a list of 4 items"});
    expect_refused_robot(replace_line(kLineRange, "    range: [-180]"),
                         {field_at(kLineRange, "joints[0].range") +
                          ": expected a list of 2 numbers, got a list of 1 item"});
}

TEST_CASE("robot file: NaN or infinity anywhere", "[hardening][robot_file]") {
    const std::string refused = "(NaN and infinity are not allowed)";
    expect_refused_robot(replace_line(kLineA, "    a: .nan"),
                         {field_at(kLineA, "joints[0].a") +
                          ": expected a length in [-1000, 1000] m, got .nan " + refused});
    expect_refused_robot(replace_line(kLineGravity, "gravity: [0, 0, .inf]"),
                         {field_at(kLineGravity, "gravity[2]") +
                          ": expected an acceleration in [-1000, 1000] m/s², got .inf"});
    expect_refused_robot(replace_line(kLineInertia, "      inertia: {xx: 0.001, yy: -.inf, zz: 1}"),
                         {field_at(kLineInertia, "joints[0].link.inertia.yy") +
                          ": expected an inertia in [-1e7, 1e7] kg m², got -.inf " + refused});
    expect_refused_robot(
        replace_line(kLineAMax, "    a_max: 1e400"),
        {field_at(kLineAMax, "joints[0].a_max") +
         ": expected an acceleration in [0.0573, 5.73e6]°/s², got 1e400 " + refused});
}

TEST_CASE("robot file: a mass <= 0", "[hardening][robot_file]") {
    expect_refused_robot(replace_line(kLineMass, "      mass: -3"),
                         {field_at(kLineMass, "joints[0].link.mass") +
                          ": expected a mass in [0.001, 1e5] kg, got -3"});
    expect_refused_robot(replace_line(kLineMass, "      mass: 0"),
                         {field_at(kLineMass, "joints[0].link.mass") +
                          ": expected a mass in [0.001, 1e5] kg, got 0"});
}

TEST_CASE("robot file: an inertia that is not positive definite", "[hardening][robot_file]") {
    expect_refused_robot(
        replace_line(kLineInertia, "      inertia: {xx: 0.02, yy: -0.01, zz: 0.02}"),
        {field_at(kLineInertia, "joints[0].link.inertia") +
         ": not positive definite: principal moment -0.01 kg m² about the y axis "
         "is <= 0; every principal moment (eigenvalue) of an inertia tensor must "
         "be > 0"});
}

TEST_CASE("robot file: an inertia breaking the triangle inequality", "[hardening][robot_file]") {
    expect_refused_robot(
        replace_line(kLineInertia, "      inertia: {xx: 0.05, yy: 0.02, zz: 0.02}"),
        {field_at(kLineInertia, "joints[0].link.inertia") +
         ": breaks the triangle inequality: principal moment 0.05 kg m² about the "
         "x axis is larger than the sum of the other two, 0.02 + 0.02 = 0.04"});
}

TEST_CASE("robot file: a range with min > max", "[hardening][robot_file]") {
    expect_refused_robot(replace_line(kLineRange, "    range: [90, -90]"),
                         {field_at(kLineRange, "joints[0].range") +
                          ": expected [min, max] with min <= max, got [90, -90]"});
}

TEST_CASE("robot file: v_max or a_max <= 0", "[hardening][robot_file]") {
    expect_refused_robot(replace_line(kLineVMax, "    v_max: -90"),
                         {field_at(kLineVMax, "joints[0].v_max") +
                          ": expected a speed in [0.0573, 5.73e4]°/s, got -90"});
    expect_refused_robot(replace_line(kLineAMax, "    a_max: 0"),
                         {field_at(kLineAMax, "joints[0].a_max") +
                          ": expected an acceleration in [0.0573, 5.73e6]°/s², got 0"});
}

TEST_CASE("robot file: a mesh path that does not exist", "[hardening][robot_file]") {
    const ScratchFolder folder("robot-mesh");
    expect_refused_robot(append("      visual: [{mesh: meshes/arm.obj}]\n"),
                         {field_at(kLineAppended, "joints[0].link.visual[0].mesh") +
                          ": mesh file '" + folder.file("meshes/arm.obj") +
                          "' does not exist (a relative path is "
                          "resolved against the robot file's folder, " +
                          folder.path() + ")"},
                         folder);
}

TEST_CASE("robot file: a mesh path that is a folder", "[hardening][robot_file]") {
    const ScratchFolder folder("robot-mesh");
    fs::create_directories(folder.file("arm.obj"));
    expect_refused_robot(
        append("      visual: [{mesh: arm.obj}]\n"),
        {field_at(kLineAppended, "joints[0].link.visual[0].mesh") + ": mesh file '" +
         folder.file("arm.obj") + "' is a folder, expected a mesh file"},
        folder);
}

TEST_CASE("robot file: a mesh path that is not a mesh", "[hardening][robot_file]") {
    const ScratchFolder folder("robot-mesh");
    folder.write("notes.txt", "not a mesh\n");
    expect_refused_robot(append("      visual: [{mesh: notes.txt}]\n"),
                         {field_at(kLineAppended, "joints[0].link.visual[0].mesh") + ": '" +
                          folder.file("notes.txt") +
                          "' is not a mesh file: expected one of the "
                          "extensions .obj, .stl"},
                         folder);
    // A file named like a mesh holding something else is read when the robot is drawn: still a
    // bad-input exit naming the file and the robot file's line that declares it, never a crash.
    folder.write("broken.obj", std::string("\x00\x01\x02 this is no mesh", 20));
    const std::string path =
        folder.write("robot.yaml", append("      visual: [{mesh: broken.obj}]\n"));
    const RunOutcome drawn =
        run_limited(lesson(1).path, {"--robot", path, "--output", folder.file("out")});
    INFO(drawn.err);
    CHECK(drawn.exit_code == 2);
    CHECK_THAT(drawn.err, Catch::Matchers::Contains(folder.file("broken.obj")));
    CHECK_THAT(drawn.err, Catch::Matchers::Contains(path + ":" + std::to_string(kLineAppended) +
                                                    ": field 'joints[0].link.visual[0].mesh'"));
}

TEST_CASE("robot file: a duplicate key", "[hardening][robot_file]") {
    expect_refused_robot(insert_after(kLineAlpha, "    theta: 90"),
                         {field_at(kLineAlpha + 1, "joints[0].theta") +
                          ": duplicate key 'theta' (first given at line 8)"});
}

TEST_CASE("robot file: an unknown key", "[hardening][robot_file]") {
    expect_refused_robot(
        replace_line(kLineVMax, "    vmax: 90"),
        {field_at(kLineVMax, "joints[0].vmax") +
         ": unknown key 'vmax' (did you mean 'v_max'?); allowed keys: name, type"});
}

TEST_CASE("robot file: a file of 100 MB is refused at once, unread", "[hardening][robot_file]") {
    const ScratchFolder folder("robot-huge");
    const std::string path = folder.write("huge.yaml", minimal_robot());
    fs::resize_file(path, 100'000'000);  // sparse: nothing is written, nothing need be read
    const RunOutcome outcome =
        expect_refused_argument(kLoader, {"--robot", path},
                                {path + ": the file is 100000000 bytes; a robot file may hold at "
                                        "most 16 MiB (16777216 bytes)"});
    // Reading 100 MB and parsing it as YAML takes far longer than starting the program.
    CHECK(outcome.seconds < 2.0);
}

TEST_CASE("robot file: a path that is missing, a folder or not a regular file",
          "[hardening][robot_file]") {
    const ScratchFolder folder("robot-path");
    expect_refused_argument(
        kLoader, {"--robot", folder.file("none.yaml")},
        {folder.file("none.yaml") + ": cannot open the robot file: no such file"});
    expect_refused_argument(kLoader, {"--robot", folder.path()},
                            {folder.path() + ": is a folder, not a robot file"});
    expect_refused_argument(kLoader, {"--robot", "/dev/zero"},
                            {"/dev/zero: is not a regular file; a robot file is a YAML text file"});
}

}  // namespace robomech::test
