// SPDX-License-Identifier: MIT
#include "symbolic/trig_simplify.hpp"

namespace robomech::symbolic {
namespace {

// How long an expanded expression reads: its number of terms.
std::size_t count_terms(const GiNaC::ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; }

}  // namespace

GiNaC::ex simplify_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& angles) {
    GiNaC::ex best = GiNaC::expand(e);
    for (const GiNaC::symbol& q : angles) {
        // subs_options::algebraic also rewrites the squares inside higher powers (S⁴ = (S²)²).
        const GiNaC::ex with_cosines = GiNaC::expand(
            best.subs(GiNaC::pow(GiNaC::sin(q), 2) == 1 - GiNaC::pow(GiNaC::cos(q), 2),
                      GiNaC::subs_options::algebraic));
        const GiNaC::ex with_sines = GiNaC::expand(
            best.subs(GiNaC::pow(GiNaC::cos(q), 2) == 1 - GiNaC::pow(GiNaC::sin(q), 2),
                      GiNaC::subs_options::algebraic));
        if (count_terms(with_cosines) < count_terms(best)) best = with_cosines;
        if (count_terms(with_sines) < count_terms(best)) best = with_sines;
    }
    return best;
}

GiNaC::matrix simplify_trig(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& angles) {
    GiNaC::matrix simplified(m.rows(), m.cols());
    for (unsigned r = 0; r < m.rows(); ++r)
        for (unsigned c = 0; c < m.cols(); ++c) simplified(r, c) = simplify_trig(m(r, c), angles);
    return simplified;
}

}  // namespace robomech::symbolic
