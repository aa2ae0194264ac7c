// SPDX-License-Identifier: MIT
// The one grammar for a number typed by a person, on a command line, in a robot file or in an
// answers file (docs/bad-input.md, "Numbers"):
//     [+|-] digits [. [digits]] [(e|E) [+|-] digits]     or     [+|-] . digits [exponent]
// Decimal only: leading zeros are decimal ("007" is 7, never octal); no hexadecimal ("0x10",
// "0x1p3"), no digit separators ("1_000", "1'000", "1,5"), no spaces, no words. NaN and
// infinity in any spelling (nan, .nan, inf, .inf, infinity, 1e999) are not finite; a non-zero
// number whose magnitude is below the smallest normal double (2.2e-308, e.g. "1e-400" or a
// denormal "4e-320") is refused too, because it would silently become 0 or lose its digits.
#pragma once

#include <string>
#include <string_view>

namespace robomech {

enum class NumberTextKind {
    Number,     // a finite, normal (or zero) double
    NotFinite,  // NaN, infinity or an overflow
    TooSmall,   // non-zero, but below 2.2e-308 in magnitude (underflow, denormal)
    NotNumber,  // does not follow the grammar
};

struct NumberText {
    NumberTextKind kind = NumberTextKind::NotNumber;
    double value = 0.0;  // valid for Number only
};

NumberText read_number_text(std::string_view text);

// A whole number: [+|-] digits, no exponent, no fraction, within `long long`.
bool read_whole_number_text(std::string_view text, long long* value);

// Why `text` is not a number, for messages: "is not a finite number", "is too small to be
// represented (magnitude below 2.2e-308)"; empty for a Number.
std::string describe_number_problem(NumberTextKind kind);

// True when min <= value <= max; false for NaN (which every comparison fails), so a range
// check written with it can never let NaN through.
inline bool is_within(double value, double min, double max) { return value >= min && value <= max; }

}  // namespace robomech
