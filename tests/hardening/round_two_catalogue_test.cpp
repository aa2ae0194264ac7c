// SPDX-License-Identifier: MIT
// The bad-input catalogue, second round (docs/bad-input.md): outputs that touch only what is
// theirs, one strict number grammar, physical bounds on every number, bounded resources, text
// that is valid UTF-8. Each case runs the real programs (lessons, robomech_report,
// robomech_bench) on files in a scratch folder, and checks exit code 2, the message, the time
// taken and that nothing outside the program's own outputs changed.
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "hardening_support.hpp"
#include "io/robot_file_helpers.hpp"

namespace robomech::test {
namespace {

namespace fs = std::filesystem;

// robomech_report and robomech_bench are built into the same folder as the lessons.
std::string program_beside_lessons(const std::string& name) {
    return (fs::path(lesson(1).path).parent_path() / name).string();
}

bool is_character_device(const std::string& path) {
    struct stat info {};
    return ::lstat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
}

bool is_fifo(const std::string& path) {
    struct stat info {};
    return ::lstat(path.c_str(), &info) == 0 && S_ISFIFO(info.st_mode);
}

RunOutcome expect_program_refuses(const std::string& program,
                                  const std::vector<std::string>& arguments,
                                  const std::vector<std::string>& says,
                                  const RunLimits& limits = {}) {
    const RunOutcome outcome = run_limited(program, arguments, limits);
    INFO(program << " " << Catch::Detail::stringify(arguments) << "\nstderr: " << outcome.err);
    CHECK_FALSE(outcome.timed_out);
    CHECK(outcome.exit_code == 2);
    for (const std::string& text : says) CHECK_THAT(outcome.err, Catch::Matchers::Contains(text));
    return outcome;
}

}  // namespace

TEST_CASE("output: --json onto a device node or a FIFO is refused and the node stays",
          "[hardening][output]") {
    const ScratchFolder folder("device");
    const std::string device = folder.file("null-copy");
    const std::string fifo = folder.file("pipe");
    // A copy of /dev/null (char 1:3), as the tests run as root; and a named pipe.
    REQUIRE(::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0);
    REQUIRE(::mkfifo(fifo.c_str(), 0666) == 0);
    expect_refused_argument(1, {"--json", device},
                            {"--json: '" + device + "' is a character device, not a regular file"});
    CHECK(is_character_device(device));
    // Refused from its type: the FIFO is never opened, so nothing waits for a reader.
    const RunOutcome on_fifo = expect_refused_argument(
        1, {"--json", fifo}, {"--json: '" + fifo + "' is a FIFO (named pipe), not a regular file"});
    CHECK(on_fifo.seconds < 5.0);
    CHECK(is_fifo(fifo));
    expect_program_refuses(program_beside_lessons("robomech_bench"), {"--json", device},
                           {"--json: '" + device + "' is a character device"});
    CHECK(is_character_device(device));
    // A symbolic link to the device is the device.
    fs::create_symlink(device, folder.file("link"));
    expect_refused_argument(1, {"--json", folder.file("link")}, {"is a character device"});
    CHECK(is_character_device(device));
}

TEST_CASE("output: a 250-character --json name works, a name too long is refused before work",
          "[hardening][output]") {
    const ScratchFolder folder("long-name");
    const std::string legal = folder.file(std::string(245, 'j') + ".json");
    const RunOutcome written = run_limited(lesson(1).path, {"--json", legal, "--no-figures"});
    CAPTURE(written.err);
    CHECK(written.exit_code == 0);
    CHECK(fs::is_regular_file(legal));
    const std::string too_long = folder.file(std::string(256, 'j'));
    expect_refused_argument(1, {"--json", too_long},
                            {"is 256 characters long; a file name may have at most 255"});
    expect_program_refuses(lesson(7).path, {"--output", folder.file(std::string(300, 'o'))},
                           {"--output: the name '", "is 300 characters long"});
}

TEST_CASE("output: empty paths and --json - are refused", "[hardening][output]") {
    expect_refused_argument(1, {"--json", ""}, {"--json: the path is empty"});
    expect_refused_argument(1, {"--robot", ""}, {"--robot: the path is empty"});
    expect_program_refuses(lesson(1).path, {"--output", ""}, {"--output: the path is empty"});
    expect_refused_argument(1, {"--json", "-"},
                            {"--json: '-' (standard output) is not an output file here"});
    const std::string report = program_beside_lessons("robomech_report");
    expect_program_refuses(report, {"--check", ""}, {"--check: the path is empty"});
    expect_program_refuses(report, {"--output", ""}, {"--output: the path is empty"});
    expect_program_refuses(program_beside_lessons("robomech_bench"), {"--json", ""},
                           {"--json: the path is empty"});
}

TEST_CASE("output: three lesson 5 runs into one folder at once keep every figure",
          "[hardening][output]") {
    const ScratchFolder folder("concurrent");
    const std::vector<std::string> arguments = {"--output", folder.file("out"), "--frames", "101"};
    std::vector<RunOutcome> outcomes(3);
    std::vector<std::thread> runs;
    for (RunOutcome& outcome : outcomes)
        runs.emplace_back([&] { outcome = run_limited(lesson(5).path, arguments); });
    for (std::thread& run : runs) run.join();
    for (const RunOutcome& outcome : outcomes) {
        CAPTURE(outcome.err);
        CHECK(outcome.exit_code == 0);
    }
    for (const char* name :
         {"trapezoid_cases.png", "trapezoid_cases.svg", "trajectory_Q.png", "Trajectory.mat"})
        CHECK(fs::file_size(folder.file(std::string("out/") + name)) > 0);
    for (const auto& entry : fs::directory_iterator(folder.file("out")))
        CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
}

TEST_CASE("numbers: NaN is refused by every range check", "[hardening][numbers]") {
    expect_program_refuses(program_beside_lessons("robomech_report"), {"--timeout", "nan"},
                           {"--timeout: 'nan' is not a finite number"});
    expect_program_refuses(program_beside_lessons("robomech_report"), {"--timeout", "1e9"},
                           {"--timeout: expected a time in [1, 86400] s, got 1e9"});
    expect_program_refuses(program_beside_lessons("robomech_bench"), {"--seconds", "nan"},
                           {"--seconds: 'nan' is not a finite number"});
    expect_refused_argument(7, {"--payload", "nan"}, {"--payload: 'nan' is not a finite number"});
    // One grammar: no hexadecimal, no digit separators, no denormals.
    expect_refused_argument(1, {"--q", "0x10", "0.1", "0.4", "60", "50", "20"},
                            {"--q value 1: '0x10' is not a finite number"});
    expect_refused_argument(7, {"--frames", "1_000"}, {"--frames: '1_000' is not a whole number"});
    expect_refused_argument(3, {"--tiny", "4e-320"},
                            {"--tiny: '4e-320' is too small to be represented"});
}

TEST_CASE("command line: absurd but finite numbers are refused naming the range",
          "[hardening][command_line]") {
    expect_refused_argument(
        6, {"--mass-from-meshes", "1e-300"},
        {"--mass-from-meshes: expected a density in [1, 1e5] kg/m³, got 1e-300"});
    expect_refused_argument(
        7, {"--mass-from-meshes", "1e308"},
        {"--mass-from-meshes: expected a density in [1, 1e5] kg/m³, got 1e308"});
    expect_refused_argument(6, {"--tcp-force", "1e308", "0", "0"},
                            {"--tcp-force value 1: expected a force in [-1e6, 1e6] N, got 1e308"});
    expect_refused_argument(6, {"--tcp-moment", "0", "0", "-1e300"},
                            {"--tcp-moment value 3: expected a moment in [-1e6, 1e6] N m"});
    expect_refused_argument(7, {"--fps", "1e-300"},
                            {"--fps: expected a frame rate in [1, 120] frames per second"});
    expect_refused_argument(2, {"--pose", "1e300", "0", "1", "180", "0", "0"},
                            {"--pose value 1: expected a length in [-1000, 1000] m, got 1e300"});
}

TEST_CASE("command line: an animation beyond its pixel budget is refused before any step",
          "[hardening][command_line]") {
    const ScratchFolder folder("budget");
    const RunOutcome outcome = run_limited(lesson(7).path, {"--frame-size", "3840x3840", "--fps",
                                                            "120", "--output", folder.file("o")});
    CAPTURE(outcome.err);
    CHECK(outcome.exit_code == 2);
    CHECK_THAT(outcome.err, Catch::Matchers::Contains("--frame-size 3840x3840 at --fps 120"));
    CHECK_THAT(outcome.err,
               Catch::Matchers::Contains("an animation may draw at most 2.5e+08 pixels"));
    CHECK(outcome.out.find("Step 1") == std::string::npos);
    CHECK(outcome.seconds < 10.0);
}

TEST_CASE("robot file: absurd but finite numbers are refused naming the range",
          "[hardening][robot_file]") {
    const ScratchFolder folder("absurd");
    const auto refuse = [&](const std::string& text, const std::string& says) {
        const std::string path = folder.write("robot.yaml", text);
        expect_refused_argument(1, {"--robot", path}, {path + ":", says});
    };
    refuse(replace_line(kLineA, "    a: 1e308"),
           "field 'joints[0].a': expected a length in [-1000, 1000] m, got 1e308");
    refuse(replace_line(kLineVMax, "    v_max: 1e-300"),
           "field 'joints[0].v_max': expected a speed in [0.0573, 5.73e4]°/s, got 1e-300");
    refuse(replace_line(kLineAMax, "    a_max: 1e-300"),
           "field 'joints[0].a_max': expected an acceleration");
    refuse(replace_line(kLineMass, "      mass: 1e308"),
           "field 'joints[0].link.mass': expected a mass in [0.001, 1e5] kg, got 1e308");
    refuse(
        replace_line(kLineInertia, "      inertia: {xx: 1e308, yy: 1e308, zz: 1e308}"),
        "field 'joints[0].link.inertia.xx': expected an inertia in [-1e7, 1e7] kg m², got 1e308");
    refuse(replace_line(kLineCom, "      com: [0, 0, 1e200]"),
           "field 'joints[0].link.com[2]': expected a length in [-1000, 1000] m, got 1e200");
    refuse(append("payload: {mass: 1e308, com: [0, 0, 0], inertia: {xx: 0, yy: 0, zz: 0}}\n"),
           "field 'payload.mass': expected a mass in [0, 1e5] kg, got 1e308");
    folder.write("rod.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    for (const std::string scale : {"1e-300", "1e300", "1e39"})
        refuse(append("      visual: [{mesh: rod.obj, scale: " + scale + "}]\n"),
               "field 'joints[0].link.visual[0].scale': expected a scale factor in [0.0001, "
               "10000], got " +
                   scale);
    refuse(replace_line(kLineGravity, "gravity: [0, 0, -1e10]"), "field 'gravity[2]'");
    refuse(replace_line(kLineRange, "    range: [-1e9, 180]"), "field 'joints[0].range[0]'");
}

TEST_CASE("robot file: names must be valid UTF-8 without control characters",
          "[hardening][robot_file]") {
    const ScratchFolder folder("text");
    const auto refuse = [&](const std::string& text, const std::string& says) {
        const std::string path = folder.write("robot.yaml", text);
        expect_refused_argument(1, {"--robot", path}, {path + ":", says});
    };
    refuse(replace_line(kLineName, "name: \"\xff\xfe arm\""),
           "1: the file is not valid UTF-8 text (byte 0xff at column 8)");
    refuse(replace_line(kLineName, "name: \"red \\e[31m arm\""),
           "field 'name': the text holds a control character (0x1b) at position 5");
    refuse(replace_line(kLineName, "name: \"nul \\0 arm\""), "control character (0x00)");
    refuse(replace_line(kLineJointName, "  - name: \"tab\\there\""), "control character (0x09)");
}

TEST_CASE("robot file: aliases, huge lists and deep nesting are bounded while reading",
          "[hardening][robot_file]") {
    const ScratchFolder folder("yaml-bounds");
    // Each level repeats the one before it ten times: 10^7 values from a file of 600 bytes.
    std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int level = 1; level <= 7; ++level) {
        bomb += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
        for (int k = 0; k < 10; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(level - 1);
        bomb += "]\n";
    }
    const std::string bomb_path = folder.write("bomb.yaml", bomb);
    const RunOutcome expanded = expect_refused_argument(
        1, {"--robot", bomb_path},
        {bomb_path + ":", "the file describes more than 100000 YAML values"});
    CHECK(expanded.seconds < 5.0);
    // A flow list of 4 million numbers (8 MB), within the file-size limit.
    std::string list = "name: [";
    list.reserve(8'500'000);
    for (int k = 0; k < 4'000'000; ++k) list += "1,";
    list += "1]\n";
    const std::string list_path = folder.write("list.yaml", list);
    const RunOutcome huge = expect_refused_argument(
        1, {"--robot", list_path},
        {list_path + ":1: the file describes more than 100000 YAML values"});
    CHECK(huge.seconds < 5.0);
    const std::string deep_path =
        folder.write("deep.yaml", "name: " + std::string(100, '[') + std::string(100, ']') + "\n");
    expect_refused_argument(1, {"--robot", deep_path}, {"lists and maps nested more than 64 deep"});
}

TEST_CASE("robot file: a mesh whose material file is a FIFO, or too large, is refused",
          "[hardening][robot_file]") {
    const ScratchFolder folder("mesh-refers");
    REQUIRE(::mkfifo(folder.file("pipe.mtl").c_str(), 0666) == 0);
    folder.write("piped.obj", "mtllib pipe.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    folder.write("sparse.obj", "mtllib sparse.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    fs::resize_file(folder.write("sparse.mtl", "newmtl a\n"), 2'000'000'000);  // sparse
    for (const std::string mesh : {"piped.obj", "sparse.obj"}) {
        CAPTURE(mesh);
        const std::string robot =
            folder.write("robot.yaml", append("      visual: [{mesh: " + mesh + "}]\n"));
        RunLimits limits;
        limits.timeout_seconds = 20;
        const RunOutcome outcome =
            run_limited(lesson(6).path,
                        {"--robot", robot, "--no-figures", "--mass-from-meshes", "1000"}, limits);
        INFO(outcome.err);
        CHECK_FALSE(outcome.timed_out);
        CHECK(outcome.exit_code == 2);
        CHECK_THAT(outcome.err, Catch::Matchers::Contains("refers to a file that may not be read"));
        CHECK(outcome.seconds < 10.0);
    }
}

TEST_CASE("answers file: absurd numbers and a FIFO are refused", "[hardening][answers]") {
    const ScratchFolder folder("answers");
    const std::string report = program_beside_lessons("robomech_report");
    const std::string displacement = folder.write(
        "displacement.yaml",
        "answers:\n  - kind: joint_time\n    joint: 2\n    displacement: 1e308\n    T: 1\n");
    expect_program_refuses(report, {"--check", displacement},
                           {"field 'answers[0].displacement': expected a joint value in [-3600, "
                            "3600] ° or m, got 1e308"});
    const std::string qd =
        folder.write("qd.yaml",
                     "answers:\n  - kind: joint_actions\n    q: [-90, 0.1, 0.4, 60, 50, 20]\n"
                     "    qd: [1e300, 0, 0, 0, 0, 0]\n    qdd: [0, 0, 0, 0, 0, 0]\n"
                     "    phi: [0, 0, 0, 0, 0, 0]\n");
    expect_program_refuses(report, {"--check", qd},
                           {"field 'answers[0].qd[0]': expected a joint speed"});
    REQUIRE(::mkfifo(folder.file("pipe.yaml").c_str(), 0666) == 0);
    const RunOutcome fifo = expect_program_refuses(
        report, {"--check", folder.file("pipe.yaml")},
        {"pipe.yaml: is not a regular file; an answers file is a YAML text file"});
    CHECK(fifo.seconds < 5.0);
}

TEST_CASE("runtime: the report's --timeout stops the lesson and what it started, and says so",
          "[hardening][runtime]") {
    const ScratchFolder lessons("fake-lessons");
    // A stand-in lesson that starts a child holding its standard output, then hangs.
    const std::string fake =
        lessons.write("lesson01_hangs", "#!/bin/sh\nsleep 600 &\nexec sleep 600\n");
    fs::permissions(fake, fs::perms::owner_all);
    const ScratchFolder output("timeout-output");
    RunLimits limits;
    limits.timeout_seconds = 30;
    const RunOutcome outcome = run_limited(
        program_beside_lessons("robomech_report"),
        {"--lessons", lessons.path(), "--timeout", "1", "--no-figures", "--output", output.path()},
        limits);
    CAPTURE(outcome.out, outcome.err);
    CHECK_FALSE(outcome.timed_out);
    CHECK(outcome.exit_code == 1);
    CHECK_THAT(outcome.out,
               Catch::Matchers::Contains("lesson01_hangs timed out after 1 s (--timeout)"));
    CHECK(outcome.seconds < 10.0);
}

TEST_CASE("runtime: the report interrupted by SIGINT stops the running lesson and says so",
          "[hardening][runtime]") {
    const ScratchFolder lessons("fake-lessons");
    const ScratchFolder output("interrupt-output");
    // The stand-in lesson records its pid, then hangs: it must not outlive the report.
    const std::string pid_file = lessons.file("lesson.pid");
    fs::permissions(
        lessons.write("lesson01_hangs", "#!/bin/sh\necho $$ > " + pid_file + "\nexec sleep 600\n"),
        fs::perms::owner_all);
    RunLimits limits;
    limits.kill_when_file_exists = pid_file;
    limits.kill_signal = SIGINT;
    limits.timeout_seconds = 30;
    const RunOutcome outcome = run_limited(
        program_beside_lessons("robomech_report"),
        {"--lessons", lessons.path(), "--no-figures", "--output", output.path()}, limits);
    CAPTURE(outcome.err);
    CHECK_FALSE(outcome.timed_out);
    CHECK(outcome.exit_code == 128 + SIGINT);
    CHECK_THAT(outcome.err, Catch::Matchers::Contains("robomech_report: stopped by SIGINT"));
    const pid_t lesson_pid = std::stoi(read_file(pid_file));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    // Gone, or a zombie waiting for the init process to collect it (its parent is gone).
    const std::string stat = read_file("/proc/" + std::to_string(lesson_pid) + "/stat");
    const std::size_t state = stat.rfind(')');
    CHECK((stat.empty() || (state != std::string::npos && stat.substr(state + 2, 1) == "Z")));
    ::kill(lesson_pid, SIGKILL);
}

}  // namespace robomech::test
