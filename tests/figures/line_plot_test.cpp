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

namespace {

// The y ranges the script sets, panel by panel ("" for a panel left to gnuplot's autoscale).
std::vector<std::string> read_y_ranges(const std::string& script) {
    std::vector<std::string> ranges;
    const std::string commands = script.substr(0, script.find("unset multiplot"));
    for (const std::string& line : lines_of(commands)) {
        if (line.rfind("set yrange ", 0) == 0) ranges.push_back(line.substr(11));
        if (line == "set autoscale y") ranges.push_back("");
    }
    return ranges;
}

}  // namespace

TEST_CASE("Joints of one unit share a y range, a flat panel is drawn flat, levels and marks show",
          "[figures]") {
    const Robot robot = load_default_robot();
    const Samples s = make_samples(6);
    const std::string folder = test::make_temporary_folder("figures-scale");
    PlotOptions options;
    options.gnuplot = folder + "/no-such-gnuplot";  // the script is what is checked
    // Joint 6 tiny beside joint 1 (both N m); joint 2 alone in N.
    Eigen::MatrixXd phi = s.q;
    phi.col(5) *= 1e-4;
    const FigureFiles files =
        write_joint_plots(folder, "phi", "φ(t)", s.t, phi, make_joint_labels(robot, "φ"),
                          make_joint_units(robot, JointQuantity::Action), options);
    const std::vector<std::string> ranges = read_y_ranges(read_text(files.script));
    REQUIRE(ranges.size() == 6);
    // Revolute joints 1, 4, 5, 6 share the range of the largest of them (joint 6's values
    // reach 6·1e-4, joint 5's 5: all drawn on joint 5's scale).
    CHECK(ranges[0] == ranges[3]);
    CHECK(ranges[0] == ranges[5]);
    CHECK(ranges[1] != ranges[0]);  // joint 2 (N) on its own
    CHECK(ranges[1] == ranges[2]);  // with joint 3, the other prismatic one

    // A constant is drawn about its value, not zoomed into its last bits.
    LinePlot flat;
    flat.x = s.t;
    PlotPanel panel;
    panel.y_label = "I [kg]";
    panel.y_scale_group = "kg";
    panel.curves.push_back({"", std::vector<double>(s.t.size(), 29.8)});
    panel.curves.front().y[3] += 1e-13;
    panel.levels = {{30.0, "limit"}};
    panel.marks = {{0.5, "half"}};
    flat.panels = {panel};
    const FigureFiles flat_files = write_line_plot(folder, "flat", flat, options);
    const std::string script = read_text(flat_files.script);
    const std::vector<std::string> flat_range = read_y_ranges(script);
    REQUIRE(flat_range.size() == 1);
    // The level (30) widens the group: [29.8, 30] plus 5 % below and above.
    CHECK(flat_range[0] == "[29.79:30.01]");
    CHECK_THAT(script, Contains("first 30 nohead"));
    CHECK_THAT(script, Contains("'limit'"));
    CHECK_THAT(script, Contains("set arrow from first 0.5, graph 0 to first 0.5, graph 1"));
    CHECK_THAT(script, Contains("'half'"));
    panel.levels.clear();
    flat.panels = {panel};
    const std::vector<std::string> constant =
        read_y_ranges(read_text(write_line_plot(folder, "flat", flat, options).script));
    REQUIRE(constant.size() == 1);
    CHECK(constant[0] == "[26.82:32.78]");  // 29.8 ± 10 %
    panel.levels = {{std::nan(""), "bad"}};
    flat.panels = {panel};
    CHECK_THROWS_AS(write_line_plot(folder, "bad", flat, options), std::invalid_argument);
    CHECK(make_joint_units(robot, JointQuantity::Inertia)[0] == "kg m²");
    std::filesystem::remove_all(folder);
}
