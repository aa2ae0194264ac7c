// SPDX-License-Identifier: MIT
// Text of numbers and names for the model writers (io/model_text.hpp).
#include "io/model_text.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>

namespace robomech::model_text {

std::string number(double value) {
    if (value == 0.0) return "0";
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

std::string numbers(std::initializer_list<double> values) {
    std::string text;
    for (const double x : values) text += (text.empty() ? "" : " ") + number(x);
    return text;
}

std::string mesh_path_from(const std::string& mesh, const std::string& directory) {
    if (directory.empty()) return mesh;
    const std::filesystem::path relative =
        std::filesystem::path(mesh).lexically_relative(directory);
    int up = 0;
    for (const std::filesystem::path& part : relative) up += part == "..";
    return relative.empty() || up > 2 ? mesh : relative.string();
}

std::string UniqueNames::make(const std::string& wanted) {
    std::string name;
    for (const char c : wanted)
        name += !plain_ || std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
    if (name.empty()) name = "unnamed";
    std::string unique = name;
    for (int k = 2; used_.count(unique) > 0; ++k) unique = name + "_" + std::to_string(k);
    used_.insert(unique);
    return unique;
}

std::string escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";  // not &apos;: HTML before HTML5 lacks it, XML reads both
                break;
            default:
                out += c;
        }
    }
    return out;
}

}  // namespace robomech::model_text
