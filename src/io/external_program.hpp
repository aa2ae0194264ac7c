// SPDX-License-Identifier: MIT
// Running the helper programs robomech uses when they are installed (gnuplot for figures, ffmpeg
// for videos): found in PATH, started without a shell (arguments verbatim), stdin from /dev/null,
// standard output and error captured together.
#pragma once

#include <string>
#include <vector>

namespace robomech {

// `program` itself when it names a file (contains '/'), else its first executable match in
// PATH; empty when there is none.
std::string find_program(const std::string& program);

struct ProgramRun {
    int exit_code = -1;  // -1: could not start, or killed by a signal
    std::string output;  // standard output and error together
};

// Runs `program arguments...` and waits for it to finish.
ProgramRun run_external_program(const std::string& program,
                                const std::vector<std::string>& arguments);

// For a SIGINT or SIGTERM handler (async-signal-safe): kills the program run_external_program
// is waiting for, waits for it, and removes its output log, so that a gnuplot or ffmpeg cannot
// go on writing into a staging folder the handler is about to remove.
void stop_external_program_for_signal();

}  // namespace robomech
