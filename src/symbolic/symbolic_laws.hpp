// SPDX-License-Identifier: MIT
// The motion laws s(τ), τ = t/T, of trajectory/ as expressions (GiNaC), derived from what defines
// them rather than copied from the numeric code:
//   cubic, quintic, septic   the polynomial of least degree meeting its boundary conditions
//                            (s, s' [, s'', s'''] given at τ = 0 and 1), solved by lsolve
//   asymmetric               the notes' powers τ³, τ^(7/2), τ⁴ (s, s', s'' vanish at τ = 0 by
//                            their choice), the coefficients fixed by s(1) = 1, s'(1) = s''(1) = 0
//   cycloidal                its definition, τ − sin(2πτ)/(2π)
//   trapezoid                s'' piecewise constant (A, 0, −D on [0, τ_a], [τ_a, 1 − τ_d],
//                            [1 − τ_d, 1]), integrated with s and s' continuous, A and D solved
//                            from s(1) = 1, s'(1) = 0
// The peaks c_v = max s', c_a = max s'', c_d = max −s'' come from the derivative set to zero
// (roots of s'' and s''' found by factoring; for the asymmetric law in r = √τ), compared with the
// ends. The cycloidal law's peaks are where its sine and cosine vanish: that is the definition.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace robomech::symbolic {

// One piece of a law: s and its derivatives in τ on [tau_begin, tau_end].
struct LawPiece {
    GiNaC::ex tau_begin, tau_end;
    GiNaC::ex s, ds, dds, ddds;
};

// A peak of a law: its value and the τ where it is reached.
struct LawPeak {
    GiNaC::ex tau, value;
};

struct SymbolicLaw {
    std::string name;              // "quintic", ...
    std::vector<LawPiece> pieces;  // one for the smooth laws, in τ order
    LawPeak velocity;              // c_v = max s'
    LawPeak acceleration;          // c_a = max s''
    LawPeak deceleration;          // c_d = max −s''
};

// τ, the variable of every law (a positive symbol, so √τ·√τ = τ).
const GiNaC::possymbol& law_tau();
// τ_a = t_a/T and τ_d = t_d/T, the trapezoid's ramps as fractions of T.
const GiNaC::possymbol& law_tau_a();
const GiNaC::possymbol& law_tau_d();

SymbolicLaw make_symbolic_cubic_law();
SymbolicLaw make_symbolic_quintic_law();
SymbolicLaw make_symbolic_septic_law();
SymbolicLaw make_symbolic_asymmetric_law();
SymbolicLaw make_symbolic_cycloidal_law();
// The trapezoid in τ_a and τ_d (its peaks: the cruise velocity and the ramps' rates).
SymbolicLaw make_symbolic_trapezoid_law();

// Every law above, the smooth ones first.
std::vector<SymbolicLaw> make_symbolic_laws();

}  // namespace robomech::symbolic
