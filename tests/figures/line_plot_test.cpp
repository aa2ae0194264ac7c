// SPDX-License-Identifier: MIT
// Figures: the CSV always, the gnuplot PNG and SVG when gnuplot is installed (skipped with a
// warning when it is not), a clear message and the CSV when it is missing, bad input refused.
#include "figures/line_plot.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/external_program.hpp"
#include "io/robot_file.hpp"
#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::stringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

struct Samples {
    std::vector<double> t;
    Eigen::MatrixXd q;
};

Samples make_samples(int n_joints) {
    Samples s;
    s.q.resize(21, n_joints);
    for (int k = 0; k <= 20; ++k) {
        s.t.push_back(0.05 * k);
        for (int j = 0; j < n_joints; ++j) s.q(k, j) = (j + 1) * s.t.back() * s.t.back();
    }
    return s;
}

}  // namespace

TEST_CASE("Joint plots: the CSV has a header with units and one row per sample", "[figures]") {
    const Robot robot = load_default_robot();
    const Samples s = make_samples(6);
    const std::string folder = test::make_temporary_folder("figures-csv");
    PlotOptions options;
    options.png = options.svg = false;  // the data only
    const FigureFiles files = write_joint_plots(
        folder, "positions", "Joint positions", s.t, s.q, make_joint_labels(robot, "q"),
        make_joint_units(robot, JointQuantity::Position), options);
    CHECK(files.csv == folder + "/positions.csv");
    CHECK(files.script == folder + "/positions.gp");
    CHECK(files.png.empty());
    const std::vector<std::string> lines = lines_of(read_text(files.csv));
    REQUIRE(lines.size() == 22);
    CHECK(lines[0] == "t [s],q1 [rad],q2 [m],q3 [m],q4 [rad],q5 [rad],q6 [rad]");
    CHECK(lines[2] == "0.05,0.0025,0.005,0.0075,0.01,0.0125,0.015");
    const std::string script = read_text(files.script);
    CHECK_THAT(script, Contains("set multiplot layout 3,2"));
    CHECK_THAT(script, Contains("'q3 [m]'"));
    std::filesystem::remove_all(folder);
}

TEST_CASE("gnuplot draws the PNG and the SVG, one panel per joint", "[figures]") {
    if (find_program("gnuplot").empty()) {
        WARN("gnuplot is not installed: skipping the drawing checks");
        return;
    }
    const Robot robot = load_default_robot();
    const Samples s = make_samples(6);
    const std::string folder = test::make_temporary_folder("figures-gnuplot");
    Eigen::MatrixXd shifted = s.q.array() + 0.01;
    const FigureFiles files = write_joint_comparison_plots(
        folder, "compare", "Planned and integrated q(t)", s.t,
        {{"planned", s.q}, {"integrated", shifted}}, make_joint_labels(robot, "q"),
        make_joint_units(robot, JointQuantity::Acceleration));
    INFO(files.message);
    REQUIRE(files.plotted);
    CHECK(files.png == folder + "/compare.png");
    CHECK(files.svg == folder + "/compare.svg");
    CHECK(read_text(files.png).substr(1, 3) == "PNG");
    const std::string svg = read_text(files.svg);
    CHECK_THAT(svg, Contains("<svg"));
    CHECK_THAT(svg, Contains("rad/s²"));
    CHECK_THAT(svg, Contains("integrated"));
    CHECK(files.written().size() == 4);
    // No temporary file left behind.
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        CHECK_THAT(entry.path().string(), !Contains(".tmp"));
    std::filesystem::remove_all(folder);
}

TEST_CASE("Without gnuplot: a clear message, and the CSV and the script are written", "[figures]") {
    const Robot robot = load_default_robot();
    const Samples s = make_samples(6);
    const std::string folder = test::make_temporary_folder("figures-no-gnuplot");
    PlotOptions options;
    options.gnuplot = folder + "/no-such-gnuplot";
    const FigureFiles files =
        write_joint_plots(folder, "positions", "q(t)", s.t, s.q, make_joint_labels(robot, "q"),
                          make_joint_units(robot, JointQuantity::Position), options);
    CHECK_FALSE(files.plotted);
    CHECK_THAT(files.message, Contains("not found"));
    CHECK_THAT(files.message, Contains("gnuplot"));
    CHECK_THAT(files.message, Contains(files.csv));
    CHECK(std::filesystem::exists(files.csv));
    CHECK(std::filesystem::exists(files.script));
    CHECK(files.png.empty());
    CHECK(files.svg.empty());
    CHECK_FALSE(std::filesystem::exists(folder + "/positions.png"));
    std::filesystem::remove_all(folder);
}

TEST_CASE("Bad plot input is refused before anything is written", "[figures]") {
    const Robot robot = load_default_robot();
    const Samples s = make_samples(6);
    const std::string folder = test::make_temporary_folder("figures-bad");
    const auto labels = make_joint_labels(robot, "q");
    const auto units = make_joint_units(robot, JointQuantity::Position);
    CHECK_THROWS_AS(write_joint_plots(folder, "x", "", s.t, s.q.topRows(5), labels, units),
                    std::invalid_argument);
    CHECK_THROWS_AS(
        write_joint_plots(folder, "x", "", s.t, s.q,
                          std::vector<std::string>(labels.begin(), labels.end() - 1), units),
        std::invalid_argument);
    CHECK_THROWS_AS(write_line_plot(folder, "x", LinePlot{}), std::invalid_argument);
    CHECK(std::filesystem::is_empty(folder));
    CHECK(make_joint_units(robot, JointQuantity::Action)[1] == "N");
    CHECK(make_joint_units(robot, JointQuantity::Velocity)[0] == "rad/s");
    CHECK(make_joint_labels(robot, "tau")[5] == "tau6");
    std::filesystem::remove_all(folder);
}
