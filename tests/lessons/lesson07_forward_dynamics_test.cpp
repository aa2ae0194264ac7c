// SPDX-License-Identifier: MIT
// Lesson 7 run as a student runs it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

using Catch::Matchers::Contains;

namespace {
const std::string kLesson = LESSON07_FORWARD_DYNAMICS_EXE;

nlohmann::json run_and_read(std::vector<std::string> arguments, int expected_exit = 0) {
    const std::string folder = robomech::test::make_temporary_folder("lesson07");
    arguments.push_back("--json");
    arguments.push_back(folder + "/out.json");
    arguments.push_back("--no-figures");
    const auto result = robomech::test::run_program(kLesson, arguments);
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == expected_exit);
    std::ifstream in(folder + "/out.json");
    nlohmann::json json = nlohmann::json::parse(in);
    std::filesystem::remove_all(folder);
    return json;
}
}  // namespace

TEST_CASE("Lesson 7 with dopri5 meets the acceptance tolerances", "[lesson07]") {
    const nlohmann::json json = run_and_read({"--feedback"});
    CHECK(json.at("solver") == "dopri5");
    CHECK(json.at("frames") == 5000);
    REQUIRE(json.at("tracking_error_max").size() == 6);
    for (const auto& error : json.at("tracking_error_max")) CHECK(error.get<double>() <= 1e-5);
    for (const auto& error : json.at("feedback_tracking_error_max")) CHECK(error.get<double>() <= 1e-6);
    CHECK(json.at("free_motion_energy_drift").get<double>() <= 1e-8);
    CHECK(json.at("simbody_motion_max_abs_diff").get<double>() <= 1e-6);
    CHECK(json.at("mass_matrix_start").size() == 6);
    CHECK(json.at("F_start").size() == 6);
    CHECK(json.at("steps").get<long>() > 10);
    CHECK(json.at("all_passed").get<bool>());
}

TEST_CASE("Lesson 7 runs with every solver; Euler is the least accurate", "[lesson07]") {
    double euler_error = 0.0, rk4_error = 0.0;
    for (const std::string solver : {"rkck54", "rkf78", "abm", "rk4", "euler"}) {
        const nlohmann::json json = run_and_read({"--solver", solver, "--frames", "400"});
        CAPTURE(solver);
        double worst = 0.0;
        for (const auto& error : json.at("tracking_error_max")) worst = std::max(worst, error.get<double>());
        if (solver == "euler") euler_error = worst;
        if (solver == "rk4") rk4_error = worst;
    }
    CHECK(euler_error > 1000 * rk4_error);
}

TEST_CASE("Lesson 7 refuses bad arguments with exit code 2", "[lesson07][errors]") {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--solver", "ode15s"}, "unknown ODE solver 'ode15s'"},
        {{"--step-ratio", "0"}, "--step-ratio"},
        {{"--step-ratio", "2"}, "--step-ratio"},
        {{"--frames", "0"}, "--frames"},
        {{"--payload", "3"}, "--payload"},
    };
    for (const auto& [arguments, says] : cases) {
        const auto result = robomech::test::run_program(kLesson, arguments);
        CAPTURE(arguments, result.err);
        CHECK(result.exit_code == 2);
        CHECK_THAT(result.err, Contains(says));
    }
}
