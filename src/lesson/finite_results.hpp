// SPDX-License-Identifier: MIT
// The last guard before a result is shown or saved: every number of a lesson's results document
// must be finite. JSON has no inf or NaN (nlohmann writes them as null), and a NaN compared
// with a tolerance passes no check and fails none, so a non-finite result is an error that names
// the result and what to change, never a pass.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace robomech {

// The JSON path of the first non-finite number in `document` ("phi[3][2]") and its value as
// text, or an empty path when every number is finite.
struct NonFiniteResult {
    std::string path;
    std::string value;
};
NonFiniteResult find_non_finite_result(const nlohmann::json& document);

// Throws InputError "the result 'phi[3][2]' is not finite (nan): ..." for the first one.
void check_results_are_finite(const nlohmann::json& document);

}  // namespace robomech
