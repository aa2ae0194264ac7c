// SPDX-License-Identifier: MIT
// The benchmark's count of floating-point operations per operation, for the course robot: the
// counting build (counting/counted_chain.hpp) runs the same source with a counting scalar, and
// each count is set beside the operation's median time from the same run, as ns per
// multiply-add ((multiplications + additions) / 2, the pairs an FMA unit executes), so the
// distance to the machine's limit shows. docs/performance.md, "Counting the multiply-adds".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/engine.hpp"
#include "bench/report.hpp"
#include "counted_chain.hpp"
#include "model/robot.hpp"

namespace robomech::bench {

// The chain and the state in the counting build's plain-double terms.
robomech_count::ChainDescription describe_chain(const Robot& robot);
robomech_count::StateDescription describe_state(const BenchState& state);

struct CountRow {
    Operation operation = Operation::ForwardKinematics;
    std::optional<robomech_count::OperationCount> count;  // none: not in the counting build
    double ns_median = 0.0;                               // robomech's, from the timing table
    double ns_per_multiply_add() const;                   // NaN without a count
};

struct CountReport {
    std::string robot;  // "course"
    int n = 0;
    std::vector<CountRow> rows;  // every operation of the timing table, in its order
};

// Counts every operation once at `state` and joins robomech's medians from `timed` (the same
// robot's timing report); forward_dynamics gets the count of the route it ran.
CountReport count_operations(const Robot& robot, const BenchState& state, const RobotReport& timed);

std::string format_counts(const CountReport& report);
// [{"robot", "n", "operation", "multiplications", "additions", "divisions", "calls",
//   "multiply_adds", "ns_per_multiply_add"}]: null counts for an operation not counted.
nlohmann::json counts_to_json(const CountReport& report);

}  // namespace robomech::bench
