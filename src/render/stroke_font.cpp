// SPDX-License-Identifier: MIT
#include "render/stroke_font.hpp"

#include <cstdint>
#include <sstream>
#include <unordered_map>

namespace robomech {

namespace {

// A glyph: polylines separated by ';', each a list of "x,y" points on the 4 x 6 grid.
struct GlyphStrokes {
    char32_t code;
    const char* strokes;
};

constexpr GlyphStrokes kGlyphs[] = {
    {U'0', "1,0 3,0 4,1 4,5 3,6 1,6 0,5 0,1 1,0"},
    {U'1', "1,5 2,6 2,0; 1,0 3,0"},
    {U'2', "0,5 1,6 3,6 4,5 4,4 0,0 4,0"},
    {U'3', "0,5 1,6 3,6 4,5 4,4 3,3 1,3; 3,3 4,2 4,1 3,0 1,0 0,1"},
    {U'4', "3,0 3,6 0,2 4,2"},
    {U'5', "4,6 0,6 0,3 3,3 4,2 4,1 3,0 1,0 0,1"},
    {U'6', "4,5 3,6 1,6 0,5 0,1 1,0 3,0 4,1 4,2 3,3 0,3"},
    {U'7', "0,6 4,6 1,0"},
    {U'8', "1,3 0,4 0,5 1,6 3,6 4,5 4,4 3,3 1,3 0,2 0,1 1,0 3,0 4,1 4,2 3,3"},
    {U'9', "0,1 1,0 3,0 4,1 4,5 3,6 1,6 0,5 0,4 1,3 4,3"},
    {U'A', "0,0 0,4 2,6 4,4 4,0; 0,3 4,3"},
    {U'B', "0,0 0,6 3,6 4,5 4,4 3,3 0,3; 3,3 4,2 4,1 3,0 0,0"},
    {U'C', "4,5 3,6 1,6 0,5 0,1 1,0 3,0 4,1"},
    {U'D', "0,0 0,6 3,6 4,5 4,1 3,0 0,0"},
    {U'E', "4,6 0,6 0,0 4,0; 0,3 3,3"},
    {U'F', "4,6 0,6 0,0; 0,3 3,3"},
    {U'G', "4,5 3,6 1,6 0,5 0,1 1,0 3,0 4,1 4,3 2,3"},
    {U'H', "0,0 0,6; 4,0 4,6; 0,3 4,3"},
    {U'I', "1,6 3,6; 2,6 2,0; 1,0 3,0"},
    {U'J', "4,6 4,1 3,0 1,0 0,1"},
    {U'K', "0,0 0,6; 4,6 0,2; 1,3 4,0"},
    {U'L', "0,6 0,0 4,0"},
    {U'M', "0,0 0,6 2,3 4,6 4,0"},
    {U'N', "0,0 0,6 4,0 4,6"},
    {U'O', "1,0 3,0 4,1 4,5 3,6 1,6 0,5 0,1 1,0"},
    {U'P', "0,0 0,6 3,6 4,5 4,4 3,3 0,3"},
    {U'Q', "1,0 3,0 4,1 4,5 3,6 1,6 0,5 0,1 1,0; 2,2 4,0"},
    {U'R', "0,0 0,6 3,6 4,5 4,4 3,3 0,3; 2,3 4,0"},
    {U'S', "4,5 3,6 1,6 0,5 0,4 1,3 3,3 4,2 4,1 3,0 1,0 0,1"},
    {U'T', "0,6 4,6; 2,6 2,0"},
    {U'U', "0,6 0,1 1,0 3,0 4,1 4,6"},
    {U'V', "0,6 2,0 4,6"},
    {U'W', "0,6 1,0 2,4 3,0 4,6"},
    {U'X', "0,0 4,6; 0,6 4,0"},
    {U'Y', "0,6 2,3 4,6; 2,3 2,0"},
    {U'Z', "0,6 4,6 0,0 4,0"},
    {U'a', "1,4 3,4 4,3 4,0; 4,2 1,2 0,1 1,0 3,0 4,1"},
    {U'b', "0,6 0,0 3,0 4,1 4,3 3,4 0,4"},
    {U'c', "4,4 1,4 0,3 0,1 1,0 4,0"},
    {U'd', "4,6 4,0 1,0 0,1 0,3 1,4 4,4"},
    {U'e', "0,2 4,2 4,3 3,4 1,4 0,3 0,1 1,0 4,0"},
    {U'f', "4,6 3,6 2,5 2,0; 1,4 4,4"},
    {U'g', "4,4 4,-1 3,-2 0,-2; 4,4 1,4 0,3 0,1 1,0 4,0"},
    {U'h', "0,6 0,0; 0,4 3,4 4,3 4,0"},
    {U'i', "2,4 2,0; 2,5.4 2,6"},
    {U'j', "3,4 3,-1 2,-2 1,-2; 3,5.4 3,6"},
    {U'k', "0,6 0,0; 4,4 0,1; 1,2 4,0"},
    {U'l', "1,6 2,6 2,0; 1,0 3,0"},
    {U'm', "0,0 0,4; 0,3 1,4 2,3 2,0; 2,3 3,4 4,3 4,0"},
    {U'n', "0,0 0,4; 0,3 1,4 3,4 4,3 4,0"},
    {U'o', "1,0 3,0 4,1 4,3 3,4 1,4 0,3 0,1 1,0"},
    {U'p', "0,-2 0,4 3,4 4,3 4,1 3,0 0,0"},
    {U'q', "4,-2 4,4 1,4 0,3 0,1 1,0 4,0"},
    {U'r', "0,0 0,4; 0,3 1,4 4,4"},
    {U's', "4,4 1,4 0,3 1,2 3,2 4,1 3,0 0,0"},
    {U't', "1,6 1,1 2,0 3,0; 0,4 3,4"},
    {U'u', "0,4 0,1 1,0 3,0 4,1; 4,4 4,0"},
    {U'v', "0,4 2,0 4,4"},
    {U'w', "0,4 1,0 2,3 3,0 4,4"},
    {U'x', "0,0 4,4; 0,4 4,0"},
    {U'y', "0,4 2,0; 4,4 1,-2"},
    {U'z', "0,4 4,4 0,0 4,0"},
    {U' ', ""},
    {U'-', "1,3 3,3"},
    {U'+', "0,3 4,3; 2,1 2,5"},
    {U'.', "2,0 2,0.6"},
    {U',', "2,0.6 2,0 1,-1"},
    {U':', "2,0.8 2,1.4; 2,3.6 2,4.2"},
    {U'(', "3,6 2,5 2,1 3,0"},
    {U')', "1,6 2,5 2,1 1,0"},
    {U'[', "3,6 2,6 2,0 3,0"},
    {U']', "1,6 2,6 2,0 1,0"},
    {U'/', "0,0 4,6"},
    {U'=', "0,2 4,2; 0,4 4,4"},
    {U'_', "0,-1 4,-1"},
    {U'\'', "2,6 2,4.5"},
    // degree sign: a ring 2 units across, so that it reads as ° and not as " at caption size
    {U'\u00B0', "1.5,6 2.5,6 3,5.5 3,4.5 2.5,4 1.5,4 1,4.5 1,5.5 1.5,6"},
    {U'|', "2,-1 2,6"},
    {U'%', "0,0 4,6; 0,6 1,6 1,5 0,5 0,6; 3,1 4,1 4,0 3,0 3,1"},
    {U'*', "2,1.5 2,4.5; 0.7,2.2 3.3,3.8; 0.7,3.8 3.3,2.2"},
    {U'\u00B2', "1,5.2 1.5,6 2.5,6 3,5.2 1,3.5 3,3.5"},             // superscript two: m/s²
    {U'\u00B7', "2,2.7 2,3.3"},                                     // middle dot: m·s
    {U'\u03B1', "4,4 3,2 2,0.3 1,0 0,1 0,3 1,4 2,3.7 3,2 4,0"},     // alpha: angular acceleration
    {U'\u03C9', "1,4 0,3 0,1 1,0 2,1 2,2.5; 2,1 3,0 4,1 4,3 3,4"},  // omega: angular velocity
};

// The glyphs by code point, for look-up.
const std::unordered_map<char32_t, const char*>& glyph_table() {
    static const std::unordered_map<char32_t, const char*> table = [] {
        std::unordered_map<char32_t, const char*> by_code;
        for (const GlyphStrokes& glyph : kGlyphs) by_code.emplace(glyph.code, glyph.strokes);
        return by_code;
    }();
    return table;
}

constexpr const char* kUnknownGlyph = "0.5,0 3.5,0 3.5,6 0.5,6 0.5,0";

std::vector<StrokeLine> parse_glyph(const char* text, double x_offset) {
    std::vector<StrokeLine> lines;
    std::stringstream all(text);
    std::string polyline;
    while (std::getline(all, polyline, ';')) {
        std::stringstream points(polyline);
        std::string point;
        StrokeLine line;
        while (points >> point) {
            const std::size_t comma = point.find(',');
            line.emplace_back(x_offset + std::stod(point.substr(0, comma)),
                              std::stod(point.substr(comma + 1)));
        }
        if (line.size() >= 2) lines.push_back(line);
    }
    return lines;
}

// UTF-8 to code points; a malformed byte becomes U+FFFD (drawn as the unknown-glyph box).
std::vector<char32_t> decode_utf8(const std::string& text) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < text.size();) {
        const auto byte = static_cast<std::uint8_t>(text[i]);
        int extra = 0;
        char32_t code = byte;
        if (byte >= 0xF0) {
            extra = 3;
            code = byte & 0x07;
        } else if (byte >= 0xE0) {
            extra = 2;
            code = byte & 0x0F;
        } else if (byte >= 0xC0) {
            extra = 1;
            code = byte & 0x1F;
        } else if (byte >= 0x80) {
            out.push_back(U'\uFFFD');
            ++i;
            continue;
        }
        if (i + extra >= text.size()) {  // a sequence cut short at the end
            out.push_back(U'\uFFFD');
            break;
        }
        for (int k = 1; k <= extra; ++k)
            code = (code << 6) | (static_cast<std::uint8_t>(text[i + k]) & 0x3F);
        out.push_back(code);
        i += 1 + extra;
    }
    return out;
}

}  // namespace

std::vector<StrokeLine> make_text_strokes(const std::string& text) {
    std::vector<StrokeLine> strokes;
    double x = 0.0;
    for (const char32_t c : decode_utf8(text)) {
        const auto glyph = glyph_table().find(c);
        const std::vector<StrokeLine> lines =
            parse_glyph(glyph == glyph_table().end() ? kUnknownGlyph : glyph->second, x);
        strokes.insert(strokes.end(), lines.begin(), lines.end());
        x += kStrokeAdvance;
    }
    return strokes;
}

double compute_text_width(const std::string& text) {
    const std::size_t n = decode_utf8(text).size();
    return n == 0 ? 0.0 : static_cast<double>(n) * kStrokeAdvance - 1.0;
}

}  // namespace robomech
