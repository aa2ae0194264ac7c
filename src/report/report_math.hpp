// SPDX-License-Identifier: MIT
// The lessons' symbolic forms in the report, as mathematics: each lesson's JSON carries them in
// LaTeX ("symbolic_latex", written by lesson/symbolic_forms.hpp), and the page renders them with
// KaTeX — Debian's libjs-katex, copied beside the page (report/katex/), so the report needs no
// network. Each form is an element <span class="math" data-tex="..."> that a short script hands
// to katex.render when the page loads; without the script (KaTeX missing) the LaTeX shows as
// text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace robomech {

// Where KaTeX's files are (katex.min.js, katex.min.css, fonts/): ROBOMECH_KATEX_DIR from the
// build, else /usr/share/javascript/katex. Empty when neither holds katex.min.js.
std::string find_katex_folder();

// A "Symbolic forms" block of a lesson's section: every entry of its JSON's "symbolic_latex"
// (a matrix as rows of entries, a scalar as one string), one display formula each; empty when
// the lesson wrote none.
std::string make_symbolic_forms_html(const nlohmann::json& lesson_json);

// What the page's <head> needs for KaTeX, and the script that renders every .math element at
// load (both refer to katex/ beside index.html).
std::string katex_head_html();
std::string katex_render_script();

// Copies katex.min.js, katex.min.css and fonts/ into report_folder/katex/. Throws InputError
// naming the folder when KaTeX is not installed (apt-get install libjs-katex) or a copy fails.
void copy_katex(const std::string& report_folder);

}  // namespace robomech
