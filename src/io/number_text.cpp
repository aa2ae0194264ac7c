// SPDX-License-Identifier: MIT
#include "io/number_text.hpp"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace robomech {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The spellings of NaN and infinity a person or YAML may use, so the message can say why.
bool is_non_finite_word(std::string_view body) {
    std::string lower(body);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* word : {"nan", ".nan", "inf", ".inf", "infinity", ".infinity"})
        if (lower == word) return true;
    return lower.rfind("nan(", 0) == 0;  // C's nan(payload)
}

// True when `text` (without its sign) follows the grammar; `nonzero` says whether a mantissa
// digit other than 0 was seen.
bool follows_grammar(std::string_view text, bool* nonzero) {
    std::size_t at = 0, mantissa_digits = 0;
    *nonzero = false;
    while (at < text.size() && is_digit(text[at])) *nonzero |= text[at++] != '0', ++mantissa_digits;
    if (at < text.size() && text[at] == '.') {
        ++at;
        while (at < text.size() && is_digit(text[at]))
            *nonzero |= text[at++] != '0', ++mantissa_digits;
    }
    if (mantissa_digits == 0) return false;
    if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
        ++at;
        if (at < text.size() && (text[at] == '+' || text[at] == '-')) ++at;
        std::size_t exponent_digits = 0;
        while (at < text.size() && is_digit(text[at])) ++at, ++exponent_digits;
        if (exponent_digits == 0) return false;
    }
    return at == text.size();
}

}  // namespace

NumberText read_number_text(std::string_view text) {
    std::string_view body = text;
    bool negative = false;
    if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
        negative = body.front() == '-';
        body.remove_prefix(1);
    }
    if (is_non_finite_word(body)) return {NumberTextKind::NotFinite, 0.0};
    bool nonzero = false;
    if (!follows_grammar(body, &nonzero)) return {NumberTextKind::NotNumber, 0.0};
    double value = 0.0;
    const auto [end, error] =
        std::from_chars(body.data(), body.data() + body.size(), value, std::chars_format::general);
    if (error == std::errc::invalid_argument || end != body.data() + body.size())
        return {NumberTextKind::NotNumber, 0.0};
    if (error == std::errc::result_out_of_range) {
        // from_chars leaves the value alone: tell an overflow from an underflow by rounding.
        value = std::strtod(std::string(body).c_str(), nullptr);
        if (!std::isfinite(value)) return {NumberTextKind::NotFinite, 0.0};
        return {NumberTextKind::TooSmall, 0.0};
    }
    if (!std::isfinite(value)) return {NumberTextKind::NotFinite, 0.0};
    if (nonzero && std::fabs(value) < DBL_MIN) return {NumberTextKind::TooSmall, 0.0};
    return {NumberTextKind::Number, negative ? -value : value};
}

bool read_whole_number_text(std::string_view text, long long* value) {
    std::string_view body = text;
    const bool negative = !body.empty() && body.front() == '-';
    if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
    if (body.empty() || !std::all_of(body.begin(), body.end(), is_digit)) return false;
    long long parsed = 0;
    const auto [end, error] = std::from_chars(body.data(), body.data() + body.size(), parsed);
    if (error != std::errc() || end != body.data() + body.size()) return false;
    *value = negative ? -parsed : parsed;
    return true;
}

std::string describe_number_problem(NumberTextKind kind) {
    switch (kind) {
        case NumberTextKind::Number:
            return "";
        case NumberTextKind::TooSmall:
            return "is too small to be represented (a non-zero magnitude below 2.2e-308)";
        case NumberTextKind::NotFinite:
        case NumberTextKind::NotNumber:
            break;
    }
    return "is not a finite number";
}

}  // namespace robomech
