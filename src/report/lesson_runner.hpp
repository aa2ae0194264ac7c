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

// The executables named lessonNN_* in `folder`, in lesson order.
std::vector<LessonProgram> find_lesson_programs(const std::string& folder);

// The folder holding the running executable (/proc/self/exe), for finding its neighbours.
std::string running_executable_folder();

struct LessonRun {
    LessonProgram program;
    std::vector<std::string> arguments;
    int exit_code = -1;           // the program's, or 128 + signal when it was killed
    std::string narration_path;   // output/<lesson>.txt (its standard output)
    std::string json_path;        // output/<lesson>.json
    std::string figures_folder;   // output/<lesson>/ (--output)
    std::optional<nlohmann::json> json;  // empty when the lesson wrote none (or it is unreadable)
    std::string error_output;     // its standard error (the bad-input message, a crash)
    double seconds = 0.0;         // wall-clock time
};

// Starts `path` with `arguments`, standard output to `stdout_path` (written atomically once the
// program ends), standard error captured. Returns the exit code (128 + signal number when the
// program was killed, 127 when it could not be started). Kills it after `timeout_seconds`.
int run_program(const std::string& path, const std::vector<std::string>& arguments,
                const std::string& stdout_path, std::string* error_output,
                double timeout_seconds);

// True when `program --help` lists `option` (e.g. "--q-final"): lessons grow options over
// time, and the report passes only those a lesson understands.
bool program_accepts_option(const std::string& path, const std::string& option);

// Runs one lesson: `program --json OUT/<name>.json --output OUT/<name> <extra...>` with its
// narration in OUT/<name>.txt. A stale JSON from an earlier run is removed first, so a lesson
// that fails to write one is never reported with old results.
LessonRun run_lesson(const LessonProgram& program, const std::string& output_folder,
                     const std::vector<std::string>& extra_arguments, double timeout_seconds);

}  // namespace robomech
