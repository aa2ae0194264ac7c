// SPDX-License-Identifier: MIT
// The one exception type for bad input: a robot file, a command-line argument, a value out of
// range. Programs catch it, print what() and exit with code 2 (kExitBadInput). Its message names
// where the bad value came from (file:line, field or argument) and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace robomech {

constexpr int kExitBadInput = 2;
constexpr int kExitCrossCheckFailed = 1;
constexpr int kExitInternalError = 3;

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace robomech
