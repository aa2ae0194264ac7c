// SPDX-License-Identifier: MIT
#include "bench/operation_counts.hpp"

#include <fmt/format.h>

#include <cmath>

namespace robomech::bench {
namespace {

robomech_count::BodyDescription describe_body(const LinkInertia& inertia) {
    return {inertia.mass, inertia.com_in_link, inertia.inertia_about_com};
}

// The counting build's name of the operation robomech runs for `operation`, or none.
std::optional<std::string> counted_name(Operation operation, Operation forward_dynamics_route) {
    switch (operation) {
        case Operation::ForwardDynamics:
            return operation_name(forward_dynamics_route);
        default:
            return operation_name(operation);
    }
}

double robomech_median(const RobotReport& report, Operation operation) {
    for (const OperationTimings& op : report.operations)
        if (op.operation == operation)
            for (const Timing& timing : op.timings)
                if (timing.engine == "robomech") return timing.median();
    return NAN;
}

}  // namespace

robomech_count::ChainDescription describe_chain(const Robot& robot) {
    robomech_count::ChainDescription chain;
    chain.modified_convention = robot.convention == DhConvention::Modified;
    for (const Joint& joint : robot.joints)
        chain.joints.push_back({joint.dh.type == JointType::Prismatic, joint.dh.theta, joint.dh.d,
                                joint.dh.a, joint.dh.alpha(), joint.armature, joint.limits.q_min,
                                joint.limits.q_max, joint.limits.v_max, joint.limits.a_max,
                                joint.limits.d_max});
    for (const Link& link : robot.links) chain.links.push_back(describe_body(link.inertia));
    chain.payload = describe_body(robot.payload.full_load);
    chain.payload_ratio = robot.payload.ratio;
    chain.gravity_in_0 = robot.gravity_in_0;
    chain.M_n_t = robot.M_n_t.to_matrix();
    return chain;
}

robomech_count::StateDescription describe_state(const BenchState& state) {
    return {state.q, state.qd, state.qdd, state.phi, state.t, state.M_0_t};
}

double CountRow::ns_per_multiply_add() const {
    return count && count->multiply_adds() > 0.0 ? ns_median / count->multiply_adds() : NAN;
}

CountReport count_operations(const Robot& robot, const BenchState& state,
                             const RobotReport& timed) {
    const robomech_count::CountedRun run =
        robomech_count::count_operations(describe_chain(robot), describe_state(state));
    CountReport report{timed.robot, timed.n, {}};
    for (const OperationTimings& op : timed.operations) {
        CountRow row;
        row.operation = op.operation;
        row.ns_median = robomech_median(timed, op.operation);
        const std::optional<std::string> name =
            counted_name(op.operation, timed.forward_dynamics_route);
        for (const robomech_count::OperationCount& count : run.counts)
            if (name && count.operation == *name) row.count = count;
        report.rows.push_back(row);
    }
    return report;
}

std::string format_counts(const CountReport& report) {
    std::string text = fmt::format(
        "Floating-point operations, counted (course robot, n = {}): multiply-adds = "
        "(multiplications + additions) / 2;\ncalls: sqrt, sin, cos, atan2, ...; - not counted "
        "(docs/performance.md)\n",
        report.n);
    text += fmt::format("{:<22} {:>8} {:>8} {:>6} {:>6} {:>10} {:>9} {:>12}\n", "operation", "mul",
                        "add", "div", "calls", "mul-adds", "ns", "ns/mul-add");
    for (const CountRow& row : report.rows) {
        const std::string name = operation_name(row.operation);
        if (!row.count) {
            text += fmt::format("{:<22} {:>8} {:>8} {:>6} {:>6} {:>10} {:>9.0f} {:>12}\n", name,
                                "-", "-", "-", "-", "-", row.ns_median, "-");
            continue;
        }
        const robomech_count::OperationCount& c = *row.count;
        text += fmt::format("{:<22} {:>8} {:>8} {:>6} {:>6} {:>10.1f} {:>9.0f} {:>12.3f}\n", name,
                            c.multiplications, c.additions, c.divisions, c.calls, c.multiply_adds(),
                            row.ns_median, row.ns_per_multiply_add());
    }
    return text;
}

nlohmann::json counts_to_json(const CountReport& report) {
    nlohmann::json rows = nlohmann::json::array();
    for (const CountRow& row : report.rows) {
        nlohmann::json entry = {
            {"robot", report.robot}, {"n", report.n}, {"operation", operation_name(row.operation)}};
        for (const char* field : {"multiplications", "additions", "divisions", "calls",
                                  "multiply_adds", "ns_per_multiply_add"})
            entry[field] = nullptr;
        if (row.count) {
            entry["multiplications"] = row.count->multiplications;
            entry["additions"] = row.count->additions;
            entry["divisions"] = row.count->divisions;
            entry["calls"] = row.count->calls;
            entry["multiply_adds"] = row.count->multiply_adds();
            entry["ns_per_multiply_add"] = row.ns_per_multiply_add();
        }
        rows.push_back(entry);
    }
    return rows;
}

}  // namespace robomech::bench
