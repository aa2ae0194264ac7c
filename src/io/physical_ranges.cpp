// SPDX-License-Identifier: MIT
#include "io/physical_ranges.hpp"

#include <fmt/format.h>

namespace robomech {
namespace {

// 3 significant digits, exponents written short: 1e5, 5.73e4, 1e-3 rather than 1e+05.
std::string short_number(double value) {
    if (value == static_cast<double>(static_cast<long long>(value)) && value > -1e5 && value < 1e5)
        return fmt::format("{:.0f}", value);  // 1000, not 1e3
    std::string text = fmt::format("{:.3g}", value);
    const std::size_t e = text.find('e');
    if (e == std::string::npos) return text;
    std::string exponent = text.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent.erase(0, 1);
    exponent.erase(0, exponent.find_first_not_of('0'));
    return text.substr(0, e + 1) + (negative ? "-" : "") + exponent;
}

}  // namespace

std::string describe_range(const PhysicalRange& range, double factor, const std::string& unit) {
    const std::string shown_unit = unit.empty() ? range.unit : unit;
    const bool symbol = shown_unit == "°" || shown_unit.rfind("°/", 0) == 0;
    return fmt::format("{} in [{}, {}]{}{}", range.what, short_number(range.min * factor),
                       short_number(range.max * factor), shown_unit.empty() || symbol ? "" : " ",
                       shown_unit);
}

}  // namespace robomech
