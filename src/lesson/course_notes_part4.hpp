// SPDX-License-Identifier: MIT
// The course notes' Part 4 (trajectory planning) formulas, transcribed as printed next to the
// right ones, so a lesson can print each with its value and name the slips in one line. The
// right formula is evaluated here by hand, independently of the library; tests/lessons/
// course_notes_part4_test.cpp checks that it matches the library, that each slip really differs
// at its example and that each formula marked right agrees everywhere in its domain.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lesson/course_notes_formula.hpp"

namespace robomech {

// Which library quantity a printed formula gives (the test maps each to the library's value).
enum class Part4Quantity {
    LimitingDisplacement,           // S_lim (a = d, the notes' assumption)
    RampDisplacement,               // the distance of the ramp up, v_max²/(2a)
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

// A Part 4 formula is evaluated at an example of its own (the values are 1x1): it carries the
// example the lesson shows it at, and which library quantity it gives.
struct Part4Formula : CourseNotesFormula<Part4Example> {
    Part4Quantity quantity = Part4Quantity::LimitingDisplacement;
    Part4Example example;  // where the lesson shows it (inside the formula's domain)
};

// The trapezoid's S_lim and times, the triangle's peaks, the quintic's and the asymmetric law's.
std::vector<Part4Formula> course_notes_part4_formulas();

// The unit of a quantity's value, as a slip line prints it: " m", " s", " m/s²", ... or "".
std::string part4_unit(Part4Quantity quantity);

// The right formula of `quantity` worked by hand at `at` (the lesson checks the library with it).
double evaluate_part4_correct_value(Part4Quantity quantity, const Part4Example& at);

// Every Part 4 formula judged at its own example, with its unit and the example in words.
std::vector<EvaluatedFormula> evaluate_course_notes_part4();

// Prints one line per slip (printed and right value at the example), then names the formulas
// printed right; returns the formulas as JSON (print_course_notes).
nlohmann::json print_course_notes_part4();

}  // namespace robomech
