// SPDX-License-Identifier: MIT
#include "symbolic/symbolic_laws.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace robomech::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

double to_double(const ex& e) {
    const ex value = GiNaC::evalf(e);
    if (!GiNaC::is_a<numeric>(value)) throw std::logic_error("symbolic_laws: not a number");
    return GiNaC::ex_to<numeric>(value).to_double();
}

LawPiece make_piece(const ex& s, const ex& begin = 0, const ex& end = 1) {
    const GiNaC::symbol& tau = law_tau();
    return LawPiece{begin, end, s, s.diff(tau), s.diff(tau, 2), s.diff(tau, 3)};
}

// The roots in (0, 1) of a polynomial p in x whose factors over the rationals are of degree 1
// or 2 (every law's s'' and s''' are; a factor of higher degree is a logic error).
std::vector<ex> find_roots_inside(const ex& p, const GiNaC::symbol& x) {
    const ex factored = GiNaC::factor(GiNaC::expand(p));
    std::vector<ex> factors;
    if (GiNaC::is_a<GiNaC::mul>(factored))
        for (const ex& f : factored) factors.push_back(f);
    else
        factors.push_back(factored);
    std::vector<ex> roots;
    for (ex f : factors) {
        if (GiNaC::is_a<GiNaC::power>(f)) f = f.op(0);
        if (!f.has(x)) continue;
        const int degree = f.degree(x);
        const ex a = f.coeff(x, degree), b = f.coeff(x, degree - 1), c = f.coeff(x, 0);
        if (degree == 1) {
            roots.push_back(-f.coeff(x, 0) / a);
        } else if (degree == 2) {
            roots.push_back((-b - GiNaC::sqrt(b * b - 4 * a * c)) / (2 * a));
            roots.push_back((-b + GiNaC::sqrt(b * b - 4 * a * c)) / (2 * a));
        } else {
            throw std::logic_error("symbolic_laws: a factor of degree above 2");
        }
    }
    std::vector<ex> inside;
    for (const ex& root : roots)
        if (to_double(root) > 0.0 && to_double(root) < 1.0) inside.push_back(root);
    return inside;
}

// The largest of f at the candidates x (each with its τ = tau_of_x).
LawPeak find_largest(const ex& f, const GiNaC::symbol& x, const std::vector<ex>& candidates,
                     const ex& tau_of_x) {
    LawPeak best{0, 0};
    bool first = true;
    for (const ex& at : candidates) {
        const ex value = GiNaC::normal(f.subs(x == at));
        if (first || to_double(value) > to_double(best.value))
            best = LawPeak{GiNaC::normal(tau_of_x.subs(x == at)), value};
        first = false;
    }
    return best;
}

// Peaks of a smooth law written in x (τ = tau_of_x, x in [0, 1] as τ is): s' is largest where
// s'' = 0 or at an end, s'' (and −s'') where s''' = 0 or at an end.
void find_peaks(SymbolicLaw& law, const GiNaC::symbol& x, const ex& tau_of_x) {
    const GiNaC::symbol& tau = law_tau();
    const LawPiece& piece = law.pieces.front();
    const auto in_x = [&](const ex& e) { return GiNaC::expand(e.subs(tau == tau_of_x)); };
    const auto candidates = [&](const ex& derivative) {
        std::vector<ex> at = find_roots_inside(in_x(derivative), x);
        at.push_back(0);
        at.push_back(1);
        return at;
    };
    law.velocity = find_largest(in_x(piece.ds), x, candidates(piece.dds), tau_of_x);
    law.acceleration = find_largest(in_x(piece.dds), x, candidates(piece.ddds), tau_of_x);
    law.deceleration = find_largest(in_x(-piece.dds), x, candidates(piece.ddds), tau_of_x);
}

// The polynomial of degree 2k + 1 with s(0) = 0, s(1) = 1 and the first k derivatives zero at
// both ends, its coefficients solved by lsolve.
SymbolicLaw make_boundary_polynomial_law(const std::string& name, int k) {
    const GiNaC::symbol& tau = law_tau();
    GiNaC::lst unknowns, equations;
    ex s = 0;
    for (int power = 0; power <= 2 * k + 1; ++power) {
        const GiNaC::symbol c("c" + std::to_string(power));
        unknowns.append(c);
        s += c * GiNaC::pow(tau, power);
    }
    for (int j = 0; j <= k; ++j) {
        const ex derivative = s.diff(tau, j);
        equations.append(derivative.subs(tau == 0) == 0);
        equations.append(derivative.subs(tau == 1) == (j == 0 ? 1 : 0));
    }
    SymbolicLaw law;
    law.name = name;
    law.pieces.push_back(make_piece(GiNaC::expand(s.subs(GiNaC::lsolve(equations, unknowns)))));
    find_peaks(law, law_tau(), tau);
    return law;
}

}  // namespace

const GiNaC::possymbol& law_tau() {
    static const GiNaC::possymbol tau("τ", "\\tau");
    return tau;
}
const GiNaC::possymbol& law_tau_a() {
    static const GiNaC::possymbol tau_a("τ_a", "\\tau_a");
    return tau_a;
}
const GiNaC::possymbol& law_tau_d() {
    static const GiNaC::possymbol tau_d("τ_d", "\\tau_d");
    return tau_d;
}

SymbolicLaw make_symbolic_cubic_law() { return make_boundary_polynomial_law("cubic", 1); }
SymbolicLaw make_symbolic_quintic_law() { return make_boundary_polynomial_law("quintic", 2); }
SymbolicLaw make_symbolic_septic_law() { return make_boundary_polynomial_law("septic", 3); }

SymbolicLaw make_symbolic_asymmetric_law() {
    const GiNaC::symbol& tau = law_tau();
    const GiNaC::symbol c3("c3"), c72("c72"), c4("c4");
    const ex s =
        c3 * GiNaC::pow(tau, 3) + c72 * GiNaC::pow(tau, numeric(7, 2)) + c4 * GiNaC::pow(tau, 4);
    const GiNaC::lst equations{s.subs(tau == 1) == 1, s.diff(tau).subs(tau == 1) == 0,
                               s.diff(tau, 2).subs(tau == 1) == 0};
    SymbolicLaw law;
    law.name = "asymmetric";
    law.pieces.push_back(make_piece(s.subs(GiNaC::lsolve(equations, GiNaC::lst{c3, c72, c4}))));
    const GiNaC::possymbol r("r");  // r = √τ: s'' and s''' are polynomials in r
    find_peaks(law, r, r * r);
    return law;
}

SymbolicLaw make_symbolic_cycloidal_law() {
    const GiNaC::symbol& tau = law_tau();
    SymbolicLaw law;
    law.name = "cycloidal";
    law.pieces.push_back(make_piece(tau - GiNaC::sin(2 * GiNaC::Pi * tau) / (2 * GiNaC::Pi)));
    // s'' = 2π sin 2πτ vanishes inside at τ = 1/2, s''' = 4π² cos 2πτ at 1/4 and 3/4.
    const LawPiece& piece = law.pieces.front();
    const auto at = [&](const ex& e, const ex& t) { return LawPeak{t, e.subs(tau == t)}; };
    law.velocity = at(piece.ds, numeric(1, 2));
    law.acceleration = at(piece.dds, numeric(1, 4));
    law.deceleration = at(-piece.dds, numeric(3, 4));
    return law;
}

SymbolicLaw make_symbolic_trapezoid_law() {
    const GiNaC::symbol& tau = law_tau();
    const ex tau_a = law_tau_a(), tau_d = law_tau_d();
    const GiNaC::symbol A("A"), D("D");  // s'' on the ramps, in units of S/T²
    // One piece of constant s'' = rate from `begin`, starting with s0 and s'0.
    const auto piece_from = [&](const ex& begin, const ex& s0, const ex& v0, const ex& rate) {
        const ex x = tau - begin;
        return s0 + v0 * x + rate * x * x / 2;
    };
    const ex end_a = tau_a, end_c = 1 - tau_d;
    const ex s_a = piece_from(0, 0, 0, A);
    const ex s_c = piece_from(end_a, s_a.subs(tau == end_a), s_a.diff(tau).subs(tau == end_a), 0);
    const ex s_d = piece_from(end_c, s_c.subs(tau == end_c), s_c.diff(tau).subs(tau == end_c), -D);
    const GiNaC::lst equations{s_d.subs(tau == 1) == 1, s_d.diff(tau).subs(tau == 1) == 0};
    const ex solved = GiNaC::lsolve(equations, GiNaC::lst{A, D});
    // The solution written in one fixed form (GiNaC's normal form of it varies from run to run
    // with its term order), checked against what lsolve found.
    const ex cruise = 2 / (2 - tau_a - tau_d);  // s' while cruising: V·T/S
    const GiNaC::exmap rates{{A, cruise / tau_a}, {D, cruise / tau_d}};
    for (const auto& [unknown, value] : rates)
        if (!GiNaC::normal(unknown.subs(solved) - value).is_zero())
            throw std::logic_error("symbolic_laws: the trapezoid's rates differ from lsolve's");
    const auto finish = [&](const ex& s) { return GiNaC::expand(s.subs(rates)); };
    SymbolicLaw law;
    law.name = "trapezoid";
    law.pieces = {make_piece(finish(s_a), 0, end_a), make_piece(finish(s_c), end_a, end_c),
                  make_piece(finish(s_d), end_c, 1)};
    for (LawPiece& piece : law.pieces)
        for (ex* e : {&piece.ds, &piece.dds, &piece.ddds}) *e = GiNaC::expand(*e);
    law.velocity = LawPeak{end_a, law.pieces[1].ds};
    law.acceleration = LawPeak{0, law.pieces[0].dds};
    law.deceleration = LawPeak{1, -law.pieces[2].dds};
    return law;
}

std::vector<SymbolicLaw> make_symbolic_laws() {
    return {make_symbolic_cubic_law(),     make_symbolic_quintic_law(),
            make_symbolic_septic_law(),    make_symbolic_asymmetric_law(),
            make_symbolic_cycloidal_law(), make_symbolic_trapezoid_law()};
}

}  // namespace robomech::symbolic
