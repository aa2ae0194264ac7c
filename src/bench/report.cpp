// SPDX-License-Identifier: MIT
#include "bench/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <thread>

namespace robomech::bench {
namespace {

const Timing* find_timing(const OperationTimings& op, const std::string& engine) {
    for (const Timing& timing : op.timings)
        if (timing.engine == engine) return &timing;
    return nullptr;
}

const OperationTimings* find_operation(const RobotReport& report, Operation operation) {
    for (const OperationTimings& op : report.operations)
        if (op.operation == operation) return &op;
    return nullptr;
}

std::string robot_label(const RobotReport& report) {
    return report.robot == "course" ? fmt::format("course robot (n = {})", report.n)
                                    : fmt::format("random revolute chain, n = {}", report.n);
}

// robomech's median over the peer's, or NaN when either is missing.
double ratio(const RobotReport& report, Operation operation, const std::string& peer) {
    const OperationTimings* op = find_operation(report, operation);
    if (!op) return NAN;
    const Timing* ours = find_timing(*op, "robomech");
    const Timing* theirs = find_timing(*op, peer);
    return ours && theirs ? ours->median() / theirs->median() : NAN;
}

double median(const RobotReport& report, Operation operation) {
    const OperationTimings* op = find_operation(report, operation);
    const Timing* ours = op ? find_timing(*op, "robomech") : nullptr;
    return ours ? ours->median() : NAN;
}

}  // namespace

std::vector<Target> evaluate_targets(const std::vector<RobotReport>& reports) {
    std::vector<Target> targets;
    const Operation kinematic_and_dynamic[] = {Operation::InverseDynamics, Operation::MassMatrix,
                                               Operation::ToolJacobian,
                                               Operation::ForwardKinematics};
    for (const RobotReport& report : reports) {
        if (report.n != 6 && report.n != 12 && report.n != 48) continue;
        const std::string where =
            report.robot == "course" ? "course robot" : fmt::format("n = {}", report.n);
        const auto add = [&](Operation operation, const std::string& peer, double limit) {
            const double value = ratio(report, operation, peer);
            if (std::isnan(value)) return;
            targets.push_back(
                {fmt::format("{}: {} <= {}x {}", where, operation_name(operation), limit, peer),
                 value, limit});
        };
        // The mass matrix against MuJoCo's composite-rigid-body algorithm, tighter where n is
        // small: there M is most of the cost of forward dynamics by M and a factorisation.
        if (report.n == 12) {  // the one target at this size
            add(Operation::MassMatrix, "mujoco", 0.45);
            continue;
        }
        for (const Operation operation : kinematic_and_dynamic) {
            add(operation, "kdl", 0.7);
            const bool small_mass_matrix = operation == Operation::MassMatrix && report.n == 6;
            add(operation, "mujoco", small_mass_matrix ? 0.40 : 0.7);
        }
        // robomech's faster route at this n (O(n³) M and factor, or the O(n) recursion).
        add(Operation::ForwardDynamics, "mujoco", report.n == 48 ? 0.40 : 0.60);
        if (report.n == 6)
            for (const Operation operation : all_operations()) add(operation, "simbody", 1.0 / 8.0);
    }
    // Growth: the exponent p of t ∝ n^p between the chains of 12 and 48 joints.
    const RobotReport* small = nullptr;
    const RobotReport* large = nullptr;
    for (const RobotReport& report : reports) {
        if (report.robot == "random" && report.n == 12) small = &report;
        if (report.robot == "random" && report.n == 48) large = &report;
    }
    if (small && large) {
        const auto growth = [&](Operation operation, double limit, const char* what) {
            const double p = std::log(median(*large, operation) / median(*small, operation)) /
                             std::log(double(large->n) / small->n);
            if (!std::isnan(p))
                targets.push_back({fmt::format("growth n = 12 -> 48: {} exponent <= {} ({})",
                                               operation_name(operation), limit, what),
                                   p, limit});
        };
        growth(Operation::InverseDynamics, 1.2, "linear");
        growth(Operation::ForwardKinematics, 1.2, "linear");
        growth(Operation::MassMatrix, 2.2, "at most quadratic");
    }
    return targets;
}

std::string format_agreement(const RobotReport& report) {
    std::string text = fmt::format("{}: agreement with robomech (largest relative difference)\n",
                                   robot_label(report));
    text += fmt::format("  robomech  {} {:.1e} (tolerance {:.0e}) {}\n", report.round_trip.quantity,
                        report.round_trip.largest_difference, report.round_trip.tolerance,
                        report.round_trip.passed() ? "ok" : "DISAGREES");
    for (const Agreement& agreement : report.agreements) {
        text += fmt::format("  {:<9}", agreement.engine);
        for (const Comparison& c : agreement.comparisons)
            text += fmt::format(" {} {:.1e}{}", c.quantity, c.largest_difference,
                                c.passed() ? "" : " (DISAGREES)");
        text += agreement.passed() ? "  ok\n" : "  -> no time reported\n";
    }
    return text;
}

std::string format_table(const RobotReport& report) {
    const std::vector<std::string>& engines = report.engines;
    std::string text = fmt::format(
        "{}: ns per call, median ±spread ((max-min)/median) of the "
        "repetitions; ratio = robomech / peer\n",
        robot_label(report));
    text += fmt::format("  {:<20}", "operation");
    for (const std::string& engine : engines) text += fmt::format(" {:>16}", engine);
    for (const std::string& engine : engines)
        if (engine != "robomech") text += fmt::format(" {:>10}", "/" + engine);
    text += "\n";
    for (const OperationTimings& op : report.operations) {
        text += fmt::format("  {:<20}", operation_name(op.operation));
        for (const std::string& engine : engines) {
            const Timing* timing = find_timing(op, engine);
            if (!timing) {
                text += fmt::format(" {:>16}", "-");
                continue;
            }
            const double spread = 100.0 * (timing->max() - timing->min()) / timing->median();
            text += fmt::format(" {:>10.0f} ±{:>3.0f}%", timing->median(), spread);
        }
        for (const std::string& engine : engines) {
            if (engine == "robomech") continue;
            const double r = ratio(report, op.operation, engine);
            text += std::isnan(r) ? fmt::format(" {:>10}", "-") : fmt::format(" {:>9.3f}x", r);
        }
        text += "\n";
    }
    text += fmt::format("  forward_dynamics ran robomech's {}\n",
                        operation_name(report.forward_dynamics_route));
    return text;
}

std::string format_targets(const std::vector<Target>& targets) {
    std::string text = "speed targets, robomech's time as a ratio of the peer's:\n";
    int met = 0;
    for (const Target& target : targets) {
        text += fmt::format("  {:<4} {:<52} {:.3f}\n", target.met() ? "met" : "MISS",
                            target.description, target.value);
        met += target.met() ? 1 : 0;
    }
    text += fmt::format("  {} of {} met\n", met, targets.size());
    return text;
}

std::string describe_machine() {
    std::string cpu = "unknown CPU";
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);)
        if (line.rfind("model name", 0) == 0) {
            cpu = line.substr(line.find(':') + 2);
            break;
        }
    return fmt::format("{}, {} hardware threads, GCC {}, Release", cpu,
                       std::thread::hardware_concurrency(), __VERSION__);
}

nlohmann::json to_json(const std::vector<RobotReport>& reports,
                       const std::vector<Target>& targets) {
    nlohmann::json document;
    document["machine"] = describe_machine();
    document["results"] = nlohmann::json::array();
    document["agreement"] = nlohmann::json::array();
    for (const RobotReport& report : reports) {
        for (const OperationTimings& op : report.operations)
            for (const Timing& timing : op.timings) {
                nlohmann::json entry = {{"robot", report.robot},
                                        {"n", report.n},
                                        {"operation", operation_name(op.operation)},
                                        {"engine", timing.engine},
                                        {"ns_median", timing.median()},
                                        {"ns_min", timing.min()},
                                        {"ns_max", timing.max()},
                                        {"calls", timing.calls}};
                if (op.operation == Operation::ForwardDynamics && timing.engine == "robomech")
                    entry["route"] = operation_name(report.forward_dynamics_route);
                document["results"].push_back(entry);
            }
        for (const Agreement& agreement : report.agreements) {
            nlohmann::json entry = {{"robot", report.robot},
                                    {"n", report.n},
                                    {"engine", agreement.engine},
                                    {"agrees", agreement.passed()}};
            for (const Comparison& c : agreement.comparisons)
                entry[c.quantity] = c.largest_difference;
            document["agreement"].push_back(entry);
        }
    }
    document["targets"] = nlohmann::json::array();
    for (const Target& target : targets)
        document["targets"].push_back({{"target", target.description},
                                       {"value", target.value},
                                       {"limit", target.limit},
                                       {"met", target.met()}});
    return document;
}

}  // namespace robomech::bench
