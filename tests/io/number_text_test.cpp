// SPDX-License-Identifier: MIT
// The one number grammar (io/number_text.hpp), and the physical-range messages.
#include "io/number_text.hpp"

#include <catch2/catch.hpp>

#include "io/physical_ranges.hpp"
#include "math/units.hpp"

namespace robomech {

TEST_CASE("Numbers: decimal, optional sign and exponent, leading zeros are decimal",
          "[io][number_text]") {
    for (const auto& [text, value] :
         std::vector<std::pair<std::string, double>>{{"0", 0.0},
                                                     {"-0", 0.0},
                                                     {"+2.5", 2.5},
                                                     {"007", 7.0},
                                                     {".5", 0.5},
                                                     {"5.", 5.0},
                                                     {"1e3", 1000.0},
                                                     {"-1.5E-2", -0.015},
                                                     {"1e308", 1e308},
                                                     {"2.3e-308", 2.3e-308}}) {
        CAPTURE(text);
        const NumberText number = read_number_text(text);
        CHECK(number.kind == NumberTextKind::Number);
        CHECK(number.value == value);
    }
}

TEST_CASE("Numbers: hexadecimal, separators, words and spaces are not numbers",
          "[io][number_text]") {
    for (const std::string text :
         {"",   "+",  "-",     ".",   "e5",  "1e",  "0x10", "0x1p3", "1_000", "1'000", "1,5",
          " 1", "1 ", "1e5.5", "--1", "+-1", "ten", "1/2",  "1.2.3", "0b101", "1d0"}) {
        CAPTURE(text);
        CHECK(read_number_text(text).kind == NumberTextKind::NotNumber);
    }
}

TEST_CASE("Numbers: NaN, infinity and overflow are not finite, underflow and denormals too small",
          "[io][number_text]") {
    for (const std::string text : {"nan", "NaN", "-nan", ".nan", "inf", "-Infinity", ".Inf",
                                   "1e309", "-1e999", "nan(0x1)"}) {
        CAPTURE(text);
        CHECK(read_number_text(text).kind == NumberTextKind::NotFinite);
    }
    for (const std::string text : {"1e-400", "4e-320", "-2e-310"}) {
        CAPTURE(text);
        CHECK(read_number_text(text).kind == NumberTextKind::TooSmall);
    }
    CHECK(read_number_text("0e-400").kind == NumberTextKind::Number);  // zero is zero
}

TEST_CASE("Whole numbers: digits with an optional sign only", "[io][number_text]") {
    long long value = 0;
    CHECK(read_whole_number_text("200", &value));
    CHECK(value == 200);
    CHECK(read_whole_number_text("-5", &value));
    CHECK(value == -5);
    for (const std::string text :
         {"", "2.5", "1e3", "0x10", "1_000", "ten", "99999999999999999999"})
        CHECK_FALSE(read_whole_number_text(text, &value));
}

TEST_CASE("Range checks refuse NaN, and say the range with its unit", "[io][number_text]") {
    CHECK_FALSE(is_in_range(std::nan(""), physical::kLength));
    CHECK_FALSE(is_within(std::nan(""), 0.0, 1.0));
    CHECK(is_in_range(0.0, physical::kLength));
    CHECK(describe_range(physical::kLength) == "a length in [-1000, 1000] m");
    CHECK(describe_range(physical::kLinkMass) == "a mass in [0.001, 1e5] kg");
    CHECK(describe_range(physical::kRevoluteSpeed, 180.0 / kPi, "°/s") ==
          "a speed in [0.0573, 5.73e4]°/s");
}

}  // namespace robomech
