// SPDX-License-Identifier: MIT
// Figures: line plots of a lesson's data, as the course draws them — one panel per joint where
// the course plots per joint. The data is always written as CSV (one column per curve, the
// header naming each with its unit), then drawn by gnuplot into PNG (pngcairo, or png where
// pngcairo is missing) and SVG, from a script kept next to them so a student can restyle it.
// No gnuplot: a clear message on stderr, and the CSV and the script are still written. No maths
// here: the lesson computes, this module draws. Tested in tests/figures/line_plot_test.cpp.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "model/robot.hpp"

namespace robomech {

struct PlotCurve {
    std::string name;       // in the key ("planned"); empty: no key entry
    std::vector<double> y;  // one value per x sample
};

// A horizontal line across a panel, named at its left end: a limit such as v_max.
struct PlotLevel {
    double y = 0.0;
    std::string name;
};

// A vertical line through a panel at x, named at its top: an instant such as "end of ramp".
struct PlotMark {
    double x = 0.0;
    std::string name;
};

struct PlotPanel {
    std::string title;    // above the panel ("joint 1"), may be empty
    std::string y_label;  // with its unit: "q1 [rad]"
    std::vector<PlotCurve> curves;
    std::vector<PlotLevel> levels;
    std::vector<PlotMark> marks;
    // Panels of one non-empty group share one y range (joints of one unit: a 0.005 N m action
    // looks as small beside a 19 N m one as it is); an empty group scales to its own curves. A
    // flat group (a constant) is drawn about its value on a range of ±10 % (±1 about 0), never
    // zoomed into its rounding.
    std::string y_scale_group;
};

struct LinePlot {
    std::string title;  // above all panels
    std::string x_label = "t [s]";
    std::vector<double> x;  // the samples, shared by every curve
    std::vector<PlotPanel> panels;
    int columns = 0;  // panels per row; 0: 1 up to 3 panels, else 2
};

struct PlotOptions {
    std::string gnuplot = "gnuplot";  // a name looked up in PATH, or a path
    int width_px = 1200;              // of the PNG (SVG alike)
    int row_height_px = 300;          // per row of panels
    bool png = true;
    bool svg = true;
};

// What was written: absolute or as-given paths, empty where nothing was written.
struct FigureFiles {
    std::string csv, script, png, svg;
    bool plotted = false;  // gnuplot ran and wrote every requested image
    std::string message;   // why not, when plotted is false

    std::vector<std::string> written() const;  // the non-empty paths above
};

// Writes FOLDER/STEM.csv and FOLDER/STEM.gp (which draws STEM.png and STEM.svg when run), and
// runs gnuplot for the images the options ask for (each written atomically). Throws
// std::invalid_argument when a curve's length differs from x's, or there is no panel; InputError
// when the folder cannot be written.
FigureFiles write_line_plot(const std::string& folder, const std::string& stem,
                            const LinePlot& plot, const PlotOptions& options = {});

// One panel per joint: column j of `series` against t (series.rows() == t.size()), labelled
// "labels[j] [units[j]]", the figure titled `title`; joints of one unit share one y range.
FigureFiles write_joint_plots(const std::string& folder, const std::string& stem,
                              const std::string& title, const std::vector<double>& t,
                              const Eigen::MatrixXd& series, const std::vector<std::string>& labels,
                              const std::vector<std::string>& units,
                              const PlotOptions& options = {});

// One panel per joint with one curve per named set (e.g. {"planned", Q}, {"integrated", Q_fd}),
// every set samples x rows by n joints.
FigureFiles write_joint_comparison_plots(
    const std::string& folder, const std::string& stem, const std::string& title,
    const std::vector<double>& t, const std::vector<std::pair<std::string, Eigen::MatrixXd>>& sets,
    const std::vector<std::string>& labels, const std::vector<std::string>& units,
    const PlotOptions& options = {});

// The quantity a joint plot shows, for its units.
enum class JointQuantity { Position, Velocity, Acceleration, Action, Inertia };

// "q1".."qn" with the given prefix ("q", "tau").
std::vector<std::string> make_joint_labels(const Robot& robot, const std::string& prefix);
// Per joint, SI: rad | m, rad/s | m/s, rad/s² | m/s², N m | N, kg m² | kg.
std::vector<std::string> make_joint_units(const Robot& robot, JointQuantity quantity);

}  // namespace robomech
