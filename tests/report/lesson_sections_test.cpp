// SPDX-License-Identifier: MIT
// The report's lesson sections render what the lesson wrote (report/lesson_sections): lesson 1's
// DH table, its Mnt and its convention come from lesson 1's JSON, run here on a robot file other
// than the course robot while the report's own robot is the course robot, so a table typed from
// the report's robot would show the wrong joints and values.
#include "report/lesson_sections.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/course_units.hpp"
#include "io/robot_file.hpp"
#include "math/units.hpp"
#include "report/html.hpp"
#include "report/report_page.hpp"
#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kLesson01 = ROBOMECH_LESSON01_EXE;
const std::string kPlanarModified =
    std::string(ROBOMECH_SOURCE_DIR) + "/robots/planar_3r_modified.yaml";

// Lesson 1 run as the report runs it, on `robot_file`, its JSON read back.
nlohmann::json run_lesson01(const std::string& robot_file) {
    const fs::path folder = test::make_temporary_folder("lesson-sections");
    const fs::path json_path = folder / "lesson01.json";
    const auto result =
        test::run_program(kLesson01, {"--robot", robot_file, "--json", json_path.string(),
                                      "--output", (folder / "out").string()});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    std::ifstream in(json_path);
    std::stringstream text;
    text << in.rdbuf();
    fs::remove_all(folder);
    return nlohmann::json::parse(text.str());
}

// A table cell as html::table writes it.
std::string cell(const std::string& text) { return "<td>" + text + "</td>"; }

}  // namespace

TEST_CASE("report sections: lesson 1's DH table shows the robot the lesson ran on, from its JSON") {
    const Robot planar = load_robot(kPlanarModified);
    const Robot course = load_default_robot();
    REQUIRE(course.name != planar.name);
    const nlohmann::json lesson = run_lesson01(kPlanarModified);
    REQUIRE(lesson.at("dh_table").size() == static_cast<std::size_t>(planar.dof()));
    CHECK(lesson.at("dh_convention") == "modified");

    // The report's robot is the course robot: what it shows must still be the planar arm's.
    const SectionContext context{course, true, ""};
    const std::string body = make_lesson_body(context, "lesson01_dh_frames", lesson);
    const std::string table = make_dh_table(lesson);
    REQUIRE_FALSE(table.empty());
    CHECK_THAT(body, Contains(table));
    // Modified DH: the columns are a_(i-1), alpha_(i-1), and the formula is the proximal one.
    CHECK_THAT(table, Contains("ai−1") && Contains("αi−1"));
    CHECK_THAT(body, Contains("(modified DH, proximal)"));
    CHECK_THAT(body, !Contains("(standard DH, distal)"));
    // Every joint's own name, type, a, alpha and range, as the robot file gives them.
    for (int i = 0; i < planar.dof(); ++i) {
        const Joint& joint = planar.joints[static_cast<std::size_t>(i)];
        CAPTURE(joint.name);
        CHECK_THAT(table, Contains(cell(html::escape(joint.name))));
        CHECK_THAT(table, Contains(cell(html::number(joint.dh.a, 6) + " m")));
        CHECK_THAT(table,
                   Contains(cell(html::number(joint.dh.alpha() * kDegreesPerRadian, 6) + "°")));
        CHECK_THAT(table,
                   Contains(cell(
                       "[" + html::number(to_course_units(joint.dh.type, joint.limits.q_min), 6) +
                       ", " + html::number(to_course_units(joint.dh.type, joint.limits.q_max), 6) +
                       "] " + course_unit(joint.dh.type))));
    }
    // a = 0.5 m and 0.4 m for joints 2 and 3 (the planar arm's links 1 and 2), revolute joints.
    CHECK_THAT(table, Contains(cell("0.5 m")) && Contains(cell("0.4 m")) && Contains(cell("q3")));
    // None of the course robot's joints.
    for (const Joint& joint : course.joints) CHECK_THAT(body, !Contains(html::escape(joint.name)));
    // The tool frame of the planar arm (frame 3 to the tip: Tx(0.3)), named for its 3 joints.
    CHECK_THAT(body, Contains(html::matrix("M3t", planar.M_n_t.to_matrix())));
    CHECK_THAT(body, !Contains(">M6t<"));
}

TEST_CASE(
    "report sections: a lesson 1 JSON without a DH table gets none, not the report's robot's") {
    const Robot course = load_default_robot();
    const nlohmann::json full = run_lesson01(kPlanarModified);
    nlohmann::json lesson = full;
    lesson.erase("dh_table");
    lesson.erase("Mnt");
    const SectionContext context{course, true, ""};
    const std::string body = make_lesson_body(context, "lesson01_dh_frames", lesson);
    CHECK(make_dh_table(lesson).empty());
    CHECK_THAT(body, !Contains("The DH table"));
    CHECK_THAT(body, !Contains("column rotation"));
    CHECK_THAT(body, !Contains("M3t") && !Contains("M6t"));
    // A row the report cannot read leaves the whole table out.
    nlohmann::json broken = full;
    broken["dh_table"][1].erase("alpha");
    CHECK(make_dh_table(broken).empty());
}

TEST_CASE("report page: the verdict counts lessons in the singular and the plural") {
    CHECK(format_lesson_count(0) == "0 lessons");
    CHECK(format_lesson_count(1) == "1 lesson");
    CHECK(format_lesson_count(7) == "7 lessons");
    // A report of one lesson (robomech_report --lessons on a folder holding one) says so.
    const Robot robot = load_default_robot();
    ReportContent content{robot};
    ReportLesson lesson;
    lesson.run.program.name = "lesson03_velocity";
    lesson.run.exit_code = 0;
    lesson.run.json =
        nlohmann::json{{"all_passed", true}, {"cross_checks", nlohmann::json::array()}};
    content.lessons.push_back(lesson);
    const std::string html = make_report_html(content);
    CHECK_THAT(html, Contains("pass in 1 lesson on robot"));
    CHECK_THAT(html, !Contains("1 lessons"));
}
