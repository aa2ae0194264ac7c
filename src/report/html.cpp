// SPDX-License-Identifier: MIT
#include "report/html.hpp"

#include <fmt/format.h>

#include <cmath>

#include "io/model_text.hpp"

namespace robomech::html {

std::string escape(const std::string& text) { return model_text::escape(text); }

std::string number(double value, int digits) {
    if (!std::isfinite(value)) return std::isnan(value) ? "NaN" : (value > 0 ? "∞" : "−∞");
    // A value at the last bit's noise around zero reads as 0, not -1.2e-17.
    if (std::abs(value) < 1e-13) value = 0.0;
    std::string text = fmt::format("{:.{}g}", value, digits);
    if (!text.empty() && text[0] == '-') text = "−" + text.substr(1);
    return text;
}

std::string scientific(double value) {
    if (!std::isfinite(value)) return number(value);
    return fmt::format("{:.2e}", value);
}

std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, const std::string& css_class) {
    std::string out = css_class.empty() ? "<table>\n" : "<table class=\"" + css_class + "\">\n";
    out += "<thead><tr>";
    for (const std::string& cell : header) out += "<th>" + cell + "</th>";
    out += "</tr></thead>\n<tbody>\n";
    for (const auto& row : rows) {
        out += "<tr>";
        for (const std::string& cell : row) out += "<td>" + cell + "</td>";
        out += "</tr>\n";
    }
    return out + "</tbody>\n</table>\n";
}

std::string matrix(const std::string& name, const Eigen::MatrixXd& M, int decimals) {
    std::string out = "<div class=\"matrix\"><span class=\"matrix-name\">" + escape(name) +
                      " =</span><table class=\"grid\">";
    for (Eigen::Index r = 0; r < M.rows(); ++r) {
        out += "<tr>";
        for (Eigen::Index c = 0; c < M.cols(); ++c) {
            double value = M(r, c);
            if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
            std::string text = fmt::format("{:.{}f}", value, decimals);
            if (!text.empty() && text[0] == '-') text = "−" + text.substr(1);
            out += "<td>" + text + "</td>";
        }
        out += "</tr>";
    }
    return out + "</table></div>\n";
}

std::string formulas(const std::vector<std::string>& lines) {
    std::string out = "<div class=\"formulas\">";
    for (const std::string& line : lines) out += "<div>" + escape(line) + "</div>";
    return out + "</div>\n";
}

std::string paragraph(const std::string& text) { return "<p>" + escape(text) + "</p>\n"; }

}  // namespace robomech::html
