// SPDX-License-Identifier: MIT
// robomech_bench: times the course's operations for robomech and, in the same process and run,
// for the Simbody twin, Orocos KDL and MuJoCo, on the course robot and on random revolute chains
// (n = 6, 12, 24, 48 by default). Before any clock runs, every engine is checked against
// robomech (agreement.hpp); an engine that disagrees gets no time. Method: measurement.hpp.
// Exit codes: 0 every engine agrees, 1 an engine disagreed (its times are not reported),
// 2 bad arguments. docs/performance.md explains the numbers.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "bench/bench_robots.hpp"
#include "bench/engine.hpp"
#include "bench/measurement.hpp"
#include "bench/report.hpp"
#ifdef ROBOMECH_BENCH_HAVE_COUNTING
#include "bench/operation_counts.hpp"
#endif
#include "io/atomic_file.hpp"
#include "io/cli_numbers.hpp"
#include "io/robot_file.hpp"
#include "math/input_error.hpp"

namespace robomech::bench {
namespace {

constexpr int kPoolSize = 64;      // states cycled through by every timed call
constexpr int kCheckedStates = 8;  // states of the pool the agreement check compares

// robomech with its forward dynamics run by one of its two routes: what the forward_dynamics row
// times against the peers, once the two routes' own rows have shown which is faster.
class RoutedEngine final : public Engine {
public:
    RoutedEngine(Engine& engine, Operation route) : engine_(engine), route_(route) {}
    std::string name() const override { return engine_.name(); }
    bool supports(Operation operation) const override { return engine_.supports(operation); }
    EngineResults evaluate(const BenchState& state) override { return engine_.evaluate(state); }
    double run(Operation operation, const std::vector<BenchState>& pool, int calls) override {
        return engine_.run(operation == Operation::ForwardDynamics ? route_ : operation, pool,
                           calls);
    }

private:
    Engine& engine_;
    Operation route_;
};

// The route of the two rows already timed with the smaller median.
Operation faster_route(const std::vector<OperationTimings>& operations) {
    double crb = 0.0, aba = 0.0;
    for (const OperationTimings& op : operations) {
        if (op.operation == Operation::ForwardDynamicsCrb) crb = op.timings.front().median();
        if (op.operation == Operation::ForwardDynamicsAba) aba = op.timings.front().median();
    }
    return aba < crb ? Operation::ForwardDynamicsAba : Operation::ForwardDynamicsCrb;
}

std::vector<std::unique_ptr<Engine>> make_engines(const Robot& robot) {
    std::vector<std::unique_ptr<Engine>> engines;
    engines.push_back(make_robomech_engine(robot));
    engines.push_back(make_simbody_engine(robot));
#ifdef ROBOMECH_BENCH_HAVE_KDL
    engines.push_back(make_kdl_engine(robot));
#endif
#ifdef ROBOMECH_BENCH_HAVE_MUJOCO
    engines.push_back(make_mujoco_engine(robot));
#endif
    return engines;
}

RobotReport benchmark_robot(const std::string& label, const Robot& robot,
                            const TimingSettings& settings, std::uint64_t seed) {
    RobotReport report;
    report.robot = label;
    report.n = robot.dof();
    const std::vector<BenchState> pool = make_state_pool(robot, kPoolSize, seed);
    const std::vector<BenchState> checked(pool.begin(), pool.begin() + kCheckedStates);
    std::vector<std::unique_ptr<Engine>> engines = make_engines(robot);

    std::vector<EngineResults> reference;
    for (const BenchState& state : checked) reference.push_back(engines[0]->evaluate(state));
    report.round_trip = check_round_trip(checked, reference);
    std::vector<Engine*> agreeing = {engines[0].get()};
    for (std::size_t e = 1; e < engines.size(); ++e) {
        std::vector<EngineResults> results;
        for (const BenchState& state : checked) results.push_back(engines[e]->evaluate(state));
        report.agreements.push_back(compare_results(engines[e]->name(), reference, results));
        if (report.agreements.back().passed())
            agreeing.push_back(engines[e].get());
        else
            report.refused.push_back(engines[e]->name());
    }
    if (!report.round_trip.passed()) report.refused.push_back("robomech");

    for (const auto& engine : engines) report.engines.push_back(engine->name());
    for (const Operation operation : all_operations()) {
        if (!engines[0]->supports(operation)) continue;
        std::vector<Engine*> timed;      // robomech first: it is the reference, and always agrees
        for (Engine* engine : agreeing)  // with itself (its own round trip is reported above)
            if (engine->supports(operation)) timed.push_back(engine);
        // all_operations() lists the two routes before forward_dynamics.
        if (operation == Operation::ForwardDynamics)
            report.forward_dynamics_route = faster_route(report.operations);
        RoutedEngine routed(*engines[0], report.forward_dynamics_route);
        timed.front() = &routed;
        report.operations.push_back(
            {operation, time_interleaved(timed, operation, pool, settings)});
    }
    return report;
}

int run(int argc, char** argv) {
    CLI::App app("Times robomech against the Simbody twin, Orocos KDL and MuJoCo in one run",
                 "robomech_bench");
    TimingSettings settings;
    std::string json_path;
    std::vector<int> sizes = {6, 12, 24, 48};
    app.add_option("--json", json_path, "Write the results to this JSON file")
        ->check(non_empty_path_validator());
    app.add_option("--repetitions", settings.repetitions,
                   "Repetitions per operation and engine (median and spread over them)")
        ->check(CLI::Range(5, 1000));
    app.add_option("--calls", settings.fixed_calls,
                   "Calls per repetition (default 0: calibrated to --seconds per repetition)")
        ->check(CLI::Range(0, 100000000));
    app.add_option("--seconds", settings.repetition_seconds,
                   "Seconds per repetition when calibrating (default 0.012)")
        ->check(CLI::Range(0.001, 1.0));
    app.add_option("--sizes", sizes, "Joints of the random revolute chains (default 6 12 24 48)")
        ->check(CLI::Range(1, 50));
    app.footer(
        "Exit codes: 0 all engines agree, 1 an engine disagreed (no time reported for "
        "it), 2 bad arguments.");
    require_strict_numbers(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "robomech_bench: error: " << e.what()
                  << "\nRun with --help for the options.\n";
        return 2;
    }
    try {
        if (!json_path.empty()) check_output_path(json_path, "--json");
        std::vector<RobotReport> reports;
        std::cout << "machine: " << describe_machine() << "\n\n";
        const auto add = [&](const std::string& label, const Robot& robot, std::uint64_t seed) {
            reports.push_back(benchmark_robot(label, robot, settings, seed));
            std::cout << format_agreement(reports.back()) << format_table(reports.back())
                      << std::endl;
        };
        const Robot course = load_default_robot();
        add("course", course, 1);
        for (const int n : sizes) add("random", make_random_revolute_chain(n, 1000 + n), 2 + n);
        const std::vector<Target> targets = evaluate_targets(reports);
        std::cout << format_targets(targets);
        nlohmann::json json = to_json(reports, targets);
#ifdef ROBOMECH_BENCH_HAVE_COUNTING
        // One state of the course robot's pool, the first of those benchmark_robot timed.
        const CountReport counts = count_operations(
            course, make_state_pool(course, kPoolSize, 1).front(), reports.front());
        std::cout << "\n" << format_counts(counts) << "\n";
        json["counts"] = counts_to_json(counts);
#endif
        double checksum = 0.0;
        for (const RobotReport& report : reports)
            for (const OperationTimings& op : report.operations)
                for (const Timing& timing : op.timings) checksum += timing.checksum;
        std::cout << "checksum of every result: " << checksum << "\n";
        if (!json_path.empty()) write_file_atomically(json_path, json.dump(2) + "\n", "--json");
        for (const RobotReport& report : reports)
            if (!report.refused.empty()) return 1;
        return 0;
    } catch (const InputError& e) {
        std::cerr << "robomech_bench: error: " << e.what() << '\n';
        return 2;
    }
}

}  // namespace
}  // namespace robomech::bench

int main(int argc, char** argv) { return robomech::bench::run(argc, argv); }
