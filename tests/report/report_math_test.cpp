// SPDX-License-Identifier: MIT
// The report's symbolic-forms block: every LaTeX form of a lesson's JSON becomes one element for
// KaTeX, a matrix as a pmatrix, the TeX escaped for HTML; KaTeX's files are found and copied.
#include "report/report_math.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::size_t count_of(const std::string& text, const std::string& part) {
    std::size_t count = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
        ++count;
    return count;
}

}  // namespace

TEST_CASE("report math: one KaTeX element per form, matrices as pmatrix, TeX escaped") {
    // Rows as explicit arrays: a list of string pairs would read as a JSON object.
    nlohmann::json rows = nlohmann::json::array();
    rows.push_back(nlohmann::json::array({"C_{1}", "-S_{1}"}));
    rows.push_back(nlohmann::json::array({"S_{1}", "C_{1}"}));
    nlohmann::json lesson;
    lesson["symbolic_latex"]["M01"] = rows;
    lesson["symbolic_latex"]["detJ"] = "- C_{5} w";
    const std::string html = make_symbolic_forms_html(lesson);
    CHECK(count_of(html, "class=\"math\"") == 2);
    CHECK_THAT(html, Contains("\\begin{pmatrix}C_{1} &amp; -S_{1} \\\\ S_{1} &amp; C_{1}"));
    CHECK_THAT(html, Contains("M_{01} = "));
    CHECK_THAT(html, Contains("detJ = - C_{5} w"));
    CHECK(make_symbolic_forms_html(nlohmann::json::object()).empty());
    CHECK(make_symbolic_forms_html({{"symbolic_latex", nlohmann::json::object()}}).empty());
}

TEST_CASE("report math: KaTeX is found and copied beside the page, fonts included") {
    REQUIRE_FALSE(find_katex_folder().empty());
    const fs::path folder = test::make_temporary_folder("report-katex");
    copy_katex(folder.string());
    CHECK(fs::exists(folder / "katex" / "katex.min.js"));
    CHECK(fs::exists(folder / "katex" / "katex.min.css"));
    CHECK_FALSE(fs::is_empty(folder / "katex" / "fonts"));
    fs::remove_all(folder);
}
