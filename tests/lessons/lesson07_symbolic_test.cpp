// SPDX-License-Identifier: MIT
// Lesson 7's closed forms read back from its JSON: M's first block and F = -c - g of the first
// three joints, parsed by GiNaC with q = Qin and q̇ substituted, give the numeric M and F the
// lesson prints at the start (the armature as --no-motors says); the forms fit 96 columns.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "support/run_program.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/notes_text.hpp"

using namespace robomech;

namespace {
const std::string kLesson = LESSON07_FORWARD_DYNAMICS_EXE;

struct LessonRun {
    std::string out;
    nlohmann::json json;
};

LessonRun run_lesson(std::vector<std::string> arguments) {
    const std::string folder = test::make_temporary_folder("lesson07_symbolic");
    for (const std::string& more :
         {std::string("--json"), folder + "/out.json", std::string("--no-figures")})
        arguments.push_back(more);
    const auto result = test::run_program(kLesson, arguments);
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    std::ifstream in(folder + "/out.json");
    LessonRun run{result.out, nlohmann::json::parse(in)};
    std::filesystem::remove_all(folder);
    return run;
}

Eigen::VectorXd read_vector(const nlohmann::json& values) {
    Eigen::VectorXd v(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) v[i] = values[i].get<double>();
    return v;
}

// A plain string in q1..qn and the rates qd1..qdn, each rate given the value in `rates`.
double evaluate_with_rates(const std::string& text, const symbolic::ChainSymbols& symbols,
                           const Eigen::VectorXd& q, const Eigen::VectorXd& rates) {
    GiNaC::symtab table;
    for (const GiNaC::symbol& qi : symbols.q) table[qi.get_name()] = qi;
    GiNaC::exmap rate_values;
    for (Eigen::Index i = 0; i < rates.size(); ++i) {
        const GiNaC::symbol qd("qd" + std::to_string(i + 1));
        table[qd.get_name()] = qd;
        rate_values[qd] = rates[i];
    }
    GiNaC::parser reader(table, true);
    return symbolic::evaluate(reader(text), symbols, q, rate_values);
}

// Columns a terminal gives the line: UTF-8 code points, the combining marks (q̇) taking none.
std::size_t display_columns(const std::string& line) {
    std::size_t columns = 0;
    for (std::size_t k = 0; k < line.size(); ++k) {
        const auto byte = static_cast<unsigned char>(line[k]);
        if ((byte & 0xC0) == 0x80) continue;  // a continuation byte
        const bool combining = byte == 0xCC || (byte == 0xCD && k + 1 < line.size() &&
                                                static_cast<unsigned char>(line[k + 1]) < 0xB0);
        if (!combining) ++columns;
    }
    return columns;
}
}  // namespace

TEST_CASE("Lesson 7's symbolic M block and F evaluate to its numbers at the start", "[lesson07]") {
    const Robot robot = load_default_robot();
    const symbolic::SymbolicChainPoses poses = symbolic::compute_symbolic_forward_kinematics(robot);
    for (const bool motors : {true, false}) {
        const LessonRun run =
            run_lesson(motors ? std::vector<std::string>{"--frames", "11"}
                              : std::vector<std::string>{"--frames", "11", "--no-motors"});
        const nlohmann::json& symbolic = run.json.at("symbolic");
        const Eigen::VectorXd q = read_vector(run.json.at("q_initial"));
        const Eigen::VectorXd at_rest = Eigen::VectorXd::Zero(robot.dof());
        const nlohmann::json& M = run.json.at("mass_matrix_start");
        const nlohmann::json& F = run.json.at("F_start");
        REQUIRE(symbolic.at("M").size() == 3);
        REQUIRE(symbolic.at("F").size() == 3);
        for (std::size_t i = 0; i < 3; ++i) {
            CAPTURE(motors, i);
            for (std::size_t j = 0; j < 3; ++j) {
                const double expected = M[i][j].get<double>();
                CHECK(evaluate_with_rates(symbolic.at("M")[i][j].get<std::string>(), poses.symbols,
                                          q, at_rest) ==
                      Approx(expected).margin(kDynamicsTol * std::max(1.0, std::abs(expected))));
            }
            const std::string F_plain = symbolic.at("F")[i][0].get<std::string>();
            CHECK(evaluate_with_rates(F_plain, poses.symbols, q, at_rest) ==
                  Approx(F[i].get<double>()).margin(kDynamicsTol * 300.0));
        }
        // The velocity products are there, vanishing only at rest.
        CHECK(symbolic.at("F")[0][0].get<std::string>().find("qd1") != std::string::npos);
        const double M22 = evaluate_with_rates(symbolic.at("M")[1][1].get<std::string>(),
                                               poses.symbols, q, at_rest);
        CHECK(M22 == Approx(motors ? 29.8 : 26.8).margin(kDynamicsTol));
    }
}

TEST_CASE("Lesson 7's closed forms print within 96 columns", "[lesson07]") {
    const LessonRun run = run_lesson({"--frames", "11"});
    std::istringstream lines(run.out);
    bool inside = false;
    int printed = 0;
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("The same in closed form", 0) == 0) inside = true;
        if (line.rfind("Step 2", 0) == 0) inside = false;
        if (!inside) continue;
        ++printed;
        CAPTURE(line);
        CHECK(display_columns(line) <= 96);
    }
    CHECK(printed > 10);
}
