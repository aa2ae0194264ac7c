// SPDX-License-Identifier: MIT
#include "lesson/narration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace robomech {
namespace {

constexpr std::size_t kWidth = 96;

// Display width of UTF-8 text: the code points, less the combining marks U+0300..U+036F
// (the dots of q̇ and Ṗ), which sit on the letter before them.
std::size_t display_width(const std::string& text) {
    std::size_t width = 0;
    for (std::size_t k = 0; k < text.size(); ++k) {
        const auto byte = static_cast<unsigned char>(text[k]);
        if ((byte & 0xC0) == 0x80) continue;
        const auto next = k + 1 < text.size() ? static_cast<unsigned char>(text[k + 1]) : 0;
        const bool combining = (byte == 0xCC && next >= 0x80 && next <= 0xBF) ||
                               (byte == 0xCD && next >= 0x80 && next <= 0xAF);
        if (!combining) ++width;
    }
    return width;
}

std::string pad(const std::string& text, std::size_t width) {
    const std::size_t shown = display_width(text);
    return text + std::string(width > shown ? width - shown : 0, ' ');
}

std::string format_entry(double value, int precision) {
    // -0.0000 is noise of the last bit; print it as 0.
    if (std::abs(value) < 0.5 * std::pow(10.0, -precision)) value = 0.0;
    return fmt::format("{:.{}f}", value, precision);
}

}  // namespace

Chapter::Chapter(const std::string& title, const std::string& subtitle) {
    const std::string rule(kWidth, '=');
    std::cout << rule << '\n' << title << '\n' << subtitle << '\n' << rule << "\n\n";
}

void Chapter::step(const std::string& title) {
    const std::string heading = fmt::format("Step {}: {}", ++steps_printed_, title);
    std::cout << '\n' << heading << '\n' << std::string(display_width(heading), '-') << '\n';
}

void print_paragraph(const std::string& text) {
    std::istringstream paragraphs(text);
    std::string line_in, out_line;
    const auto flush = [&] {
        if (!out_line.empty()) std::cout << out_line << '\n';
        out_line.clear();
    };
    while (std::getline(paragraphs, line_in)) {
        if (line_in.empty()) {
            flush();
            std::cout << '\n';
            continue;
        }
        std::istringstream words(line_in);
        std::string word;
        while (words >> word) {
            if (!out_line.empty() && display_width(out_line) + 1 + display_width(word) > kWidth)
                flush();
            out_line += (out_line.empty() ? "" : " ") + word;
        }
    }
    flush();
}

std::string format_matrix(const std::string& name, const Eigen::MatrixXd& M, int precision) {
    std::vector<std::string> cells(static_cast<std::size_t>(M.size()));
    std::size_t width = 0;
    for (int r = 0; r < M.rows(); ++r)
        for (int c = 0; c < M.cols(); ++c) {
            auto& cell = cells[static_cast<std::size_t>(r * M.cols() + c)];
            cell = format_entry(M(r, c), precision);
            width = std::max(width, cell.size());
        }
    const std::string prefix = name + " = ";
    const std::string indent(display_width(prefix), ' ');
    std::string text;
    for (int r = 0; r < M.rows(); ++r) {
        text += (r == M.rows() / 2 ? prefix : indent) + "[ ";
        for (int c = 0; c < M.cols(); ++c)
            text +=
                fmt::format("{:>{}}  ", cells[static_cast<std::size_t>(r * M.cols() + c)], width);
        text += "]\n";
    }
    return text;
}

void print_matrix(const std::string& name, const Eigen::MatrixXd& M, int precision) {
    std::cout << format_matrix(name, M, precision);
}

void print_table(const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> widths(header.size(), 0);
    for (std::size_t c = 0; c < header.size(); ++c) widths[c] = display_width(header[c]);
    for (const auto& row : rows)
        for (std::size_t c = 0; c < row.size() && c < widths.size(); ++c)
            widths[c] = std::max(widths[c], display_width(row[c]));
    const auto print_row = [&](const std::vector<std::string>& row) {
        std::string line;
        for (std::size_t c = 0; c < widths.size(); ++c)
            line +=
                pad(c < row.size() ? row[c] : "", widths[c]) + (c + 1 < widths.size() ? "  " : "");
        while (!line.empty() && line.back() == ' ') line.pop_back();
        std::cout << line << '\n';
    };
    print_row(header);
    std::size_t total = 0;
    for (const std::size_t w : widths) total += w + 2;
    std::cout << std::string(total > 2 ? total - 2 : 0, '-') << '\n';
    for (const auto& row : rows) print_row(row);
}

}  // namespace robomech
