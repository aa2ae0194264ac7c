// SPDX-License-Identifier: MIT
// The few pieces of HTML the report is made of: escaped text, tables of numbers, matrices,
// formula blocks. Plain strings, no template engine: the page has one fixed shape.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace robomech::html {

// Text with &, <, >, " and ' escaped, safe inside elements and attribute values: the model
// writers' XML escape (io/model_text.hpp), whose entities HTML reads too.
std::string escape(const std::string& text);

// A number as the tables show it: `digits` significant digits, -0 shown as 0.
std::string number(double value, int digits = 6);
// A small difference (a cross-check): 1.23e-15 style.
std::string scientific(double value);

// <table> with a header row; cells are HTML already (escape text before).
std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows,
                  const std::string& css_class = "");

// A matrix as a bracketed grid, with its name in the course's notation before it.
std::string matrix(const std::string& name, const Eigen::MatrixXd& M, int decimals = 4);

// A block of displayed formulas, one per line (UTF-8 notation, escaped here).
std::string formulas(const std::vector<std::string>& lines);

// <p> with escaped text.
std::string paragraph(const std::string& text);

}  // namespace robomech::html
