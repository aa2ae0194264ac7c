// SPDX-License-Identifier: MIT
#include "figures/line_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/external_program.hpp"
#include "io/output_staging.hpp"
#include "math/input_error.hpp"

namespace robomech {

namespace {

// A group whose span is below this fraction of its magnitude is flat: a constant and its
// rounding, drawn as a constant.
constexpr double kFlatSpan = 1e-9;

// A gnuplot single-quoted string: no escapes inside, a quote written twice.
std::string quoted(const std::string& text) {
    std::string out = "'";
    for (const char c : text) {
        if (c == '\'') out += '\'';
        out += c;
    }
    return out + "'";
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

void check_plot(const LinePlot& plot) {
    if (plot.panels.empty()) throw std::invalid_argument("a line plot needs at least one panel");
    for (const PlotPanel& panel : plot.panels) {
        if (panel.curves.empty())
            throw std::invalid_argument("panel '" + panel.y_label + "' has no curve");
        for (const PlotLevel& level : panel.levels)
            if (!std::isfinite(level.y))
                throw std::invalid_argument("level '" + level.name + "' of panel '" +
                                            panel.y_label + "' is not a finite number");
        for (const PlotMark& mark : panel.marks)
            if (!std::isfinite(mark.x))
                throw std::invalid_argument("mark '" + mark.name + "' of panel '" + panel.y_label +
                                            "' is not a finite number");
        for (const PlotCurve& curve : panel.curves)
            if (curve.y.size() != plot.x.size())
                throw std::invalid_argument(
                    fmt::format("curve '{}' of panel '{}' has {} values for {} x samples",
                                curve.name, panel.y_label, curve.y.size(), plot.x.size()));
    }
}

std::string make_csv(const LinePlot& plot) {
    std::string text = csv_field(plot.x_label);
    for (const PlotPanel& panel : plot.panels)
        for (const PlotCurve& curve : panel.curves)
            text += "," + csv_field(curve.name.empty() ? panel.y_label
                                                       : panel.y_label + " " + curve.name);
    text += "\n";
    for (std::size_t k = 0; k < plot.x.size(); ++k) {
        text += fmt::format("{:.10g}", plot.x[k]);
        for (const PlotPanel& panel : plot.panels)
            for (const PlotCurve& curve : panel.curves) text += fmt::format(",{:.10g}", curve.y[k]);
        text += "\n";
    }
    return text;
}

// A panel with a named curve has a key, and headroom above its curves so the key hides none.
bool has_key(const PlotPanel& panel) {
    return panel.curves.size() > 1 ||
           (panel.curves.size() == 1 && !panel.curves.front().name.empty());
}

// A panel's y range: [lowest, highest] over its curves and levels.
struct YRange {
    double low = 0.0, high = 0.0;
};

YRange measure_panel(const PlotPanel& panel) {
    YRange range{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    const auto include = [&](double y) {
        if (!std::isfinite(y)) return;
        range.low = std::min(range.low, y);
        range.high = std::max(range.high, y);
    };
    for (const PlotCurve& curve : panel.curves)
        for (const double y : curve.y) include(y);
    for (const PlotLevel& level : panel.levels) include(level.y);
    return range;
}

// The y range each panel is drawn on: its group's, widened by 5 % (and by the key's headroom
// above it), or a flat group's ±10 %; none (gnuplot's autoscale) for an ungrouped panel.
std::vector<std::optional<YRange>> choose_y_ranges(const LinePlot& plot) {
    std::map<std::string, YRange> groups;
    for (const PlotPanel& panel : plot.panels) {
        if (panel.y_scale_group.empty()) continue;
        const YRange own = measure_panel(panel);
        if (!(own.low <= own.high)) continue;
        const auto [at, added] = groups.emplace(panel.y_scale_group, own);
        if (!added)
            at->second = {std::min(at->second.low, own.low), std::max(at->second.high, own.high)};
    }
    std::vector<std::optional<YRange>> ranges;
    for (const PlotPanel& panel : plot.panels) {
        const auto group = groups.find(panel.y_scale_group);
        if (panel.y_scale_group.empty() || group == groups.end()) {
            ranges.emplace_back();
            continue;
        }
        const YRange data = group->second;
        const double magnitude = std::max(std::abs(data.low), std::abs(data.high));
        const double span = data.high - data.low;
        if (span <= kFlatSpan * magnitude || span == 0.0) {
            const double middle = 0.5 * (data.low + data.high);
            const double half = middle == 0.0 ? 1.0 : 0.1 * std::abs(middle);
            ranges.push_back(YRange{middle - half, middle + half});
            continue;
        }
        const double headroom = has_key(panel) ? 0.35 : 0.05;
        ranges.push_back(YRange{data.low - 0.05 * span, data.high + headroom * span});
    }
    return ranges;
}

// The panel's levels and marks as gnuplot arrows and labels (the previous panel's cleared).
std::string make_levels_and_marks(const PlotPanel& panel) {
    std::string text = "unset arrow\nunset label\n";
    for (const PlotLevel& level : panel.levels)
        text += fmt::format(
            "set arrow from graph 0, first {0:.10g} to graph 1, first {0:.10g} nohead dt 3 "
            "lc rgb '#707070'\nset label {1} at graph 0.01, first {0:.10g} offset 0,0.6 "
            "noenhanced tc rgb '#505050'\n",
            level.y, quoted(level.name));
    for (const PlotMark& mark : panel.marks)
        text += fmt::format(
            "set arrow from first {0:.10g}, graph 0 to first {0:.10g}, graph 1 nohead dt 2 "
            "lc rgb '#a0a0a0'\nset label {1} at first {0:.10g}, graph 0.06 offset 0.4,0 "
            "noenhanced tc rgb '#505050'\n",
            mark.x, quoted(mark.name));
    return text;
}

// The plotting commands, the same for every terminal.
std::string make_plot_commands(const LinePlot& plot, const std::string& csv, int rows,
                               int columns) {
    const std::vector<std::optional<YRange>> y_ranges = choose_y_ranges(plot);
    std::size_t panel_index = 0;
    std::string text = fmt::format("set multiplot layout {},{} title {} noenhanced\n", rows,
                                   columns, quoted(plot.title));
    int column = 2;  // gnuplot counts CSV columns from 1; x is the first
    for (const PlotPanel& panel : plot.panels) {
        text += fmt::format(
            "set title {} noenhanced\nset xlabel {} noenhanced\n"
            "set ylabel {} noenhanced\n",
            quoted(panel.title), quoted(plot.x_label), quoted(panel.y_label));
        text += has_key(panel)
                    ? "set key top right opaque noenhanced\nset offsets 0, 0, graph 0.35, 0\n"
                    : "unset key\nset offsets 0, 0, 0, 0\n";
        const std::optional<YRange>& y_range = y_ranges[panel_index++];
        text += y_range ? fmt::format("set offsets 0, 0, 0, 0\nset yrange [{:.10g}:{:.10g}]\n",
                                      y_range->low, y_range->high)
                        : std::string("set autoscale y\n");
        text += make_levels_and_marks(panel);
        text += "plot ";
        for (std::size_t c = 0; c < panel.curves.size(); ++c, ++column)
            text +=
                fmt::format("{}{} using 1:{} with lines linestyle {} title {}", c == 0 ? "" : ", ",
                            quoted(csv), column, c + 1, quoted(panel.curves[c].name));
        text += "\n";
    }
    return text + "unset multiplot\nset output\n";
}

std::string make_script(const LinePlot& plot, const std::string& csv, const std::string& png,
                        const std::string& svg, const PlotOptions& options) {
    const int n = static_cast<int>(plot.panels.size());
    const int columns = plot.columns > 0 ? plot.columns : (n <= 3 ? 1 : 2);
    const int rows = (n + columns - 1) / columns;
    const int width = options.width_px, height = rows * options.row_height_px;
    std::string text =
        "# Written by robomech (src/figures/line_plot.cpp). Run: gnuplot THIS_FILE\n"
        "set encoding utf8\nset datafile separator ','\n"
        "set grid lc rgb '#d0d0d0'\nset border lc rgb '#404040'\n"
        "set style line 1 lc rgb '#0060ad' lw 2\nset style line 2 lc rgb '#dd181f' lw 2 dt 2\n"
        "set style line 3 lc rgb '#2ca02c' lw 2 dt 3\nset style line 4 lc rgb '#9467bd' lw 2\n";
    const std::string commands = make_plot_commands(plot, csv, rows, columns);
    if (!png.empty())
        text += fmt::format(
            "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {{\n"
            "    set terminal pngcairo size {0},{1} font 'sans,10' noenhanced\n"
            "}} else {{\n"
            "    set terminal png size {0},{1} noenhanced\n"
            "}}\n"
            "set output {2}\n{3}",
            width, height, quoted(png), commands);
    if (!svg.empty())
        text += fmt::format(
            "set terminal svg size {},{} font 'sans,10' noenhanced\n"
            "set output {}\n{}",
            width, height, quoted(svg), commands);
    return text;
}

}  // namespace

std::vector<std::string> FigureFiles::written() const {
    std::vector<std::string> out;
    for (const std::string* path : {&csv, &script, &png, &svg})
        if (!path->empty()) out.push_back(*path);
    return out;
}

FigureFiles write_line_plot(const std::string& folder, const std::string& stem,
                            const LinePlot& plot, const PlotOptions& options) {
    check_plot(plot);
    const std::string base = (std::filesystem::path(folder) / stem).string();
    FigureFiles files;
    files.csv = base + ".csv";
    write_file_atomically(files.csv, make_csv(plot), "figure data");
    const std::string png = options.png ? base + ".png" : "";
    const std::string svg = options.svg ? base + ".svg" : "";
    // The script kept for the student draws both images straight into the final names; the
    // run below draws the requested ones into temporary names, renamed once gnuplot succeeded.
    files.script = base + ".gp";
    write_file_atomically(files.script,
                          make_script(plot, files.csv, base + ".png", base + ".svg", options),
                          "figure script");
    if (png.empty() && svg.empty()) return files;

    const std::string gnuplot = find_program(options.gnuplot);
    if (gnuplot.empty()) {
        files.message = "gnuplot ('" + options.gnuplot +
                        "') not found, so no plot was drawn; install gnuplot (Debian: "
                        "gnuplot-nox) and run 'gnuplot " +
                        files.script + "'. The data is in " + files.csv;
        std::cerr << "warning: " << files.message << '\n';
        return files;
    }
    // Temporary names unique to this process, so that runs drawing into the same folder at the
    // same time never draw into, or rename, each other's files. In a staged output set gnuplot
    // reads the staged CSV and draws beside it; the kept script names the final files.
    const std::string drawn_in = staged_path(folder);
    const std::string run_script_path = make_temporary_path(drawn_in);
    const std::string png_drawn = png.empty() ? "" : make_temporary_path(drawn_in);
    const std::string svg_drawn = svg.empty() ? "" : make_temporary_path(drawn_in);
    write_file_atomically(run_script_path,
                          make_script(plot, staged_path(files.csv), png_drawn, svg_drawn, options),
                          "figure script");
    const ProgramRun run = run_external_program(gnuplot, {run_script_path});
    std::remove(run_script_path.c_str());
    bool complete = run.exit_code == 0;
    for (const auto& [target, drawn] : {std::pair{png, png_drawn}, std::pair{svg, svg_drawn}}) {
        if (target.empty()) continue;
        std::error_code ec;
        if (complete && std::filesystem::file_size(drawn, ec) > 0 && !ec &&
            std::rename(drawn.c_str(), staged_path(target).c_str()) == 0)
            continue;
        complete = false;
        std::remove(drawn.c_str());
    }
    if (!complete) {
        files.message = fmt::format("gnuplot failed on {} (exit code {}): {}", files.script,
                                    run.exit_code, run.output);
        std::cerr << "warning: " << files.message << '\n';
        return files;
    }
    files.png = png;
    files.svg = svg;
    files.plotted = true;
    return files;
}

FigureFiles write_joint_comparison_plots(
    const std::string& folder, const std::string& stem, const std::string& title,
    const std::vector<double>& t, const std::vector<std::pair<std::string, Eigen::MatrixXd>>& sets,
    const std::vector<std::string>& labels, const std::vector<std::string>& units,
    const PlotOptions& options) {
    if (sets.empty()) throw std::invalid_argument("no data to plot");
    const Eigen::Index n = sets.front().second.cols();
    if (static_cast<Eigen::Index>(labels.size()) != n ||
        static_cast<Eigen::Index>(units.size()) != n)
        throw std::invalid_argument(
            fmt::format("{} joints but {} labels and {} units", n, labels.size(), units.size()));
    LinePlot plot;
    plot.title = title;
    plot.x = t;
    for (Eigen::Index j = 0; j < n; ++j) {
        PlotPanel panel;
        panel.title = "joint " + std::to_string(j + 1);
        panel.y_label = labels[j] + " [" + units[j] + "]";
        panel.y_scale_group = units[j];
        for (const auto& [name, values] : sets) {
            if (values.cols() != n || values.rows() != static_cast<Eigen::Index>(t.size()))
                throw std::invalid_argument(
                    fmt::format("set '{}' is {} x {}, expected {} samples x {} joints", name,
                                values.rows(), values.cols(), t.size(), n));
            PlotCurve curve;
            curve.name = name;
            curve.y.assign(values.col(j).data(), values.col(j).data() + values.rows());
            panel.curves.push_back(curve);
        }
        plot.panels.push_back(panel);
    }
    return write_line_plot(folder, stem, plot, options);
}

FigureFiles write_joint_plots(const std::string& folder, const std::string& stem,
                              const std::string& title, const std::vector<double>& t,
                              const Eigen::MatrixXd& series, const std::vector<std::string>& labels,
                              const std::vector<std::string>& units, const PlotOptions& options) {
    return write_joint_comparison_plots(folder, stem, title, t, {{"", series}}, labels, units,
                                        options);
}

std::vector<std::string> make_joint_labels(const Robot& robot, const std::string& prefix) {
    std::vector<std::string> out;
    for (int i = 1; i <= robot.dof(); ++i) out.push_back(prefix + std::to_string(i));
    return out;
}

std::vector<std::string> make_joint_units(const Robot& robot, JointQuantity quantity) {
    std::vector<std::string> out;
    for (const Joint& joint : robot.joints) {
        const bool revolute = joint.dh.type == JointType::Revolute;
        switch (quantity) {
            case JointQuantity::Position:
                out.push_back(revolute ? "rad" : "m");
                break;
            case JointQuantity::Velocity:
                out.push_back(revolute ? "rad/s" : "m/s");
                break;
            case JointQuantity::Acceleration:
                out.push_back(revolute ? "rad/s²" : "m/s²");
                break;
            case JointQuantity::Action:
                out.push_back(revolute ? "N m" : "N");
                break;
            case JointQuantity::Inertia:
                out.push_back(revolute ? "kg m²" : "kg");
                break;
        }
    }
    return out;
}

}  // namespace robomech
