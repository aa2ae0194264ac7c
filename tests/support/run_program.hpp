// SPDX-License-Identifier: MIT
// Runs a program as a user would, capturing its exit code, standard output and standard error.
#pragma once

#include <string>
#include <vector>

namespace robomech::test {

struct ProgramResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

// Arguments are passed without a shell (each one verbatim).
ProgramResult run_program(const std::string& program, const std::vector<std::string>& arguments);

// A fresh, empty temporary folder for one test.
std::string make_temporary_folder(const std::string& stem);

}  // namespace robomech::test
