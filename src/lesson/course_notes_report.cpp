// SPDX-License-Identifier: MIT
#include "lesson/course_notes_report.hpp"

#include <fmt/format.h>

#include <iostream>

#include "lesson/json_values.hpp"
#include "lesson/narration.hpp"
#include "lesson/symbolic_forms.hpp"

namespace robomech {
namespace {

// Whether the two readings differ: symbolically where the formula has symbolic readings (a
// coincidence of numbers at this state cannot hide a slip then), else in value here.
bool readings_differ(const EvaluatedFormula& f) {
    if (f.judged_symbolically) return !f.symbolic_difference.empty();
    return f.evaluated && !f.agrees;
}

// A formula marked right whose readings disagree is a transcription error; it is reported too.
bool slip_shows(const EvaluatedFormula& f) {
    if (f.slip.empty()) return readings_differ(f);
    return f.judged_symbolically ? readings_differ(f) : !f.evaluated || !f.agrees;
}

std::string verdict(const EvaluatedFormula& f) {
    if (f.judged_symbolically) {
        if (f.symbolic_difference.empty()) return "identical";
        return f.evaluated && f.agrees ? "differs (not in value here)" : "differs";
    }
    if (f.evaluated) return f.agrees ? "agrees" : fmt::format("off by {:.4g}", f.difference);
    return f.slip.empty() ? "right" : "wording";
}

nlohmann::json value_json(const EvaluatedFormula& f, const Eigen::MatrixXd& value) {
    if (!f.evaluated) return nullptr;
    if (value.size() == 1) return value(0, 0);
    return to_json_rows(value);
}

// "  symbolically, printed - correct: ..." for a scalar; for a matrix the label once and one
// line per differing entry ("    (1,2): ..."), each wrapped at 96 columns.
std::string describe_symbolic_difference(const EvaluatedFormula& f) {
    const std::string label = "  symbolically" +
                              (f.symbolic_scope.empty() ? "" : " (" + f.symbolic_scope + ")") +
                              ", printed - correct:";
    const bool scalar =
        f.symbolic_difference.size() == 1 && f.symbolic_difference.front().rfind("(", 0) != 0;
    if (scalar)
        return label + " " +
               wrap_expression(f.symbolic_difference.front(), 96 - label.size() - 1, 96, 6);
    std::string text = label;
    const std::string indent = "    ";
    for (const std::string& entry : f.symbolic_difference)
        text += "\n" + indent + wrap_expression(entry, 96 - indent.size(), 96, 8);
    return text;
}

}  // namespace

// One labelled line of a slip: "    printed  <text>", wrapped under the text.
std::string slip_field(const std::string& label, const std::string& text) {
    return "\n" + wrap_text(fmt::format("    {:<8} ", label), text, 13);
}

std::string make_slip_line(const CourseNotesLayout& layout, const EvaluatedFormula& f) {
    if (!slip_shows(f)) return "";
    const std::string head = fmt::format("Course notes, Part {}, {}: ", layout.part, f.name);
    if (f.slip.empty() && f.judged_symbolically)
        return wrap_text(head, "marked right, but its two readings differ (a transcription error).",
                         4);
    if (f.slip.empty())
        return wrap_text(head,
                         fmt::format("marked right, but its two readings differ here by {:.4g} "
                                     "(a transcription error).",
                                     f.difference),
                         4);
    switch (layout.detail) {
        case SlipLineDetail::LargestEntry:
            return wrap_text(head, f.slip + ".", 4) +
                   slip_field("off by", fmt::format("{:.4f} in the largest entry; the correct {} "
                                                    "is printed above",
                                                    f.difference, f.name));
        case SlipLineDetail::BothValues:
            if (f.evaluated && f.printed_value.size() == 1)
                return wrap_text(head,
                                 fmt::format("printed {} gives {:.6f}{}", f.printed,
                                             f.printed_value(0, 0), f.unit),
                                 4) +
                       slip_field("right", fmt::format("{} gives {:.6f}{}", f.correct,
                                                       f.correct_value(0, 0), f.unit)) +
                       slip_field("at", f.where) + slip_field("why", f.slip + ".");
            return wrap_text(head, f.slip + ".", 4);
        case SlipLineDetail::JointsAndToolMiss:
            return wrap_text(head, "the printed formulas give " + f.where, 4) +
                   slip_field("misses", fmt::format("the goal by {:.3f} in M0t's largest entry",
                                                    f.difference)) +
                   slip_field("why", f.slip + ".");
        case SlipLineDetail::SlipOnly:
            break;
    }
    return wrap_text(head, f.slip + ".", 4);
}

nlohmann::json print_course_notes(const CourseNotesLayout& layout,
                                  const std::vector<EvaluatedFormula>& formulas) {
    nlohmann::json notes_json = nlohmann::json::array();
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> slips;
    std::string right_ones;
    for (const EvaluatedFormula& f : formulas) {
        rows.push_back({f.name, f.printed, verdict(f)});
        std::string line = make_slip_line(layout, f);
        if (!line.empty() && !f.symbolic_difference.empty())
            line += "\n" + describe_symbolic_difference(f);
        if (!line.empty()) slips.push_back(line);
        if (f.slip.empty()) right_ones += (right_ones.empty() ? "" : "; ") + f.name;
        notes_json.push_back(
            {{"name", f.name},
             {"printed", f.printed},
             {"correct", f.correct},
             {"slip", f.slip},
             {"difference", f.difference},
             {"printed_value", value_json(f, f.printed_value)},
             {"correct_value", value_json(f, f.correct_value)},
             {"symbolic_difference",
              f.judged_symbolically ? nlohmann::json(f.symbolic_difference) : nullptr}});
    }
    if (layout.overview_table) {
        print_table({"quantity", "as printed", "here"}, rows);
        std::cout << '\n';
    }
    for (const std::string& text : slips) std::cout << text << '\n';
    if (slips.empty() && !layout.when_none_shows.empty())
        std::cout << layout.when_none_shows << '\n';
    if (!layout.right_ones_intro.empty())
        print_paragraph(layout.right_ones_intro + ": " + right_ones + ".");
    return notes_json;
}

}  // namespace robomech
