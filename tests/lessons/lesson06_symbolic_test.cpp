// SPDX-License-Identifier: MIT
// Lesson 6's closed forms as a reader of its JSON would use them: the plain strings of M's first
// block, read back by GiNaC's parser and evaluated at the start's q, give the numeric M the
// lesson prints at t = 0 (with the motors' armature or without, as the option says); the printed
// forms stay within the narration's 96 columns.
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
const std::string kLesson = LESSON06_INVERSE_DYNAMICS_EXE;

struct LessonRun {
    std::string out;
    nlohmann::json json;
};

LessonRun run_lesson(std::vector<std::string> arguments) {
    const std::string folder = test::make_temporary_folder("lesson06_symbolic");
    for (const char* more : {"--json", "", "--no-figures", "--frames", "11"})
        arguments.push_back(more);
    arguments[arguments.size() - 4] = folder + "/out.json";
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

// The lines of the step whose heading holds `title`, up to the next step.
std::vector<std::string> lines_of_step(const std::string& out, const std::string& title) {
    std::istringstream lines(out);
    std::vector<std::string> step;
    bool inside = false;
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("Step ", 0) == 0) inside = line.find(title) != std::string::npos;
        if (inside) step.push_back(line);
    }
    return step;
}
}  // namespace

TEST_CASE("Lesson 6's symbolic M block evaluates to the numeric M at t = 0", "[lesson06]") {
    const Robot robot = load_default_robot();
    const symbolic::SymbolicChainPoses poses = symbolic::compute_symbolic_forward_kinematics(robot);
    for (const bool motors : {true, false}) {
        const LessonRun run = run_lesson(motors ? std::vector<std::string>{}
                                                : std::vector<std::string>{"--no-motors"});
        const nlohmann::json& M_plain = run.json.at("symbolic").at("M");
        const nlohmann::json& M_numeric = run.json.at("mass_matrix_start");
        const Eigen::VectorXd q = read_vector(run.json.at("q_start"));
        REQUIRE(M_plain.size() == 3);
        for (std::size_t i = 0; i < 3; ++i)
            for (std::size_t j = 0; j < 3; ++j) {
                CAPTURE(motors, i, j, M_plain[i][j].get<std::string>());
                const GiNaC::ex entry =
                    symbolic::parse_plain(M_plain[i][j].get<std::string>(), poses.symbols);
                const double expected = M_numeric[i][j].get<double>();
                CHECK(symbolic::evaluate(entry, poses.symbols, q) ==
                      Approx(expected).margin(kDynamicsTol * std::max(1.0, std::abs(expected))));
            }
        // The armature (3 kg on joint 2, kg m² on the others) is on the diagonal only with motors.
        const double M22 = symbolic::evaluate(
            symbolic::parse_plain(M_plain[1][1].get<std::string>(), poses.symbols), poses.symbols,
            q);
        CHECK(M22 == Approx(motors ? 29.8 : 26.8).margin(kDynamicsTol));
        for (const char* key : {"J_named", "Phi_g2", "g", "c"})
            CHECK(run.json.at("symbolic").contains(key));
        CHECK(run.json.at("symbolic_latex").contains("M"));
    }
}

TEST_CASE("Lesson 6's closed forms print within 96 columns", "[lesson06]") {
    const LessonRun run = run_lesson({});
    const std::vector<std::string> lines = lines_of_step(run.out, "The closed forms");
    REQUIRE(lines.size() > 20);
    for (const std::string& line : lines) {
        CAPTURE(line);
        CHECK(display_columns(line) <= 96);
    }
}
