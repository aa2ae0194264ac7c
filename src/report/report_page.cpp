// SPDX-License-Identifier: MIT
// The report's one HTML page (report/report_page).
#include "report/report_page.hpp"

#include <fmt/format.h>

#include <sstream>

#include "report/html.hpp"
#include "report/lesson_sections.hpp"
#include "report/report_math.hpp"

namespace robomech {
namespace {

using nlohmann::json;

// Inlined, so the page needs no second file and no network.
const char* const kStyle = R"css(
.forms { overflow-x: auto; }
.form { margin: 0.4em 0; }
:root { --ink: #1d2430; --muted: #5b6676; --line: #d5dae2; --pass: #17733a; --fail: #b3261e;
        --pass-bg: #e6f4ea; --fail-bg: #fce8e6; --accent: #1f4e8c; --code-bg: #f5f7fa; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.5 "DejaVu Sans", "Liberation Sans", Arial, sans-serif; color: var(--ink);
       background: #fff; }
header.page { background: var(--accent); color: #fff; padding: 18px 32px; }
header.page h1 { margin: 0 0 4px; font-size: 24px; }
header.page p { margin: 0; opacity: 0.9; }
main { max-width: 1180px; margin: 0 auto; padding: 8px 32px 48px; }
nav.toc { margin: 16px 0; padding: 10px 16px; background: var(--code-bg); border: 1px solid var(--line);
          border-radius: 6px; }
nav.toc ol { margin: 4px 0; padding-left: 22px; columns: 2; }
nav.toc a { color: var(--accent); text-decoration: none; }
h2 { margin: 36px 0 8px; padding-bottom: 4px; border-bottom: 2px solid var(--accent); font-size: 21px; }
h3 { margin: 20px 0 6px; font-size: 16px; color: var(--accent); }
.status { display: inline-block; padding: 1px 10px; border-radius: 10px; font-size: 13px; font-weight: bold;
          vertical-align: middle; margin-left: 8px; }
.status.pass, td.pass { color: var(--pass); background: var(--pass-bg); }
.status.fail, td.fail { color: var(--fail); background: var(--fail-bg); }
.banner { margin: 12px 0; padding: 12px 16px; border-radius: 6px; font-size: 17px; font-weight: bold; }
.banner.pass { background: var(--pass-bg); color: var(--pass); border: 1px solid #b7dfc3; }
.banner.fail { background: var(--fail-bg); color: var(--fail); border: 1px solid #f3b9b3; }
table { border-collapse: collapse; margin: 8px 0 14px; font-size: 13.5px; }
th, td { border: 1px solid var(--line); padding: 3px 8px; text-align: left; vertical-align: top; }
thead th { background: #eef1f6; }
table.numbers td { font-variant-numeric: tabular-nums; white-space: nowrap; }
table.checks td.num { font-variant-numeric: tabular-nums; text-align: right; white-space: nowrap;
                      font-family: "DejaVu Sans Mono", monospace; font-size: 12.5px; }
td.lesson-cell { font-weight: bold; }
.formulas { margin: 10px 0; padding: 10px 16px; background: var(--code-bg); border-left: 4px solid var(--accent);
            font-family: "DejaVu Serif", Georgia, serif; font-size: 15px; }
.formulas div { margin: 2px 0; }
.matrices { display: flex; flex-wrap: wrap; gap: 10px 28px; align-items: center; }
.matrix { display: inline-flex; align-items: center; gap: 8px; margin: 6px 0; }
.matrix-name { font-family: "DejaVu Serif", Georgia, serif; white-space: nowrap; }
table.grid { margin: 0; border-left: 2px solid var(--ink); border-right: 2px solid var(--ink);
             font-family: "DejaVu Sans Mono", monospace; font-size: 12.5px; }
table.grid td { border: none; padding: 1px 7px; text-align: right; }
dl.facts { display: grid; grid-template-columns: max-content auto; gap: 2px 16px; margin: 8px 0; }
dl.facts dt { color: var(--muted); }
dl.facts dd { margin: 0; font-variant-numeric: tabular-nums; }
.note { padding: 8px 12px; background: #fff7e0; border: 1px solid #f0d68a; border-radius: 4px; }
.bad { color: var(--fail); font-weight: bold; }
figure { margin: 12px 0; }
figure img, figure video { max-width: 100%; border: 1px solid var(--line); border-radius: 4px; background: #fff; }
figcaption { color: var(--muted); font-size: 13px; }
.figures { display: grid; grid-template-columns: repeat(auto-fit, minmax(480px, 1fr)); gap: 8px 20px; }
details { margin: 8px 0; }
summary { cursor: pointer; color: var(--accent); }
pre { background: var(--code-bg); border: 1px solid var(--line); padding: 10px; overflow-x: auto;
      font-size: 12px; line-height: 1.35; }
footer { margin-top: 40px; color: var(--muted); font-size: 12.5px; }
@media print { nav.toc, details { display: none; } h2 { break-before: page; } }
)css";

std::string section_id(const std::string& lesson_name) { return lesson_name; }

const json* cross_checks_of(const LessonRun& run) {
    if (!run.json || !run.json->is_object()) return nullptr;
    const auto it = run.json->find("cross_checks");
    return it != run.json->end() && it->is_array() ? &*it : nullptr;
}

std::string status_badge(bool passed, const std::string& pass_text, const std::string& fail_text) {
    return fmt::format("<span class=\"status {}\">{}</span>", passed ? "pass" : "fail",
                       html::escape(passed ? pass_text : fail_text));
}

// Why a lesson did not pass, for the summary and its section.
std::string failure_text(const LessonRun& run) {
    std::string text;
    switch (run.exit_code) {
        case 0:
            text = "exited with 0 but a cross-check is marked failed";
            break;
        case 1:
            text = "a cross-check failed (exit code 1)";
            break;
        case 2:
            text = "the lesson refused its input (exit code 2)";
            break;
        default:
            text = fmt::format("the lesson stopped with exit code {}", run.exit_code);
    }
    if (!run.json) text += "; it wrote no results";
    return text;
}

// The last non-empty line of what a lesson printed on standard error: its one-line message.
std::string error_message(const LessonRun& run) {
    std::istringstream lines(run.error_output);
    std::string line, last;
    while (std::getline(lines, line))
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    return last;
}

struct Totals {
    int checks = 0;
    int failed_checks = 0;
    int failed_lessons = 0;
    int against_adjusted_twin = 0;  // rows compared with a twin made physical, counted apart
};

bool is_against_adjusted_twin(const json& row) {
    const auto it = row.find("against_adjusted_twin");
    return it != row.end() && it->is_boolean() && it->get<bool>();
}

Totals count(const ReportContent& content) {
    Totals totals;
    for (const ReportLesson& lesson : content.lessons) {
        if (!lesson_passed(lesson.run)) ++totals.failed_lessons;
        if (const json* checks = cross_checks_of(lesson.run)) {
            for (const json& row : *checks) {
                ++totals.checks;
                if (is_against_adjusted_twin(row)) ++totals.against_adjusted_twin;
                const auto passed = row.find("passed");
                if (passed == row.end() || !passed->is_boolean() || !passed->get<bool>())
                    ++totals.failed_checks;
            }
        }
    }
    return totals;
}

std::string number_cell(const json& row, const char* key) {
    const auto it = row.find(key);
    if (it == row.end() || !it->is_number()) return "<td class=\"num\">—</td>";
    return "<td class=\"num\">" + html::scientific(it->get<double>()) + "</td>";
}

std::string verification_summary(const ReportContent& content, const Totals& totals) {
    std::string out = "<section id=\"verification\">\n<h2>Verification summary</h2>\n";
    const bool green = totals.failed_checks == 0 && totals.failed_lessons == 0;
    std::string failed_names;
    for (const ReportLesson& lesson : content.lessons)
        if (!lesson_passed(lesson.run))
            failed_names += (failed_names.empty() ? "" : ", ") + lesson.run.program.name;
    std::string verdict;
    const std::string lessons = format_lesson_count(static_cast<int>(content.lessons.size()));
    if (green) {
        verdict = fmt::format("All {} cross-checks pass in {} on robot '{}'.", totals.checks,
                              lessons, content.robot.name);
    } else if (totals.failed_checks == 0) {
        verdict = fmt::format(
            "{} of {} did not pass ({}); the {} cross-checks of the others all "
            "pass.",
            totals.failed_lessons, lessons, failed_names, totals.checks);
    } else {
        verdict = fmt::format("{} of {} cross-checks FAIL; {} of {} did not pass ({}).",
                              totals.failed_checks, totals.checks, totals.failed_lessons, lessons,
                              failed_names);
    }
    if (totals.against_adjusted_twin > 0)
        verdict += fmt::format(
            " {} of the {} compare a Simbody twin made physical (marked †): the robot file keeps "
            "a published model's mass properties that no rigid body has; both sides of those "
            "rows use the twin's nearest physical links, as each lesson says under its table.",
            totals.against_adjusted_twin, totals.checks);
    out += fmt::format("<div class=\"banner {}\">{}</div>\n", green ? "pass" : "fail",
                       html::escape(verdict));
    out += html::paragraph(
        "Every quantity each lesson computes by the matrix method is compared with an independent "
        "reference — the Simbody twin of the robot, an identity, or finite differences. The "
        "difference is the largest absolute (or, where marked, relative) difference measured; a "
        "row passes when it is within its tolerance (the published tolerances of the README).");
    out +=
        "<table class=\"checks\">\n<thead><tr><th>lesson</th><th>quantity</th>"
        "<th>compared with</th><th>max |difference|</th><th>tolerance</th><th>result</th>"
        "</tr></thead>\n<tbody>\n";
    for (const ReportLesson& lesson : content.lessons) {
        const LessonRun& run = lesson.run;
        const json* checks = cross_checks_of(run);
        const std::size_t rows = checks ? checks->size() : 0;
        const bool ran_cleanly = run.exit_code == 0 || run.exit_code == 1;
        const std::size_t span = rows + (ran_cleanly && rows > 0 ? 0 : 1);
        const std::string lesson_cell =
            fmt::format("<td class=\"lesson-cell\" rowspan=\"{}\"><a href=\"#{}\">{}</a></td>",
                        span, section_id(run.program.name), html::escape(run.program.name));
        bool first = true;
        if (checks) {
            for (const json& row : *checks) {
                const auto passed = row.find("passed");
                const bool ok = passed != row.end() && passed->is_boolean() && passed->get<bool>();
                const auto text = [&](const char* key) {
                    const auto it = row.find(key);
                    return it != row.end() && it->is_string() ? html::escape(it->get<std::string>())
                                                              : std::string("—");
                };
                out += "<tr>" + (first ? lesson_cell : "") + "<td>" + text("quantity") +
                       "</td><td>" + text("reference") + "</td>" + number_cell(row, "difference") +
                       number_cell(row, "tolerance") +
                       fmt::format("<td class=\"{}\">{}{}</td></tr>\n", ok ? "pass" : "fail",
                                   ok ? "pass" : "FAIL", is_against_adjusted_twin(row) ? " †" : "");
                first = false;
            }
        }
        if (!(ran_cleanly && rows > 0)) {
            const std::string message = error_message(run);
            out += "<tr>" + (first ? lesson_cell : "") + "<td colspan=\"4\">" +
                   html::escape(failure_text(run) + (message.empty() ? "" : ": " + message)) +
                   "</td><td class=\"fail\">FAIL</td></tr>\n";
        }
    }
    out += "</tbody>\n</table>\n</section>\n";
    return out;
}

std::string figure_html(const LessonFigure& figure) {
    if (figure.formats.empty()) return "";
    const MediaFormat& shown = figure.formats[0];
    const std::string caption = caption_from_stem(figure.stem);
    std::string out = "<figure>";
    if (figure.is_video()) {
        out += fmt::format(
            "<video src=\"{}\" controls autoplay loop muted playsinline "
            "preload=\"auto\" aria-label=\"{}\"></video>",
            html::escape(shown.report_path), html::escape(caption));
    } else {
        // Clicking a picture opens it at full size.
        out += fmt::format("<a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\" loading=\"eager\"></a>",
                           html::escape(shown.report_path), html::escape(caption));
    }
    out += "<figcaption>" + html::escape(caption);
    for (std::size_t k = 1; k < figure.formats.size(); ++k)
        out += fmt::format(" · <a href=\"{}\">{}</a>", html::escape(figure.formats[k].report_path),
                           html::escape(figure.formats[k].extension));
    out += "</figcaption></figure>\n";
    return out;
}

std::string lesson_section(const ReportContent& content, const ReportLesson& lesson) {
    const LessonRun& run = lesson.run;
    const bool passed = lesson_passed(run);
    std::string out =
        fmt::format("<section id=\"{}\">\n<h2>{}{}</h2>\n", section_id(run.program.name),
                    html::escape(lesson_title(lesson.narration, run.program.name)),
                    status_badge(passed, "all cross-checks pass", "did not pass"));
    if (!passed) {
        const std::string message = error_message(run);
        out += "<p class=\"note\">" +
               html::escape(run.program.name + ": " + failure_text(run) +
                            (message.empty() ? "." : ": " + message)) +
               "</p>\n";
    }
    if (!lesson.data_files.empty()) {
        out += "<p class=\"files\">Files:";
        for (const std::string& file : lesson.data_files)
            out += fmt::format(" <a href=\"{}\">{}</a>", html::escape(file),
                               html::escape(file.substr(file.find_last_of('/') + 1)));
        out += "</p>\n";
    }
    if (run.json) {
        const SectionContext context{content.robot, content.course_robot, content.paul_mismatch};
        out += make_lesson_body(context, run.program.name, *run.json);
        out += make_symbolic_forms_html(*run.json);
    }
    if (!lesson.figures.empty()) {
        out += "<h3>Figures</h3>\n<div class=\"figures\">\n";
        for (const LessonFigure& figure : lesson.figures) out += figure_html(figure);
        out += "</div>\n";
    } else if (!content.figures_enabled) {
        out += html::paragraph("(Figures were not drawn: the report was made with --no-figures.)");
    }
    if (!lesson.narration.empty()) {
        out += "<details><summary>The lesson's full narration (" +
               html::escape(run.program.name + ".txt") + ")</summary><pre>" +
               html::escape(lesson.narration) + "</pre></details>\n";
    }
    if (!run.error_output.empty() && !passed)
        out += "<details open><summary>Standard error</summary><pre>" +
               html::escape(run.error_output) + "</pre></details>\n";
    return out + "</section>\n";
}

}  // namespace

std::string format_lesson_count(int lessons) {
    return std::to_string(lessons) + (lessons == 1 ? " lesson" : " lessons");
}

bool lesson_passed(const LessonRun& run) {
    if (run.exit_code != 0 || !run.json || !run.json->is_object()) return false;
    const auto all = run.json->find("all_passed");
    return all == run.json->end() || (all->is_boolean() && all->get<bool>());
}

std::string lesson_title(const std::string& narration, const std::string& fallback) {
    std::istringstream lines(narration);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.empty() || line.find_first_not_of('=') == std::string::npos) continue;
        return line;
    }
    return fallback;
}

std::string make_report_html(const ReportContent& content) {
    const Totals totals = count(content);
    std::string out;
    out +=
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<link rel=\"icon\" href=\"data:,\">\n";
    out += "<title>" + html::escape("robomech report — " + content.robot.name) + "</title>\n";
    out += katex_head_html();
    out += std::string("<style>") + kStyle + "</style>\n</head>\n<body>\n";
    out += "<header class=\"page\"><h1>" +
           html::escape("robomech: the mechanics of robot manipulators, step by step") +
           "</h1><p>" +
           html::escape(fmt::format(
               "Course report for robot '{}' ({} joints, {} DH) from {}. "
               "Generated {}.",
               content.robot.name, content.robot.dof(),
               content.robot.convention == DhConvention::Standard ? "standard" : "modified",
               content.robot.source, content.generated_at)) +
           "</p></header>\n<main>\n";
    out +=
        "<nav class=\"toc\"><strong>Contents</strong><ol><li><a href=\"#verification\">"
        "Verification summary</a></li>";
    for (const ReportLesson& lesson : content.lessons)
        out += fmt::format("<li><a href=\"#{}\">{}</a></li>", section_id(lesson.run.program.name),
                           html::escape(lesson_title(lesson.narration, lesson.run.program.name)));
    out += "</ol></nav>\n";
    out += verification_summary(content, totals);
    if (!content.course_robot)
        out += "<p class=\"note\">" +
               html::escape(
                   "This is not the course robot: the worked example's numbers and the "
                   "course notes' printed formulas do not apply, and the lessons that "
                   "need a goal are given one reached from the robot's default "
                   "configuration (see each lesson's narration).") +
               "</p>\n";
    for (const ReportLesson& lesson : content.lessons) out += lesson_section(content, lesson);
    out += "<footer><p>Made by <code>" + html::escape(content.command_line) +
           "</code>. SI units in the JSON files; the tables show revolute joints in degrees and "
           "prismatic ones in metres, as the course does.</p></footer>\n";
    out += "</main>\n" + katex_render_script() + "</body>\n</html>\n";
    return out;
}

}  // namespace robomech
