// SPDX-License-Identifier: MIT
#include "report/report_math.hpp"

#include <filesystem>

#include "io/output_staging.hpp"
#include "math/input_error.hpp"
#include "report/html.hpp"

namespace fs = std::filesystem;

namespace robomech {
namespace {

#ifdef ROBOMECH_KATEX_DIR
constexpr const char* kBuiltKatexFolder = ROBOMECH_KATEX_DIR;
#else
constexpr const char* kBuiltKatexFolder = "";
#endif
constexpr const char* kDebianKatexFolder = "/usr/share/javascript/katex";

// A matrix as \begin{pmatrix} a & b \\ c & d \end{pmatrix}; a scalar as itself.
std::string to_tex(const nlohmann::json& form) {
    if (form.is_string()) return form.get<std::string>();
    std::string tex = "\\begin{pmatrix}";
    for (std::size_t r = 0; r < form.size(); ++r) {
        if (r) tex += " \\\\ ";
        for (std::size_t c = 0; c < form[r].size(); ++c)
            tex += (c ? " & " : "") + form[r][c].get<std::string>();
    }
    return tex + "\\end{pmatrix}";
}

// "M0t" -> M_{0t}, "J_named" -> J_{named}: a form's name as the notes subscript it.
std::string name_to_tex(const std::string& name) {
    const std::size_t underscore = name.find('_');
    if (underscore != std::string::npos)
        return name.substr(0, underscore) + "_{" + name.substr(underscore + 1) + "}";
    std::size_t split = 0;
    while (split < name.size() && std::isalpha(static_cast<unsigned char>(name[split]))) ++split;
    if (split == 0 || split == name.size()) return name;
    return name.substr(0, split) + "_{" + name.substr(split) + "}";
}

}  // namespace

std::string find_katex_folder() {
    for (const std::string folder :
         {std::string(kBuiltKatexFolder), std::string(kDebianKatexFolder)})
        if (!folder.empty() && fs::exists(fs::path(folder) / "katex.min.js")) return folder;
    return {};
}

std::string make_symbolic_forms_html(const nlohmann::json& lesson_json) {
    const auto forms = lesson_json.find("symbolic_latex");
    if (forms == lesson_json.end() || !forms->is_object() || forms->empty()) return {};
    std::string out =
        "<h3>Symbolic forms</h3>\n<p>As the notes derive them: Ci = cos qi, Si = sin qi "
        "(the lesson's narration gives the key of the other names).</p>\n<div class=\"forms\">\n";
    for (const auto& [name, form] : forms->items()) {
        if (!form.is_string() && !form.is_array()) continue;
        out += "<div class=\"form\"><span class=\"math\" data-tex=\"" +
               html::escape(name_to_tex(name) + " = " + to_tex(form)) + "\">" +
               html::escape(name + " = " + to_tex(form)) + "</span></div>\n";
    }
    return out + "</div>\n";
}

std::string katex_head_html() {
    return "<link rel=\"stylesheet\" href=\"katex/katex.min.css\">\n"
           "<script defer src=\"katex/katex.min.js\"></script>\n";
}

std::string katex_render_script() {
    return R"(<script>
window.addEventListener('load', function () {
  if (typeof katex === 'undefined') return;
  document.querySelectorAll('.math').forEach(function (element) {
    katex.render(element.dataset.tex, element, {displayMode: true, throwOnError: false});
  });
});
</script>
)";
}

void copy_katex(const std::string& report_folder) {
    const std::string source = find_katex_folder();
    if (source.empty())
        throw InputError(
            "the report's formulas need KaTeX (katex.min.js), found neither in the build's "
            "folder nor in /usr/share/javascript/katex: apt-get install libjs-katex");
    // The report's folder is staged (io/output_staging.hpp): write into its staged copy.
    const fs::path target = staged_path((fs::path(report_folder) / "katex").string());
    std::error_code error;
    fs::create_directories(target / "fonts", error);
    for (const char* file : {"katex.min.js", "katex.min.css"})
        if (!error)
            fs::copy_file(fs::path(source) / file, target / file,
                          fs::copy_options::overwrite_existing, error);
    if (!error)
        fs::copy(fs::path(source) / "fonts", target / "fonts",
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing, error);
    if (error)
        throw InputError("the report's formulas: cannot copy KaTeX into " + target.string() + ": " +
                         error.message());
}

}  // namespace robomech
