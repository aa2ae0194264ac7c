// SPDX-License-Identifier: MIT
#include "symbolic/plain_order.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "symbolic/evaluate.hpp"

namespace robomech::symbolic {
namespace {

std::string write_ordered(const GiNaC::ex& e);

// A number or a symbol as GiNaC prints it, a number in parentheses when it is not a plain
// non-negative integer (so -3/4 reads as one factor inside a product or a power).
std::string write_atom(const GiNaC::ex& e) {
    std::ostringstream out;
    out << e;
    const std::string text = out.str();
    const bool plain = GiNaC::is_a<GiNaC::symbol>(e) ||
                       (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_nonneg_integer());
    return plain ? text : "(" + text + ")";
}

std::string write_sorted(const GiNaC::ex& e, const std::string& separator) {
    std::vector<std::string> parts;
    for (std::size_t k = 0; k < e.nops(); ++k) parts.push_back(write_ordered(e.op(k)));
    std::sort(parts.begin(), parts.end());
    std::string text;
    for (const std::string& part : parts) text += (text.empty() ? "" : separator) + part;
    return "(" + text + ")";
}

std::string write_ordered(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::add>(e)) return write_sorted(e, "+");
    if (GiNaC::is_a<GiNaC::mul>(e)) return write_sorted(e, "*");
    if (GiNaC::is_a<GiNaC::power>(e)) return write_ordered(e.op(0)) + "^" + write_ordered(e.op(1));
    if (GiNaC::is_a<GiNaC::function>(e)) {
        std::string text = GiNaC::ex_to<GiNaC::function>(e).get_name() + "(";
        for (std::size_t k = 0; k < e.nops(); ++k)
            text += (k == 0 ? "" : ",") + write_ordered(e.op(k));
        return text + ")";
    }
    return write_atom(e);
}

}  // namespace

std::string to_ordered_plain(const GiNaC::ex& e, const ChainSymbols& symbols) {
    return write_ordered(expand_definitions(e, symbols));
}

}  // namespace robomech::symbolic
