// SPDX-License-Identifier: MIT
// The cross-check table every lesson ends its steps with: each quantity the lesson computed with
// the matrix method, what it was compared against (Simbody, an identity, finite differences),
// the measured difference, the tolerance, and a pass mark. A lesson exits non-zero when any row
// fails, and the rows go into its JSON for the report's verification summary.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace robomech {

struct CrossCheckRow {
    std::string quantity;
    std::string reference;
    double difference = 0.0;
    double tolerance = 0.0;
    bool passed() const;  // false for a non-finite difference
};

class CrossCheckTable {
public:
    void add(std::string quantity, std::string reference, double difference, double tolerance);
    void print(const std::string& title) const;
    bool all_passed() const;
    double max_difference() const;
    const std::vector<CrossCheckRow>& rows() const { return rows_; }
    nlohmann::json to_json() const;

private:
    std::vector<CrossCheckRow> rows_;
};

}  // namespace robomech
