// SPDX-License-Identifier: MIT
#include "lesson/finite_results.hpp"

#include <fmt/format.h>

#include <cmath>

#include "math/input_error.hpp"

namespace robomech {
namespace {

bool find_in(const nlohmann::json& value, const std::string& path, NonFiniteResult* found) {
    if (value.is_number_float()) {
        const double number = value.get<double>();
        if (std::isfinite(number)) return false;
        *found = {path.empty() ? "(the document)" : path, fmt::format("{}", number)};
        return true;
    }
    if (value.is_object()) {
        for (auto it = value.begin(); it != value.end(); ++it)
            if (find_in(it.value(), path.empty() ? it.key() : path + "." + it.key(), found))
                return true;
    } else if (value.is_array()) {
        for (std::size_t k = 0; k < value.size(); ++k)
            if (find_in(value[k], fmt::format("{}[{}]", path, k), found)) return true;
    }
    return false;
}

}  // namespace

NonFiniteResult find_non_finite_result(const nlohmann::json& document) {
    NonFiniteResult found;
    find_in(document, "", &found);
    return found;
}

void check_results_are_finite(const nlohmann::json& document) {
    const NonFiniteResult found = find_non_finite_result(document);
    if (found.path.empty()) return;
    throw InputError(fmt::format(
        "the result '{}' is not finite ({}): the step that computes it overflowed or divided by "
        "zero with these inputs, so no result is reported and nothing is written; bring the "
        "robot file's or the command line's numbers back to physical sizes "
        "(docs/bad-input.md lists the ranges)",
        found.path, found.value));
}

}  // namespace robomech
