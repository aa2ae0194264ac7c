// SPDX-License-Identifier: MIT
#include "symbolic/trig_simplify.hpp"

namespace robomech::symbolic {
namespace {

// How long an expanded expression reads: its number of terms.
std::size_t count_terms(const GiNaC::ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; }

// One use of Ci² + Si² = 1 for one angle, in the direction that leaves fewer terms (or none).
GiNaC::ex shorten_with(const GiNaC::ex& best, const GiNaC::symbol& q) {
    // subs_options::algebraic also rewrites the squares inside higher powers (S⁴ = (S²)²).
    const GiNaC::ex with_cosines =
        GiNaC::expand(best.subs(GiNaC::pow(GiNaC::sin(q), 2) == 1 - GiNaC::pow(GiNaC::cos(q), 2),
                                GiNaC::subs_options::algebraic));
    const GiNaC::ex with_sines =
        GiNaC::expand(best.subs(GiNaC::pow(GiNaC::cos(q), 2) == 1 - GiNaC::pow(GiNaC::sin(q), 2),
                                GiNaC::subs_options::algebraic));
    GiNaC::ex shortest = best;
    if (count_terms(with_cosines) < count_terms(shortest)) shortest = with_cosines;
    if (count_terms(with_sines) < count_terms(shortest)) shortest = with_sines;
    return shortest;
}

}  // namespace

GiNaC::ex simplify_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& angles) {
    GiNaC::ex best = GiNaC::expand(e);
    // Until a whole pass shortens nothing: folding C5² + S5² can leave a C4² + S4² to fold
    // (34/5 S4² C5² + 34/5 S4² S5² + 34/5 C4² -> 34/5). Each pass that continues removes a term.
    for (bool shortened = true; shortened;) {
        shortened = false;
        for (const GiNaC::symbol& q : angles) {
            const GiNaC::ex shorter = shorten_with(best, q);
            if (count_terms(shorter) < count_terms(best)) {
                best = shorter;
                shortened = true;
            }
        }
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
