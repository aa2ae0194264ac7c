// SPDX-License-Identifier: MIT
#include "lesson/narration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace robomech {
namespace {

constexpr std::size_t kWidth = kNarrationWidth;

}  // namespace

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

namespace {

// The glyphs of UTF-8 text: each code point with the combining marks that follow it.
std::vector<std::string> split_glyphs(const std::string& text) {
    std::vector<std::string> glyphs;
    for (std::size_t k = 0; k < text.size();) {
        std::size_t end = k + 1;
        while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
        const std::string code_point = text.substr(k, end - k);
        if (!glyphs.empty() && display_width(code_point) == 0)
            glyphs.back() += code_point;
        else
            glyphs.push_back(code_point);
        k = end;
    }
    return glyphs;
}

// Words of at most `width` columns: a longer word is cut into pieces that fit.
std::vector<std::string> split_words(const std::string& text, std::size_t width) {
    std::vector<std::string> words;
    std::istringstream in(text);
    for (std::string word; in >> word;) {
        std::string piece;
        for (const std::string& glyph : split_glyphs(word)) {
            if (display_width(piece) + display_width(glyph) > width) {
                words.push_back(piece);
                piece.clear();
            }
            piece += glyph;
        }
        if (!piece.empty()) words.push_back(piece);
    }
    return words;
}

// A table cell on as many lines of `width` columns as it needs, broken at spaces.
std::vector<std::string> wrap_cell(const std::string& text, std::size_t width) {
    std::vector<std::string> lines;
    std::string line;
    for (const std::string& word : split_words(text, width)) {
        if (!line.empty() && display_width(line) + 1 + display_width(word) > width) {
            lines.push_back(line);
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
    }
    lines.push_back(line);
    return lines;
}

// Column widths that fit the narration. First the widest column that has room gives way, to
// no less than its longest word, so cells break at spaces; only a table still too wide then
// cuts words, the widest column first, to no less than kNarrowestColumn.
constexpr std::size_t kNarrowestColumn = 6;
void fit_widths(std::vector<std::size_t>& widths, const std::vector<std::size_t>& longest_words) {
    const auto total = [&] {
        std::size_t sum = 0;
        for (const std::size_t w : widths) sum += w + 2;
        return sum > 2 ? sum - 2 : 0;
    };
    const auto narrow_widest = [&](const auto& floor_of) {
        while (total() > kWidth) {
            std::size_t widest = widths.size();
            for (std::size_t c = 0; c < widths.size(); ++c)
                if (widths[c] > floor_of(c) &&
                    (widest == widths.size() || widths[c] > widths[widest]))
                    widest = c;
            if (widest == widths.size()) return;
            --widths[widest];
        }
    };
    narrow_widest([&](std::size_t c) { return longest_words[c]; });
    narrow_widest([](std::size_t) { return kNarrowestColumn; });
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

void Chapter::take_away(const std::string& text) const {
    const std::string heading = "What you should take away";
    std::cout << '\n' << heading << '\n' << std::string(display_width(heading), '-') << '\n';
    print_paragraph(text);
}

std::string wrap_text(const std::string& prefix, const std::string& text, std::size_t indent) {
    std::string out, line = prefix;
    bool line_has_words = false;
    for (const std::string& word : split_words(text, kWidth - std::min(indent, kWidth / 2))) {
        if (line_has_words && display_width(line) + 1 + display_width(word) > kWidth) {
            out += line + '\n';
            line = std::string(indent, ' ');
            line_has_words = false;
        }
        line += (line_has_words || (!line.empty() && line.back() != ' ') ? " " : "") + word;
        line_has_words = true;
    }
    return out + line;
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
    std::vector<std::size_t> widths(header.size(), 0), longest_words(header.size(), 0);
    const auto measure = [&](const std::vector<std::string>& row) {
        for (std::size_t c = 0; c < row.size() && c < widths.size(); ++c) {
            widths[c] = std::max(widths[c], display_width(row[c]));
            for (const std::string& word : split_words(row[c], kWidth))
                longest_words[c] = std::max(longest_words[c], display_width(word));
        }
    };
    measure(header);
    for (const auto& row : rows) measure(row);
    fit_widths(widths, longest_words);
    const auto print_row = [&](const std::vector<std::string>& row) {
        std::vector<std::vector<std::string>> cells;
        std::size_t height = 1;
        for (std::size_t c = 0; c < widths.size(); ++c) {
            cells.push_back(wrap_cell(c < row.size() ? row[c] : "", widths[c]));
            height = std::max(height, cells.back().size());
        }
        for (std::size_t k = 0; k < height; ++k) {
            std::string line;
            for (std::size_t c = 0; c < widths.size(); ++c)
                line += pad(k < cells[c].size() ? cells[c][k] : "", widths[c]) +
                        (c + 1 < widths.size() ? "  " : "");
            while (!line.empty() && line.back() == ' ') line.pop_back();
            std::cout << line << '\n';
        }
    };
    print_row(header);
    std::size_t total = 0;
    for (const std::size_t w : widths) total += w + 2;
    std::cout << std::string(total > 2 ? total - 2 : 0, '-') << '\n';
    for (const auto& row : rows) print_row(row);
}

}  // namespace robomech
