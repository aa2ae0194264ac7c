// SPDX-License-Identifier: MIT
// Square roots written as the notes would simplify them by hand: √n of a whole number with its
// square factors taken out (√58212 = 42√33, √43200 = 120√3), and the radicand of every other
// square root expanded, so that two radicands equal as polynomials are the same expression and
// √A - √B cancels. GiNaC does neither on its own (it keeps √58212 as it is, and sqrt() of a
// GiNaC::numeric, not of a GiNaC::ex, is even evaluated to a float: always pass an ex).
#pragma once

#include <ginac/ginac.h>

namespace robomech::symbolic {

GiNaC::ex simplify_radicals(const GiNaC::ex& e);

}  // namespace robomech::symbolic
