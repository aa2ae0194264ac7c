// SPDX-License-Identifier: MIT
// GiNaC's plain syntax with the terms and factors in a fixed order. GiNaC orders a sum's terms
// by hashes that include the addresses of its type descriptors, so the same expression prints
// in another order from one run to the next (address-space randomisation); a lesson's JSON must
// not change between two runs. Here every sum and product is written with its operands sorted
// by their own text, so the string depends on the expression alone. GiNaC's parser reads it
// back. Tests: tests/symbolic/symbolic_actions_test.cpp.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "symbolic/symbolic_chain.hpp"

namespace robomech::symbolic {

// e with the named quantities' definitions substituted (an expression in q1..qn and any other
// symbol it holds), its sums and products in sorted order.
std::string to_ordered_plain(const GiNaC::ex& e, const ChainSymbols& symbols);

}  // namespace robomech::symbolic
