// SPDX-License-Identifier: MIT
// Running the lesson programs for the report: each lesson executable (found beside the report's
// own in bin/) is started with --json and --output, its narration goes to output/<lesson>.txt
// as scripts/lessons.sh writes it, and its JSON is read back. A lesson that fails (exit 1: a
// cross-check; 2: bad input; a crash) is recorded, not fatal: the report shows what happened.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace robomech {

struct LessonProgram {
    std::string name;  // lesson01_dh_frames
    std::string path;  // absolute path of the executable
};

// On SIGINT or SIGTERM the report passes the signal on to the lesson running (which removes its
// temporaries and says so), removes its own, says so and ends with the signal.
void stop_lessons_on_interrupt();

// The executables named lessonNN_* in `folder`, in lesson order.
std::vector<LessonProgram> find_lesson_programs(const std::string& folder);

// The folder holding the running executable (/proc/self/exe), for finding its neighbours.
std::string running_executable_folder();

struct LessonRun {
    LessonProgram program;
    std::vector<std::string> arguments;
    int exit_code = -1;                  // the program's, or 128 + signal when it was killed
    std::string narration_path;          // output/<lesson>.txt (its standard output)
    std::string json_path;               // output/<lesson>.json
    std::string figures_folder;          // output/<lesson>/ (--output)
    std::optional<nlohmann::json> json;  // empty when the lesson wrote none (or it is unreadable)
    std::string error_output;            // its standard error (the bad-input message, a crash)
    double seconds = 0.0;                // wall-clock time
    bool timed_out = false;              // stopped by the report's --timeout
};

// Starts `path` with `arguments`, standard output to `stdout_path` (written atomically once the
// program ends), standard error captured. Returns the exit code (128 + signal number when the
// program was killed, 127 when it could not be started). After `timeout_seconds` kills its
// whole process group (it runs in one of its own) and sets *timed_out.
int run_program(const std::string& path, const std::vector<std::string>& arguments,
                const std::string& stdout_path, std::string* error_output, double timeout_seconds,
                bool* timed_out = nullptr);

// True when `program --help` lists `option` (e.g. "--q-final"): lessons grow options over
// time, and the report passes only those a lesson understands.
bool program_accepts_option(const std::string& path, const std::string& option);

// Runs one lesson: `program --json OUT/<name>.json --output OUT/<name> <extra...>` with its
// narration in OUT/<name>.txt. When those are entries of the report's staged set (the report
// passes --staged-in), they start empty and are read there, so a lesson that fails to write a
// JSON is never reported with old results.
LessonRun run_lesson(const LessonProgram& program, const std::string& output_folder,
                     const std::vector<std::string>& extra_arguments, double timeout_seconds);

}  // namespace robomech
