// SPDX-License-Identifier: MIT
// The strict number grammar (io/number_text.hpp) for CLI11 command lines: every option CLI11
// would convert to a number is checked first, so "0x10", "1_000", "nan", "inf" and "1e-400" are
// refused with the same words everywhere, and a range check can never let NaN through (CLI11's
// own Range compares, and NaN compares false). Header-only: every program with a CLI11 command
// line links CLI11 already.
#pragma once

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <string>

#include "io/number_text.hpp"
#include "io/physical_ranges.hpp"

namespace robomech {

inline CLI::Validator strict_number_validator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const NumberText number = read_number_text(text);
            if (number.kind == NumberTextKind::Number) return "";
            return "'" + text + "' " + describe_number_problem(number.kind);
        },
        "");
}

inline CLI::Validator strict_whole_number_validator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            long long ignored = 0;
            if (read_whole_number_text(text, &ignored)) return "";
            return "'" + text + "' is not a whole number (digits only, e.g. 200)";
        },
        "");
}

// A number within `range` (NaN-proof); the message names the range and its unit.
inline CLI::Validator physical_range_validator(const PhysicalRange& range) {
    return CLI::Validator(
        [range](std::string& text) -> std::string {
            const NumberText number = read_number_text(text);
            if (number.kind != NumberTextKind::Number)
                return "'" + text + "' " + describe_number_problem(number.kind);
            if (!is_in_range(number.value, range))
                return fmt::format("expected {}, got {}", describe_range(range), text);
            return "";
        },
        "");
}

// Adds the strict grammar to every option of `app` whose value CLI11 converts to a number.
inline void require_strict_numbers(CLI::App& app) {
    for (CLI::Option* option : app.get_options()) {
        const std::string type = option->get_type_name();
        if (type.rfind("FLOAT", 0) == 0)
            option->check(strict_number_validator());
        else if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0)
            option->check(strict_whole_number_validator());
    }
}

// InputError-free check for path options: CLI11 takes "" as a value; an empty path is never
// what a person meant (a variable that was not set), so it is refused by name.
inline CLI::Validator non_empty_path_validator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            return text.empty() ? "the path is empty; give a file or folder name" : "";
        },
        "");
}

}  // namespace robomech
