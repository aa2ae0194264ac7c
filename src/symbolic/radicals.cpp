// SPDX-License-Identifier: MIT
#include "symbolic/radicals.hpp"

#include <map>
#include <vector>

namespace robomech::symbolic {
namespace {

// √r of a rational r > 0 with the square factors taken out: r = p/q, √r = √(p q)/q and
// p q = k² m with m square-free (trial division: the notes' numbers are small).
GiNaC::ex take_out_squares(const GiNaC::numeric& r) {
    const GiNaC::numeric q = r.denom();
    GiNaC::numeric k = 1, m = r.numer() * q;
    for (GiNaC::numeric p = 2; p * p <= m; p += 1) {
        while (GiNaC::irem(m, p * p).is_zero()) {
            m = m / (p * p);
            k *= p;
        }
    }
    return k / q * GiNaC::sqrt(GiNaC::ex(m));
}

std::vector<GiNaC::ex> terms_of(const GiNaC::ex& e) {
    if (!GiNaC::is_a<GiNaC::add>(e)) return {e};
    std::vector<GiNaC::ex> terms;
    for (std::size_t k = 0; k < e.nops(); ++k) terms.push_back(e.op(k));
    return terms;
}

std::vector<GiNaC::ex> factors_of(const GiNaC::ex& term) {
    if (!GiNaC::is_a<GiNaC::mul>(term)) return {term};
    std::vector<GiNaC::ex> factors;
    for (std::size_t k = 0; k < term.nops(); ++k) factors.push_back(term.op(k));
    return factors;
}

// A term's rational coefficient and its symbols' exponents (other factors, such as √33, are
// neither).
struct TermShape {
    GiNaC::numeric coefficient = 1;
    std::map<GiNaC::ex, GiNaC::numeric, GiNaC::ex_is_less> exponents;
};

TermShape shape_of(const GiNaC::ex& term) {
    TermShape shape;
    for (const GiNaC::ex& factor : factors_of(term)) {
        if (GiNaC::is_a<GiNaC::numeric>(factor) &&
            GiNaC::ex_to<GiNaC::numeric>(factor).is_rational())
            shape.coefficient *= GiNaC::ex_to<GiNaC::numeric>(factor);
        else if (GiNaC::is_a<GiNaC::symbol>(factor))
            shape.exponents[factor] += 1;
        else if (GiNaC::is_a<GiNaC::power>(factor) && GiNaC::is_a<GiNaC::symbol>(factor.op(0)) &&
                 GiNaC::is_a<GiNaC::numeric>(factor.op(1)))
            shape.exponents[factor.op(0)] += GiNaC::ex_to<GiNaC::numeric>(factor.op(1));
    }
    return shape;
}

// What every term of an expanded sum has in common: the positive gcd of the rational
// coefficients and each symbol present in all terms at its lowest exponent.
struct Content {
    GiNaC::numeric rational = 1;
    GiNaC::ex monomial = 1;
};

Content content_of(const GiNaC::ex& expanded) {
    const std::vector<GiNaC::ex> terms = terms_of(expanded);
    GiNaC::numeric numerators = 0, denominators = 1;
    std::map<GiNaC::ex, GiNaC::numeric, GiNaC::ex_is_less> lowest;
    for (std::size_t k = 0; k < terms.size(); ++k) {
        const TermShape shape = shape_of(terms[k]);
        numerators = GiNaC::gcd(numerators, shape.coefficient.numer());
        denominators = GiNaC::lcm(denominators, shape.coefficient.denom());
        if (k == 0) {
            lowest = shape.exponents;
            continue;
        }
        for (auto it = lowest.begin(); it != lowest.end();) {
            const auto found = shape.exponents.find(it->first);
            if (found == shape.exponents.end()) {
                it = lowest.erase(it);
                continue;
            }
            if (found->second < it->second) it->second = found->second;
            ++it;
        }
    }
    Content content;
    if (!numerators.is_zero()) content.rational = GiNaC::abs(numerators) / denominators;
    for (const auto& [symbol, exponent] : lowest) content.monomial *= GiNaC::pow(symbol, exponent);
    return content;
}

// √A with A's content taken out: √(c m Q) = √c √m √Q, Q expanded and primitive.
GiNaC::ex simplify_square_root(const GiNaC::ex& radicand) {
    if (GiNaC::is_a<GiNaC::numeric>(radicand)) {
        const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(radicand);
        if (n.is_rational() && n.is_positive()) return take_out_squares(n);
        return GiNaC::sqrt(radicand);
    }
    const Content content = content_of(radicand);
    const GiNaC::ex primitive = GiNaC::expand(radicand / (content.rational * content.monomial));
    return take_out_squares(content.rational) * GiNaC::sqrt(content.monomial) *
           GiNaC::sqrt(primitive);
}

struct RadicalSimplifier : GiNaC::map_function {
    GiNaC::ex operator()(const GiNaC::ex& e) override {
        if (GiNaC::is_a<GiNaC::power>(e) && e.op(1).is_equal(GiNaC::numeric(1, 2)))
            return simplify_square_root(GiNaC::expand(e.op(0).map(*this)));
        return e.map(*this);
    }
};

// √6 √5 = √30: in a product, the square roots of whole numbers as one (GiNaC keeps them apart).
GiNaC::ex merge_whole_roots(const GiNaC::ex& term) {
    if (!GiNaC::is_a<GiNaC::mul>(term)) return term;
    GiNaC::numeric under_root = 1;
    GiNaC::ex rest = 1;
    for (const GiNaC::ex& factor : factors_of(term)) {
        const bool whole_root = GiNaC::is_a<GiNaC::power>(factor) &&
                                GiNaC::is_a<GiNaC::numeric>(factor.op(0)) &&
                                GiNaC::ex_to<GiNaC::numeric>(factor.op(0)).is_pos_integer() &&
                                factor.op(1).is_equal(GiNaC::numeric(1, 2));
        if (whole_root)
            under_root *= GiNaC::ex_to<GiNaC::numeric>(factor.op(0));
        else
            rest *= factor;
    }
    return rest * take_out_squares(under_root);
}

}  // namespace

GiNaC::ex simplify_radicals(const GiNaC::ex& e) {
    RadicalSimplifier simplifier;
    GiNaC::ex merged = 0;
    for (const GiNaC::ex& term : terms_of(GiNaC::expand(simplifier(e))))
        merged += merge_whole_roots(term);
    return merged;
}

}  // namespace robomech::symbolic
