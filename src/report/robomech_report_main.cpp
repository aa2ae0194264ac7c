// SPDX-License-Identifier: MIT
// robomech_report: the course report and the answer checker (docs/report.md).
//
//   robomech_report [--robot FILE] [--output DIR] [--no-figures]
//       runs every lesson beside it in bin/ on the robot and writes DIR/report/index.html
//       (default output/report/index.html), a self-contained page with the verification summary.
//   robomech_report --check ANSWERS.yaml [--robot FILE]
//       compares a student's hand-computed numbers (docs/answers-format.md) with the library.
//
// Exit codes: 0 the report is written and every cross-check passes (--check: every answer is
// right); 1 a lesson or a cross-check failed (--check: an answer is wrong); 2 bad input (the
// message names the argument, or the file, line and field); 3 an internal error.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "io/cli_numbers.hpp"
#include "io/robot_file.hpp"
#include "lesson/lesson_cli.hpp"
#include "math/input_error.hpp"
#include "report/answer_checker.hpp"
#include "report/answers_file.hpp"
#include "report/lesson_runner.hpp"
#include "report/report_builder.hpp"
#include "report/report_page.hpp"

namespace {

using namespace robomech;

constexpr const char* kProgram = "robomech_report";

int run_check(const std::string& answers_path, const std::string& robot_file,
              const UrdfOptions& urdf) {
    const Robot robot = robot_file.empty() ? load_default_robot() : load_robot(robot_file, urdf);
    const AnswersFile answers = load_answers(answers_path);
    const std::vector<CheckedAnswer> checked = check_answers(robot, answers);
    std::cout << fmt::format("Checking {} against the library on robot '{}'\n\n", answers_path,
                             robot.name)
              << format_checked_answers(checked);
    for (const CheckedAnswer& answer : checked)
        if (!answer.right()) return kExitCrossCheckFailed;
    return 0;
}

int run_report(const ReportOptions& options) {
    const ReportSummary summary = build_report(options, std::cout);
    std::cout << fmt::format(
        "robomech_report: {} -> {}\n",
        summary.all_passed()
            ? fmt::format("all {} cross-checks pass in {}", summary.checks,
                          format_lesson_count(summary.lessons))
            : fmt::format("{} of {} did not pass, {} of {} cross-checks failed",
                          summary.lessons_failed, format_lesson_count(summary.lessons),
                          summary.checks_failed, summary.checks),
        summary.index_path);
    return summary.all_passed() ? 0 : kExitCrossCheckFailed;
}

std::string join_arguments(int argc, char** argv) {
    std::string text = kProgram;
    for (int k = 1; k < argc; ++k) text += std::string(" ") + argv[k];
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app(
        "The robomech course report: runs every lesson on a robot and writes one "
        "self-contained HTML page; or, with --check, marks a student's answers.",
        kProgram);
    ReportOptions options;
    std::string answers_path;
    app.add_option("--robot", options.robot_file,
                   "Robot description file: YAML (docs/robot-file.md) or URDF (.urdf, "
                   "docs/urdf.md). Default: the course robot")
        ->check(non_empty_path_validator());
    std::string dh_convention = "standard";
    add_urdf_options(app, options.urdf, dh_convention);
    app.add_option("--output", options.output_folder,
                   "Folder for the lessons' results; the page goes to DIR/report/index.html")
        ->capture_default_str()
        ->check(non_empty_path_validator())
        // scripts/lessons.sh passes output/ first; a user's own --output after it wins.
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    bool no_figures = false;
    app.add_flag("--no-figures", no_figures, "Run the lessons without figures (fast)");
    app.add_option("--check", answers_path,
                   "Mark the answers in this YAML file (docs/answers-format.md) instead of "
                   "writing the report")
        ->check(non_empty_path_validator());
    app.add_option("--lessons", options.lessons_folder,
                   "Folder of the lesson programs (default: beside this program)")
        ->check(non_empty_path_validator());
    app.add_option("--timeout", options.timeout_seconds,
                   fmt::format("Seconds one lesson may take, in [{:g}, {:g}]",
                               physical::kLessonTimeout.min, physical::kLessonTimeout.max))
        ->capture_default_str()
        ->check(physical_range_validator(physical::kLessonTimeout));
    app.footer(
        "Exit codes: 0 all pass (or all answers right), 1 a cross-check failed (or an "
        "answer is wrong),\n2 bad input, naming the argument or the file, line and field.\n");
    require_strict_numbers(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << kProgram << ": error: " << e.what() << "\nRun with --help for the options.\n";
        return kExitBadInput;
    }
    options.figures = !no_figures;
    options.urdf.convention =
        dh_convention == "modified" ? DhConvention::Modified : DhConvention::Standard;
    if (has_urdf_options(app) && !is_urdf_path(options.robot_file)) {
        std::cerr << kProgram
                  << ": error: --root, --tip, --dh and --package-path apply to a URDF robot: "
                     "give it with --robot FILE.urdf\n";
        return kExitBadInput;
    }
    stop_lessons_on_interrupt();
    options.command_line = join_arguments(argc, argv);
    try {
        if (!answers_path.empty()) return run_check(answers_path, options.robot_file, options.urdf);
        return run_report(options);
    } catch (const InputError& e) {
        std::cerr << kProgram << ": error: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << kProgram << ": internal error: " << e.what() << '\n';
        return kExitInternalError;
    }
}
