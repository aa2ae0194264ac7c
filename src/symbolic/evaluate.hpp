// SPDX-License-Identifier: MIT
// Symbolic forms back to numbers: substitute the named quantities' definitions, then the joint
// values, and evaluate in floating point. What the tests use to hold every symbolic result to
// the numeric library, and what a reader of a lesson's JSON would do with its strings.
#pragma once

#include <ginac/ginac.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "symbolic/symbolic_chain.hpp"

namespace robomech::symbolic {

// Each symbol with its number, symbols[k] -> values[k]: the joint rates' values, say. Throws
// std::invalid_argument naming `what` when the sizes differ.
GiNaC::exmap make_values(const std::vector<GiNaC::symbol>& symbols, const Eigen::VectorXd& values,
                         const std::string& what);

// e with every named quantity replaced by its definition: an expression in q1..qn alone.
GiNaC::ex expand_definitions(const GiNaC::ex& e, const ChainSymbols& symbols);

// The value of e at joint values q (rad or m, size n), with `more` giving any other symbol's
// value (the joint rates of symbolic_dynamics.hpp). Throws std::invalid_argument when q has
// the wrong size or e does not evaluate to a real number there (a symbol left undefined).
double evaluate(const GiNaC::ex& e, const ChainSymbols& symbols, const Eigen::VectorXd& q,
                const GiNaC::exmap& more = {});
Eigen::MatrixXd evaluate(const GiNaC::matrix& m, const ChainSymbols& symbols,
                         const Eigen::VectorXd& q, const GiNaC::exmap& more = {});

}  // namespace robomech::symbolic
