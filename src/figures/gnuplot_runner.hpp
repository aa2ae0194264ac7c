// SPDX-License-Identifier: MIT
// Internal to the figures module: finding gnuplot and running a script with it, without a shell.
#pragma once

#include <string>

namespace robomech::figures {

// `program` itself when it names a file (contains '/'), else its first executable match in
// PATH; empty when there is none.
std::string find_program(const std::string& program);

struct RunResult {
    int exit_code = -1;  // -1: could not start or killed by a signal
    std::string output;  // standard output and error together
};

// Runs `program script`, waiting for it to finish.
RunResult run_script(const std::string& program, const std::string& script);

}  // namespace robomech::figures
