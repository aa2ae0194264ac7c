// SPDX-License-Identifier: MIT
// robomech_bench as a user runs it: a tiny run writes the JSON the README quotes, and bad
// arguments are refused with exit code 2 and a message naming them.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "support/run_program.hpp"

using robomech::test::make_temporary_folder;
using robomech::test::run_program;

TEST_CASE("robomech_bench writes every engine's times and agreement to JSON", "[bench][program]") {
    const std::string json = make_temporary_folder("bench") + "/bench.json";
    const auto result = run_program(
        ROBOMECH_BENCH_EXE, {"--calls", "1", "--repetitions", "5", "--sizes", "6", "--json", json});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK(result.out.find("speed targets") != std::string::npos);
    std::ifstream file(json);
    const nlohmann::json document = nlohmann::json::parse(file);
    CHECK(document["machine"].is_string());
    std::set<std::string> engines, operations;
    for (const auto& entry : document["results"]) {
        engines.insert(entry["engine"].get<std::string>());
        operations.insert(entry["operation"].get<std::string>());
        CHECK(entry["ns_min"].get<double>() <= entry["ns_median"].get<double>());
        CHECK(entry["ns_median"].get<double>() <= entry["ns_max"].get<double>());
        CHECK(entry["n"].get<int>() == 6);
        if (entry["operation"] == "forward_dynamics" && entry["engine"] == "robomech") {
            const std::string route = entry["route"].get<std::string>();
            CHECK((route == "forward_dynamics_crb" || route == "forward_dynamics_aba"));
        }
        if (entry["operation"] == "forward_dynamics_aba") CHECK(entry["engine"] == "robomech");
    }
    CHECK(engines.count("robomech") == 1);
    CHECK(engines.count("simbody") == 1);
    CHECK(operations.size() == 10);
    CHECK(operations.count("forward_dynamics_crb") == 1);
    CHECK(operations.count("forward_dynamics_aba") == 1);
    for (const auto& entry : document["agreement"]) CHECK(entry["agrees"].get<bool>());
#ifdef ROBOMECH_BENCH_HAVE_COUNTING
    // The course robot's counted operations: every timed operation, each with its count.
    CHECK(result.out.find("multiply-adds = (multiplications + additions) / 2") !=
          std::string::npos);
    REQUIRE(document["counts"].size() == 10);
    for (const auto& entry : document["counts"]) {
        INFO(entry.dump());
        CHECK(entry["robot"] == "course");
        CHECK(entry["n"].get<int>() == 6);
        const double multiply_adds = entry["multiply_adds"].get<double>();
        CHECK(multiply_adds ==
              0.5 * (entry["multiplications"].get<double>() + entry["additions"].get<double>()));
        CHECK(multiply_adds > 0.0);
        CHECK(entry["ns_per_multiply_add"].get<double>() > 0.0);
    }
#endif
}

TEST_CASE("robomech_bench refuses bad arguments with exit code 2", "[bench][program]") {
    const auto few = run_program(ROBOMECH_BENCH_EXE, {"--repetitions", "3"});
    CHECK(few.exit_code == 2);
    CHECK(few.err.find("--repetitions") != std::string::npos);
    const auto size = run_program(ROBOMECH_BENCH_EXE, {"--sizes", "0"});
    CHECK(size.exit_code == 2);
    CHECK(size.err.find("--sizes") != std::string::npos);
    const auto unknown = run_program(ROBOMECH_BENCH_EXE, {"--fast"});
    CHECK(unknown.exit_code == 2);
    CHECK(unknown.err.find("--fast") != std::string::npos);
    const auto path =
        run_program(ROBOMECH_BENCH_EXE, {"--calls", "1", "--json", "/no/such/folder/out.json"});
    CHECK(path.exit_code == 2);
    CHECK(path.err.find("--json") != std::string::npos);
}
