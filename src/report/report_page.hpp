// SPDX-License-Identifier: MIT
// The report page, output/report/index.html: a verification summary at the top (every
// cross-check of every lesson: quantity, reference, measured difference, tolerance, pass), then
// one section per lesson with its formulas and tables (report/lesson_sections), its figures and
// animation (report/report_media), and its whole narration. One file, its styles inlined and
// its pictures beside it, so it opens offline. The exact shape is in docs/report.md.
#pragma once

#include <string>
#include <vector>

#include "model/robot.hpp"
#include "report/lesson_runner.hpp"
#include "report/report_media.hpp"

namespace robomech {

struct ReportLesson {
    LessonRun run;
    std::vector<LessonFigure> figures;
    std::string narration;                // the lesson's standard output
    std::vector<std::string> data_files;  // its JSON and narration, relative to the report
};

struct ReportContent {
    const Robot& robot;
    bool course_robot = true;
    std::string paul_mismatch;  // why Paul's closed form does not apply; empty when it does
    std::string command_line;   // how the report was made, shown at the bottom
    std::string generated_at;   // UTC time, shown in the header
    bool figures_enabled = true;
    std::vector<ReportLesson> lessons;
};

// Every cross-check of a lesson run passed, and the lesson exited with 0.
bool lesson_passed(const LessonRun& run);

// "1 lesson", "7 lessons": the count the page's verdict and the program's last line print.
std::string format_lesson_count(int lessons);

// The chapter title a lesson printed first ("Lesson 2 — Inverse kinematics ..."), or its name.
std::string lesson_title(const std::string& narration, const std::string& fallback);

std::string make_report_html(const ReportContent& content);

}  // namespace robomech
