// SPDX-License-Identifier: MIT
#include "lesson/cross_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "lesson/narration.hpp"

namespace robomech {

bool CrossCheckRow::passed() const { return std::isfinite(difference) && difference <= tolerance; }

void CrossCheckTable::add(std::string quantity, std::string reference, double difference,
                          double tolerance) {
    rows_.push_back({std::move(quantity), std::move(reference), difference, tolerance});
}

void CrossCheckTable::print(const std::string& title) const {
    std::cout << title << '\n';
    std::vector<std::vector<std::string>> rows;
    for (const auto& row : rows_)
        rows.push_back({row.quantity, row.reference, fmt::format("{:.3e}", row.difference),
                        fmt::format("{:.0e}", row.tolerance), row.passed() ? "pass" : "FAIL"});
    print_table({"quantity", "compared with", "max |difference|", "tolerance", ""}, rows);
    std::cout << (all_passed() ? "All cross-checks pass.\n" : "SOME CROSS-CHECKS FAIL.\n");
}

bool CrossCheckTable::all_passed() const {
    return std::all_of(rows_.begin(), rows_.end(), [](const auto& row) { return row.passed(); });
}

double CrossCheckTable::max_difference() const {
    double largest = 0.0;
    for (const auto& row : rows_) {
        if (!std::isfinite(row.difference)) return row.difference;
        largest = std::max(largest, row.difference);
    }
    return largest;
}

nlohmann::json CrossCheckTable::to_json() const {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : rows_)
        rows.push_back({{"quantity", row.quantity},
                        {"reference", row.reference},
                        {"difference", row.difference},
                        {"tolerance", row.tolerance},
                        {"passed", row.passed()}});
    return rows;
}

}  // namespace robomech
