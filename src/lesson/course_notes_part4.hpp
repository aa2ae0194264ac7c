// SPDX-License-Identifier: MIT
// The course notes' Part 4 (trajectory planning) formulas, transcribed as printed next to the
// right ones, so a lesson can print each with its value and name the slips in one line. The
// right formula is evaluated here by hand, independently of the library; tests/trajectory/
// course_notes_part4_test.cpp checks that it matches the library, that each slip really differs
// at its example and that each formula marked right agrees everywhere in its domain.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace robomech {

// Which library quantity a printed formula gives (the test maps each to the library's value).
enum class Part4Quantity {
    LimitingDisplacement,           // S_lim
    CruiseTime,                     // trapezoid case 1, T_i (S > S_lim)
    CruiseTimeEqualRates,           //   the same with a = d
    TriangularTime,                 // case 2, T_i (S < S_lim)
    TriangularTimeEqualRates,       //   the same with a = d
    BorderlineTime,                 // case 3, T_i (S = S_lim)
    BorderlineTimeEqualRates,       //   the same with a = d
    TriangularAcceleration,         // case 2, A_r at T_i (a = d)
    TriangularVelocity,             // case 2, V_r at T_i (a = d)
    QuinticAccelerationInstant,     // τ of the quintic's acceleration peak (the notes' W)
    QuinticAccelerationTime,        // quintic T_ia
    QuinticVelocityTime,            // quintic T_iv
    QuinticVelocity,                // quintic q̇(t), equation (1)
    QuinticAcceleration,            // quintic q̈(t), equation (2)
    QuinticJerk,                    // quintic jerk(t), equation (3)
    AsymmetricAccelerationInstant,  // √τ of the asymmetric acceleration peak (the notes' W_a)
    AsymmetricAccelerationTime,     // asymmetric T_ia
    AsymmetricVelocityTime,         // asymmetric T_iv
    AsymmetricVelocity,             // asymmetric q̇(t), equation (1)
    AsymmetricAcceleration,         // asymmetric q̈(t), equation (2)
    AsymmetricJerk,                 // asymmetric jerk(t), equation (3)
};

// Where a formula is evaluated: S = |DQ| (rad or m), the limits, a duration T and a time t (s).
struct Part4Example {
    double S = 0.0;
    double v_max = 0.0;
    double a_max = 0.0;
    double d_max = 0.0;
    double T = 0.0;
    double t = 0.0;
};

struct PrintedFormula {
    std::string name;  // "case 2 time (triangular)"
    Part4Quantity quantity;
    std::string printed;   // as printed, in plain UTF-8
    std::string correct;   // the right formula
    std::string slip;      // what is wrong, in one line; empty when the printed formula is right
    Part4Example example;  // where the lesson shows it (inside the formula's domain)
    std::function<double(const Part4Example&)> printed_value;
    std::function<double(const Part4Example&)> correct_value;
};

std::vector<PrintedFormula> course_notes_part4_formulas();

}  // namespace robomech
