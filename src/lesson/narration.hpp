// SPDX-License-Identifier: MIT
// How a lesson talks: chapter and step banners, wrapped paragraphs, matrices and tables laid out
// as the course notes print them. Formatting only: no mathematics lives here.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace robomech {

// The chapter a lesson narrates: its banner when it is made, then its steps, numbered in the
// order they are printed, so a step that only some robots get (the course notes' formulas)
// never leaves a gap or a typed-in number behind it.
class Chapter {
public:
    Chapter(const std::string& title, const std::string& subtitle);

    // "Step N: title", N one more than the step before it.
    void step(const std::string& title);
    int steps_printed() const { return steps_printed_; }
    // The chapter's last words: "What you should take away" and the paragraph, unnumbered.
    void take_away(const std::string& text) const;

private:
    int steps_printed_ = 0;
};
// No line a lesson prints is wider (a test runs every lesson and measures its output).
constexpr std::size_t kNarrationWidth = 96;
// Display width of UTF-8 text: the code points, less the combining marks U+0300..U+036F (the
// dots of q̇ and Ṗ), which sit on the letter before them.
std::size_t display_width(const std::string& text);

// prefix, then text word-wrapped at kNarrationWidth; the lines after the first start with
// `indent` spaces. No newline at the end. ("  why     ", slip, 10) gives a labelled block.
std::string wrap_text(const std::string& prefix, const std::string& text, std::size_t indent);
// Wrapped at 96 columns; a blank line in the text starts a new paragraph.
void print_paragraph(const std::string& text);
// "name = " followed by the matrix, aligned, `precision` decimals.
void print_matrix(const std::string& name, const Eigen::MatrixXd& M, int precision = 4);
std::string format_matrix(const std::string& name, const Eigen::MatrixXd& M, int precision = 4);
// The same for the library's structured matrices (RigidTransform, MotionMatrix, ...): their 4x4
// view, as the course prints them.
template <typename Structured, typename = decltype(std::declval<const Structured&>().to_matrix())>
void print_matrix(const std::string& name, const Structured& X, int precision = 4) {
    print_matrix(name, Eigen::MatrixXd(X.to_matrix()), precision);
}
template <typename Structured, typename = decltype(std::declval<const Structured&>().to_matrix())>
std::string format_matrix(const std::string& name, const Structured& X, int precision = 4) {
    return format_matrix(name, Eigen::MatrixXd(X.to_matrix()), precision);
}

// A plain text table: a header row, a rule, the rows; columns sized to their widest cell, and
// when the table would be wider than kNarrationWidth the widest columns narrowed and their cells
// wrapped onto more lines.
void print_table(const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows);

}  // namespace robomech
