// SPDX-License-Identifier: MIT
#include "lesson/course_notes_part4.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "lesson/course_notes_report.hpp"

namespace robomech {
namespace {

using Example = Part4Example;

// Course robot joint 2 (0.5 m/s, 1 m/s², a = d), and the same joint with d_max = 2 a_max for
// the formulas that keep a and d apart.
Example equal_rates(double S, double T = 0.0, double t = 0.0) { return {S, 0.5, 1.0, 1.0, T, t}; }
Example unequal_rates(double S) { return {S, 0.5, 1.0, 2.0, 0.0, 0.0}; }

double quintic_w_printed() { return (360.0 - std::sqrt(43200.0)) / 760.0; }
double quintic_w_correct() { return (3.0 - std::sqrt(3.0)) / 6.0; }
double quintic_acceleration_factor(double W) {
    return 60.0 * W - 180.0 * W * W + 120.0 * W * W * W;
}

double asymmetric_w_a() { return (630.0 - std::sqrt(58212.0)) / 1008.0; }
double asymmetric_acceleration_factor(double W) {
    return 168.0 * W * W - 420.0 * W * W * W + 252.0 * W * W * W * W;
}
double asymmetric_velocity_factor(double W) {
    return 84.0 * std::pow(W, 4) - 168.0 * std::pow(W, 5) + 84.0 * std::pow(W, 6);
}

using ScalarOf = std::function<double(const Example&)>;

// One row of the table: the scalar evaluators are read as 1x1 values.
void add(std::vector<Part4Formula>& formulas, std::string name, Part4Quantity quantity,
         std::string printed, std::string correct, std::string slip, Example example,
         ScalarOf printed_value, ScalarOf correct_value) {
    const auto as_value = [](ScalarOf scalar) {
        return [scalar](const Example& e) -> Eigen::MatrixXd {
            return Eigen::MatrixXd::Constant(1, 1, scalar(e));
        };
    };
    Part4Formula f;
    f.name = std::move(name);
    f.printed = std::move(printed);
    f.correct = std::move(correct);
    f.slip = std::move(slip);
    f.printed_value = as_value(std::move(printed_value));
    f.correct_value = as_value(std::move(correct_value));
    f.quantity = quantity;
    f.example = example;
    formulas.push_back(std::move(f));
}

// S_lim and the minimum time T_i of the trapezoid's three cases.
std::vector<Part4Formula> trapezoid_time_formulas() {
    std::vector<Part4Formula> formulas;
    add(
        formulas, "limiting displacement S_lim", Part4Quantity::LimitingDisplacement,
        "S_lim = v_max²/a_max  (\"from S = ½at², v = at\")", "S_lim = v_max²/2·(1/a + 1/d)",
        "ignores d: each ramp covers v²/(2·its rate), so S = ½at² with v = at gives v²/(2a) per "
        "ramp; v²/a is right only when a = d",
        unequal_rates(0.0), [](const Example& e) { return e.v_max * e.v_max / e.a_max; },
        [](const Example& e) { return 0.5 * e.v_max * e.v_max * (1.0 / e.a_max + 1.0 / e.d_max); });
    add(
        formulas, "case 1 time (v_max reached)", Part4Quantity::CruiseTime,
        "T = S/v_max + ½·v_max·(1/a + 1/d)", "T = S/v_max + ½·v_max·(1/a + 1/d)", "",
        unequal_rates(1.0),
        [](const Example& e) {
            return e.S / e.v_max + 0.5 * e.v_max * (1.0 / e.a_max + 1.0 / e.d_max);
        },
        [](const Example& e) {
            const double t_a = e.v_max / e.a_max, t_d = e.v_max / e.d_max;
            const double cruise = (e.S - 0.5 * e.v_max * (t_a + t_d)) / e.v_max;
            return t_a + cruise + t_d;
        });
    add(
        formulas, "case 1 time, a = d", Part4Quantity::CruiseTimeEqualRates,
        "T = S/v_max + v_max/a_max", "T = S/v_max + v_max/a_max", "", equal_rates(1.0),
        [](const Example& e) { return e.S / e.v_max + e.v_max / e.a_max; },
        [](const Example& e) {
            return 2.0 * e.v_max / e.a_max + (e.S - e.v_max * e.v_max / e.a_max) / e.v_max;
        });
    add(
        formulas, "case 2 time (triangular)", Part4Quantity::TriangularTime,
        "T = sqrt(a/d + d/a)·sqrt(2S/(a + d))",
        "T = sqrt(2S·(1/a + 1/d))  (= 2·sqrt(S/a) at a = d)",
        "(a² + d²) stands where (a + d)² belongs: at a = d it gives sqrt(2S/a), not the notes' own "
        "2·sqrt(S/a)",
        equal_rates(0.2),
        [](const Example& e) {
            return std::sqrt(e.a_max / e.d_max + e.d_max / e.a_max) *
                   std::sqrt(2.0 * e.S / (e.a_max + e.d_max));
        },
        [](const Example& e) {
            const double V = std::sqrt(2.0 * e.S / (1.0 / e.a_max + 1.0 / e.d_max));
            return V / e.a_max + V / e.d_max;
        });
    add(
        formulas, "case 2 time, a = d", Part4Quantity::TriangularTimeEqualRates,
        "T = 2·sqrt(S/a_max)", "T = 2·sqrt(S/a_max)", "", equal_rates(0.2),
        [](const Example& e) { return 2.0 * std::sqrt(e.S / e.a_max); },
        [](const Example& e) { return 2.0 * std::sqrt(e.S * e.a_max) / e.a_max; });
    add(
        formulas, "case 3 time (borderline)", Part4Quantity::BorderlineTime,
        "T = V_max·(1/A_a + 1/A_d)", "T = V_max·(1/A_a + 1/A_d)", "", unequal_rates(0.1875),
        [](const Example& e) { return e.v_max * (1.0 / e.a_max + 1.0 / e.d_max); },
        [](const Example& e) { return e.v_max / e.a_max + e.v_max / e.d_max; });
    add(
        formulas, "case 3 time, a = d", Part4Quantity::BorderlineTimeEqualRates,
        "T = V_max·(2/A_max)", "T = V_max·(2/A_max)", "", equal_rates(0.25),
        [](const Example& e) { return e.v_max * 2.0 / e.a_max; },
        [](const Example& e) { return e.v_max / e.a_max + e.v_max / e.a_max; });
    return formulas;
}

// What the triangular case reaches at its minimum time.
std::vector<Part4Formula> triangle_peak_formulas() {
    std::vector<Part4Formula> formulas;
    const double T_triangle = 2.0 * std::sqrt(0.2);  // case 2 minimum time of S = 0.2 m, a = d = 1
    add(
        formulas, "case 2 reached acceleration A_r", Part4Quantity::TriangularAcceleration,
        "A_r = 2·DQ/T_i²", "A_r = 4·DQ/T_i²  (= a_max at T_i)",
        "a triangle of duration T covers S = A·(T/2)², so A = 4S/T²; the printed value is half "
        "of a_max",
        equal_rates(0.2, T_triangle), [](const Example& e) { return 2.0 * e.S / (e.T * e.T); },
        [](const Example& e) { return 4.0 * e.S / (e.T * e.T); });
    add(
        formulas, "case 2 reached velocity V_r", Part4Quantity::TriangularVelocity,
        "V_r = A_r·T_i/2  (with the printed A_r = 2·DQ/T_i²)", "V_r = A_r·T_i/2 = 2·DQ/T_i",
        "V_r = A_r·T_i/2 is right but inherits the printed A_r's missing factor 2",
        equal_rates(0.2, T_triangle),
        [](const Example& e) { return 2.0 * e.S / (e.T * e.T) * e.T / 2.0; },
        [](const Example& e) { return 2.0 * e.S / e.T; });

    return formulas;
}

// The quintic: the instant of its acceleration peak, its minimum times, q̇, q̈ and the jerk.
std::vector<Part4Formula> quintic_formulas() {
    std::vector<Part4Formula> formulas;
    add(
        formulas, "quintic acceleration peak instant W", Part4Quantity::QuinticAccelerationInstant,
        "W = (360 − √43200)/760", "W = (360 − √43200)/720 = (3 − √3)/6",
        "the roots of 360W² − 360W + 60 = 0 are (360 ± √43200)/(2·360): 720, not 760",
        equal_rates(1.0), [](const Example&) { return quintic_w_printed(); },
        [](const Example&) { return quintic_w_correct(); });
    add(
        formulas, "quintic T_ia", Part4Quantity::QuinticAccelerationTime,
        "T_ia = sqrt(DQ/A_max·(60W − 180W² + 120W³)), W = (360 − √43200)/760",
        "T_ia = sqrt(10/√3·DQ/A_max)",
        "with the printed W the time is 0.11 % short, so q̈ peaks 0.23 % above a_max",
        equal_rates(1.0),
        [](const Example& e) {
            return std::sqrt(e.S / e.a_max * quintic_acceleration_factor(quintic_w_printed()));
        },
        [](const Example& e) { return std::sqrt(10.0 / std::sqrt(3.0) * e.S / e.a_max); });
    add(
        formulas, "quintic T_iv", Part4Quantity::QuinticVelocityTime, "T_iv = 30·DQ/(16·V_max)",
        "T_iv = 15/8·DQ/V_max", "", equal_rates(1.0),
        [](const Example& e) { return 30.0 * e.S / (16.0 * e.v_max); },
        [](const Example& e) { return 1.875 * e.S / e.v_max; });
    add(
        formulas, "quintic q̇(t), (1)", Part4Quantity::QuinticVelocity,
        "q̇ = DQ/T³·(30t² − 60/T·t³ + 30/T²·t⁴)", "q̇ = DQ/T·30τ²(1 − τ)²", "",
        equal_rates(1.0, 4.0, 1.3),
        [](const Example& e) {
            const double T = e.T, t = e.t;
            return e.S / (T * T * T) *
                   (30.0 * t * t - 60.0 / T * t * t * t + 30.0 / (T * T) * t * t * t * t);
        },
        [](const Example& e) {
            const double tau = e.t / e.T;
            return e.S / e.T * 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
        });
    add(
        formulas, "quintic q̈(t), (2)", Part4Quantity::QuinticAcceleration,
        "q̈ = DQ/T³·(60t − 180/T·t² + 120/T²·t³)", "q̈ = DQ/T²·60τ(1 − τ)(1 − 2τ)", "",
        equal_rates(1.0, 4.0, 1.3),
        [](const Example& e) {
            const double T = e.T, t = e.t;
            return e.S / (T * T * T) * (60.0 * t - 180.0 / T * t * t + 120.0 / (T * T) * t * t * t);
        },
        [](const Example& e) {
            const double tau = e.t / e.T;
            return e.S / (e.T * e.T) * 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau);
        });
    add(
        formulas, "quintic jerk(t), (3)", Part4Quantity::QuinticJerk,
        "jerk = DQ/T³·(60 − 360/T·t + 360/T²·t²)", "jerk = DQ/T³·60(1 − 6τ + 6τ²)", "",
        equal_rates(1.0, 4.0, 1.3),
        [](const Example& e) {
            const double T = e.T, t = e.t;
            return e.S / (T * T * T) * (60.0 - 360.0 / T * t + 360.0 / (T * T) * t * t);
        },
        [](const Example& e) {
            const double tau = e.t / e.T;
            return e.S / (e.T * e.T * e.T) * 60.0 * (1.0 - 6.0 * tau + 6.0 * tau * tau);
        });

    return formulas;
}

// The asymmetric law (fast start, gentle stop): the same quantities as the quintic's.
std::vector<Part4Formula> asymmetric_formulas() {
    std::vector<Part4Formula> formulas;
    add(
        formulas, "asymmetric acceleration peak W_a = √τ_a",
        Part4Quantity::AsymmetricAccelerationInstant, "W_a = (630 − √58212)/1008",
        "√τ_a = (15 − √33)/24", "", equal_rates(1.0),
        [](const Example&) { return asymmetric_w_a(); },
        [](const Example&) { return (15.0 - std::sqrt(33.0)) / 24.0; });
    add(
        formulas, "asymmetric T_ia", Part4Quantity::AsymmetricAccelerationTime,
        "T_ia = sqrt(DQ/A_max·(168W_a² − 420W_a³ + 252W_a⁴))",
        "T_ia = sqrt(84r²(1 − r)(2 − 3r)·DQ/A_max), r = (15 − √33)/24", "", equal_rates(1.0),
        [](const Example& e) {
            return std::sqrt(e.S / e.a_max * asymmetric_acceleration_factor(asymmetric_w_a()));
        },
        [](const Example& e) {
            const double r = (15.0 - std::sqrt(33.0)) / 24.0;
            return std::sqrt(84.0 * r * r * (1.0 - r) * (2.0 - 3.0 * r) * e.S / e.a_max);
        });
    add(
        formulas, "asymmetric T_iv", Part4Quantity::AsymmetricVelocityTime,
        "T_iv = DQ/V_max·(84W_i⁴ − 168W_i⁵ + 84W_i⁶)  (W_i not defined; it must be √τ_v = 2/3)",
        "T_iv = 1344/729·DQ/V_max  (peak at τ = 4/9)", "", equal_rates(1.0),
        [](const Example& e) { return e.S / e.v_max * asymmetric_velocity_factor(2.0 / 3.0); },
        [](const Example& e) { return 1344.0 / 729.0 * e.S / e.v_max; });
    add(
        formulas, "asymmetric q̇(t), (1)", Part4Quantity::AsymmetricVelocity,
        "q̇ = DQ/T³·(84t² − 168/√T·t^(5/2) + 84/T·t³)", "q̇ = DQ/T·84τ²(1 − √τ)²", "",
        equal_rates(1.0, 4.0, 1.3),
        [](const Example& e) {
            const double T = e.T, t = e.t;
            return e.S / (T * T * T) *
                   (84.0 * t * t - 168.0 / std::sqrt(T) * std::pow(t, 2.5) + 84.0 / T * t * t * t);
        },
        [](const Example& e) {
            const double tau = e.t / e.T, r = std::sqrt(tau);
            return e.S / e.T * 84.0 * tau * tau * (1.0 - r) * (1.0 - r);
        });
    add(
        formulas, "asymmetric q̈(t), (2)", Part4Quantity::AsymmetricAcceleration,
        "q̈ = DQ/T³·(168t − 420/√T·t^(3/2) + 252/T·t²)", "q̈ = DQ/T²·84τ(1 − √τ)(2 − 3√τ)", "",
        equal_rates(1.0, 4.0, 1.3),
        [](const Example& e) {
            const double T = e.T, t = e.t;
            return e.S / (T * T * T) *
                   (168.0 * t - 420.0 / std::sqrt(T) * std::pow(t, 1.5) + 252.0 / T * t * t);
        },
        [](const Example& e) {
            const double tau = e.t / e.T, r = std::sqrt(tau);
            return e.S / (e.T * e.T) * 84.0 * tau * (1.0 - r) * (2.0 - 3.0 * r);
        });
    add(
        formulas, "asymmetric jerk(t), (3)", Part4Quantity::AsymmetricJerk,
        "jerk = DQ/T³·(168 − 630/√T·t^(1/2) + 504/T·t)", "jerk = DQ/T³·42(4 − 15√τ + 12τ)", "",
        equal_rates(1.0, 4.0, 1.3),
        [](const Example& e) {
            const double T = e.T, t = e.t;
            return e.S / (T * T * T) *
                   (168.0 - 630.0 / std::sqrt(T) * std::sqrt(t) + 504.0 / T * t);
        },
        [](const Example& e) {
            const double tau = e.t / e.T;
            return e.S / (e.T * e.T * e.T) * 42.0 * (4.0 - 15.0 * std::sqrt(tau) + 12.0 * tau);
        });
    return formulas;
}

}  // namespace

std::vector<Part4Formula> course_notes_part4_formulas() {
    std::vector<Part4Formula> formulas;
    for (auto topic :
         {trapezoid_time_formulas, triangle_peak_formulas, quintic_formulas, asymmetric_formulas})
        for (Part4Formula& f : topic()) formulas.push_back(std::move(f));
    return formulas;
}

std::string part4_unit(Part4Quantity quantity) {
    switch (quantity) {
        case Part4Quantity::LimitingDisplacement:
            return " m";
        case Part4Quantity::TriangularAcceleration:
        case Part4Quantity::QuinticAcceleration:
        case Part4Quantity::AsymmetricAcceleration:
            return " m/s²";
        case Part4Quantity::TriangularVelocity:
        case Part4Quantity::QuinticVelocity:
        case Part4Quantity::AsymmetricVelocity:
            return " m/s";
        case Part4Quantity::QuinticJerk:
        case Part4Quantity::AsymmetricJerk:
            return " m/s³";
        case Part4Quantity::QuinticAccelerationInstant:
        case Part4Quantity::AsymmetricAccelerationInstant:
            return "";
        default:
            return " s";
    }
}

double evaluate_part4_correct_value(Part4Quantity quantity, const Part4Example& at) {
    for (const Part4Formula& f : course_notes_part4_formulas())
        if (f.quantity == quantity) return f.correct_value(at)(0, 0);
    throw std::logic_error("course_notes_part4_formulas: a quantity has no formula");
}

std::vector<EvaluatedFormula> evaluate_course_notes_part4() {
    std::vector<EvaluatedFormula> evaluated;
    for (const Part4Formula& f : course_notes_part4_formulas()) {
        EvaluatedFormula e = evaluate_course_notes_formula(f, f.example);
        const Example& x = f.example;
        e.unit = part4_unit(f.quantity);
        e.where = fmt::format("{}v_max = {:g} m/s, a = {:g} m/s², d = {:g} m/s²{}",
                              x.S > 0.0 ? fmt::format("S = {:g} m, ", x.S) : "", x.v_max, x.a_max,
                              x.d_max, x.T > 0.0 ? fmt::format(", T_i = {:.4f} s", x.T) : "");
        evaluated.push_back(e);
    }
    return evaluated;
}

nlohmann::json print_course_notes_part4() {
    const CourseNotesLayout layout{4, false, SlipLineDetail::BothValues, "",
                                   "Checked and right (each agrees with the library across its "
                                   "domain)"};
    return print_course_notes(layout, evaluate_course_notes_part4());
}

}  // namespace robomech
