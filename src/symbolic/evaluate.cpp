// SPDX-License-Identifier: MIT
#include "symbolic/evaluate.hpp"

#include <stdexcept>
#include <string>

namespace robomech::symbolic {
namespace {

GiNaC::exmap make_joint_values(const ChainSymbols& symbols, const Eigen::VectorXd& q,
                               const GiNaC::exmap& more) {
    if (q.size() != static_cast<Eigen::Index>(symbols.q.size()))
        throw std::invalid_argument("symbolic evaluate: " + std::to_string(q.size()) +
                                    " joint values for a chain of " +
                                    std::to_string(symbols.q.size()) + " joints");
    GiNaC::exmap values = more;
    for (std::size_t i = 0; i < symbols.q.size(); ++i)
        values[symbols.q[i]] = GiNaC::numeric(q[static_cast<Eigen::Index>(i)]);
    return values;
}

double evaluate_with(const GiNaC::ex& e, const ChainSymbols& symbols, const GiNaC::exmap& values) {
    const GiNaC::ex number = expand_definitions(e, symbols).subs(values).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(number) || !GiNaC::ex_to<GiNaC::numeric>(number).is_real())
        throw std::invalid_argument(
            "symbolic evaluate: the expression does not reduce to a "
            "real number at these joint values");
    return GiNaC::ex_to<GiNaC::numeric>(number).to_double();
}

}  // namespace

GiNaC::exmap make_values(const std::vector<GiNaC::symbol>& symbols, const Eigen::VectorXd& values,
                         const std::string& what) {
    if (values.size() != static_cast<Eigen::Index>(symbols.size()))
        throw std::invalid_argument(what + ": " + std::to_string(values.size()) + " values for " +
                                    std::to_string(symbols.size()) + " symbols");
    GiNaC::exmap map;
    for (std::size_t k = 0; k < symbols.size(); ++k)
        map[symbols[k]] = GiNaC::numeric(values[static_cast<Eigen::Index>(k)]);
    return map;
}

GiNaC::ex expand_definitions(const GiNaC::ex& e, const ChainSymbols& symbols) {
    return e.subs(symbols.definitions);
}

double evaluate(const GiNaC::ex& e, const ChainSymbols& symbols, const Eigen::VectorXd& q,
                const GiNaC::exmap& more) {
    return evaluate_with(e, symbols, make_joint_values(symbols, q, more));
}

Eigen::MatrixXd evaluate(const GiNaC::matrix& m, const ChainSymbols& symbols,
                         const Eigen::VectorXd& q, const GiNaC::exmap& more) {
    const GiNaC::exmap values = make_joint_values(symbols, q, more);
    Eigen::MatrixXd numbers(m.rows(), m.cols());
    for (unsigned r = 0; r < m.rows(); ++r)
        for (unsigned c = 0; c < m.cols(); ++c)
            numbers(r, c) = evaluate_with(m(r, c), symbols, values);
    return numbers;
}

}  // namespace robomech::symbolic
