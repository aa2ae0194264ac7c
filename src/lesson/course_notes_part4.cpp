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

// The symbols the readings are written in: S = |DQ|, the limits v_max, a = a_max, d = d_max, and
// for the laws in time the duration T and the instant t. Positive, so √(S/a)·√a = √S.
struct Part4Symbols {
    GiNaC::possymbol S{"S"}, v{"v_max"}, a{"a"}, d{"d"}, T{"T"}, t{"t"};
};
const Part4Symbols& part4_symbols() {
    static const Part4Symbols symbols;
    return symbols;
}

// Gives the last formula added its two readings as expressions; `equal_rates` reads both with
// d = a (the notes' assumption, and this robot's).
void add_readings(std::vector<Part4Formula>& formulas, const GiNaC::ex& printed,
                  const GiNaC::ex& correct, bool equal_rates = false) {
    const Part4Symbols& x = part4_symbols();
    const GiNaC::exmap rates = equal_rates ? GiNaC::exmap{{x.d, x.a}} : GiNaC::exmap{};
    symbolic::ChainSymbols symbols;
    symbols.named = {x.S, x.v, x.a, x.d, x.T, x.t};
    const GiNaC::matrix p{{printed.subs(rates)}}, c{{correct.subs(rates)}};
    formulas.back().symbolic = [p, c, symbols] { return SymbolicReadings{p, c, symbols, {}}; };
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

// S_lim, the distance of one ramp (where the notes' derivation slips) and the minimum time T_i of
// the trapezoid's three cases.
void add_limiting_displacement_formulas(std::vector<Part4Formula>& formulas) {
    const Part4Symbols& x = part4_symbols();
    add(
        formulas, "limiting displacement S_lim", Part4Quantity::LimitingDisplacement,
        "S_lim = v_max²/a_max  (a = d)", "S_lim = v_max²/2·(1/a + 1/d)  (= v_max²/a at a = d)", "",
        equal_rates(0.0), [](const Example& e) { return e.v_max * e.v_max / e.a_max; },
        [](const Example& e) { return 0.5 * e.v_max * e.v_max * (1.0 / e.a_max + 1.0 / e.d_max); });
    add_readings(formulas, x.v * x.v / x.a, x.v * x.v / 2 * (1 / x.a + 1 / x.d), true);
    add(
        formulas, "one ramp's distance (S = ½at², v = at)", Part4Quantity::RampDisplacement,
        "S = v²/a  (\"from the two equations above\")", "S = v²/(2a)",
        "the two equations give v²/(2a), the ramp up alone; S_lim = v²/a holds because the ramp "
        "down adds v²/(2d) = v²/(2a)",
        equal_rates(1.0), [](const Example& e) { return e.v_max * e.v_max / e.a_max; },
        [](const Example& e) {
            const double t = e.v_max / e.a_max;
            return 0.5 * e.a_max * t * t;
        });
    add_readings(formulas, x.v * x.v / x.a, x.v * x.v / (2 * x.a));
}

void add_cruise_time_formulas(std::vector<Part4Formula>& formulas) {
    const Part4Symbols& x = part4_symbols();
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
    const GiNaC::ex t_a = x.v / x.a, t_d = x.v / x.d;
    add_readings(formulas, x.S / x.v + x.v / 2 * (1 / x.a + 1 / x.d),
                 t_a + (x.S - x.v * (t_a + t_d) / 2) / x.v + t_d);
    add(
        formulas, "case 1 time, a = d", Part4Quantity::CruiseTimeEqualRates,
        "T = S/v_max + v_max/a_max", "T = S/v_max + v_max/a_max", "", equal_rates(1.0),
        [](const Example& e) { return e.S / e.v_max + e.v_max / e.a_max; },
        [](const Example& e) {
            return 2.0 * e.v_max / e.a_max + (e.S - e.v_max * e.v_max / e.a_max) / e.v_max;
        });
    add_readings(formulas, x.S / x.v + x.v / x.a, 2 * x.v / x.a + (x.S - x.v * x.v / x.a) / x.v,
                 true);
}

void add_triangular_time_formulas(std::vector<Part4Formula>& formulas) {
    const Part4Symbols& x = part4_symbols();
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
    // Read at a = d, as the example is: the general difference is no shorter to read.
    add_readings(formulas, GiNaC::sqrt(x.a / x.d + x.d / x.a) * GiNaC::sqrt(2 * x.S / (x.a + x.d)),
                 GiNaC::sqrt(2 * x.S * (1 / x.a + 1 / x.d)), true);
    add(
        formulas, "case 2 time, a = d", Part4Quantity::TriangularTimeEqualRates,
        "T = 2·sqrt(S/a_max)", "T = 2·sqrt(S/a_max)", "", equal_rates(0.2),
        [](const Example& e) { return 2.0 * std::sqrt(e.S / e.a_max); },
        [](const Example& e) { return 2.0 * std::sqrt(e.S * e.a_max) / e.a_max; });
    add_readings(formulas, 2 * GiNaC::sqrt(x.S / x.a), GiNaC::sqrt(2 * x.S * (1 / x.a + 1 / x.d)),
                 true);
}

void add_borderline_time_formulas(std::vector<Part4Formula>& formulas) {
    const Part4Symbols& x = part4_symbols();
    add(
        formulas, "case 3 time (borderline)", Part4Quantity::BorderlineTime,
        "T = V_max·(1/A_a + 1/A_d)", "T = V_max·(1/A_a + 1/A_d)", "", unequal_rates(0.1875),
        [](const Example& e) { return e.v_max * (1.0 / e.a_max + 1.0 / e.d_max); },
        [](const Example& e) { return e.v_max / e.a_max + e.v_max / e.d_max; });
    add_readings(formulas, x.v * (1 / x.a + 1 / x.d), x.v / x.a + x.v / x.d);
    add(
        formulas, "case 3 time, a = d", Part4Quantity::BorderlineTimeEqualRates,
        "T = V_max·(2/A_max)", "T = V_max·(2/A_max)", "", equal_rates(0.25),
        [](const Example& e) { return e.v_max * 2.0 / e.a_max; },
        [](const Example& e) { return e.v_max / e.a_max + e.v_max / e.a_max; });
    add_readings(formulas, x.v * 2 / x.a, x.v / x.a + x.v / x.d, true);
}

std::vector<Part4Formula> trapezoid_time_formulas() {
    std::vector<Part4Formula> formulas;
    add_limiting_displacement_formulas(formulas);
    add_cruise_time_formulas(formulas);
    add_triangular_time_formulas(formulas);
    add_borderline_time_formulas(formulas);
    return formulas;
}

// What the triangular case reaches at its minimum time.
std::vector<Part4Formula> triangle_peak_formulas() {
    std::vector<Part4Formula> formulas;
    const Part4Symbols& x = part4_symbols();
    const double T_triangle = 2.0 * std::sqrt(0.2);  // case 2 minimum time of S = 0.2 m, a = d = 1
    add(
        formulas, "case 2 reached acceleration A_r", Part4Quantity::TriangularAcceleration,
        "A_r = 2·DQ/T_i²", "A_r = 4·DQ/T_i²  (= a_max at T_i)",
        "a triangle of duration T covers S = A·(T/2)², so A = 4S/T²; the printed value is half "
        "of a_max",
        equal_rates(0.2, T_triangle), [](const Example& e) { return 2.0 * e.S / (e.T * e.T); },
        [](const Example& e) { return 4.0 * e.S / (e.T * e.T); });
    add_readings(formulas, 2 * x.S / (x.T * x.T), 4 * x.S / (x.T * x.T));
    add(
        formulas, "case 2 reached velocity V_r", Part4Quantity::TriangularVelocity,
        "V_r = A_r·T_i/2  (with the printed A_r = 2·DQ/T_i²)", "V_r = A_r·T_i/2 = 2·DQ/T_i",
        "V_r = A_r·T_i/2 is right but inherits the printed A_r's missing factor 2",
        equal_rates(0.2, T_triangle),
        [](const Example& e) { return 2.0 * e.S / (e.T * e.T) * e.T / 2.0; },
        [](const Example& e) { return 2.0 * e.S / e.T; });
    add_readings(formulas, 2 * x.S / (x.T * x.T) * x.T / 2, 2 * x.S / x.T);

    return formulas;
}

// The quintic: the instant of its acceleration peak and its two minimum times.
void add_quintic_time_formulas(std::vector<Part4Formula>& formulas) {
    const Part4Symbols& x = part4_symbols();
    add(
        formulas, "quintic acceleration peak instant W", Part4Quantity::QuinticAccelerationInstant,
        "W = (360 − √43200)/760", "W = (360 − √43200)/720 = (3 − √3)/6",
        "the roots of 360W² − 360W + 60 = 0 are (360 ± √43200)/(2·360): 720, not 760",
        equal_rates(1.0), [](const Example&) { return quintic_w_printed(); },
        [](const Example&) { return quintic_w_correct(); });
    const GiNaC::ex root_43200 = GiNaC::sqrt(GiNaC::ex(43200));
    const GiNaC::ex W_printed = (360 - root_43200) / 760;
    const GiNaC::ex W_correct = (3 - GiNaC::sqrt(GiNaC::ex(3))) / 6;
    add_readings(formulas, W_printed, W_correct);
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
    const auto quintic_factor = [](const GiNaC::ex& W) {
        return 60 * W - 180 * pow(W, 2) + 120 * pow(W, 3);
    };
    add_readings(formulas, GiNaC::sqrt(x.S / x.a * quintic_factor(W_printed)),
                 GiNaC::sqrt(x.S / x.a * quintic_factor(W_correct)));
    add(
        formulas, "quintic T_iv", Part4Quantity::QuinticVelocityTime, "T_iv = 30·DQ/(16·V_max)",
        "T_iv = 15/8·DQ/V_max", "", equal_rates(1.0),
        [](const Example& e) { return 30.0 * e.S / (16.0 * e.v_max); },
        [](const Example& e) { return 1.875 * e.S / e.v_max; });
    add_readings(formulas, 30 * x.S / (16 * x.v), GiNaC::numeric(15, 8) * x.S / x.v);
}

// The quintic: q̇, q̈ and the jerk as functions of time.
void add_quintic_motion_formulas(std::vector<Part4Formula>& formulas) {
    const Part4Symbols& x = part4_symbols();
    const GiNaC::ex t = x.t, T = x.T, tau = x.t / x.T;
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
    add_readings(
        formulas,
        x.S / pow(T, 3) * (30 * pow(t, 2) - 60 / T * pow(t, 3) + 30 / pow(T, 2) * pow(t, 4)),
        x.S / T * 30 * pow(tau, 2) * pow(1 - tau, 2));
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
    add_readings(formulas,
                 x.S / pow(T, 3) * (60 * t - 180 / T * pow(t, 2) + 120 / pow(T, 2) * pow(t, 3)),
                 x.S / pow(T, 2) * 60 * tau * (1 - tau) * (1 - 2 * tau));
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
    add_readings(formulas, x.S / pow(T, 3) * (60 - 360 / T * t + 360 / pow(T, 2) * pow(t, 2)),
                 x.S / pow(T, 3) * 60 * (1 - 6 * tau + 6 * pow(tau, 2)));
}

// The quintic: the instant of its acceleration peak, its minimum times, q̇, q̈ and the jerk.
std::vector<Part4Formula> quintic_formulas() {
    std::vector<Part4Formula> formulas;
    add_quintic_time_formulas(formulas);
    add_quintic_motion_formulas(formulas);
    return formulas;
}

// The asymmetric law (fast start, gentle stop): the same quantities as the quintic's — first
// the instant of its acceleration peak and the two minimum times.
void add_asymmetric_time_formulas(std::vector<Part4Formula>& formulas) {
    const Part4Symbols& x = part4_symbols();
    add(
        formulas, "asymmetric acceleration peak W_a = √τ_a",
        Part4Quantity::AsymmetricAccelerationInstant, "W_a = (630 − √58212)/1008",
        "√τ_a = (15 − √33)/24", "", equal_rates(1.0),
        [](const Example&) { return asymmetric_w_a(); },
        [](const Example&) { return (15.0 - std::sqrt(33.0)) / 24.0; });
    const GiNaC::ex W_a = (630 - GiNaC::sqrt(GiNaC::ex(58212))) / 1008;
    const GiNaC::ex r = (15 - GiNaC::sqrt(GiNaC::ex(33))) / 24;
    add_readings(formulas, W_a, r);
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
    add_readings(
        formulas,
        GiNaC::sqrt(x.S / x.a * (168 * pow(W_a, 2) - 420 * pow(W_a, 3) + 252 * pow(W_a, 4))),
        GiNaC::sqrt(84 * pow(r, 2) * (1 - r) * (2 - 3 * r) * x.S / x.a));
    add(
        formulas, "asymmetric T_iv", Part4Quantity::AsymmetricVelocityTime,
        "T_iv = DQ/V_max·(84W_i⁴ − 168W_i⁵ + 84W_i⁶)  (W_i not defined; it must be √τ_v = 2/3)",
        "T_iv = 1344/729·DQ/V_max  (peak at τ = 4/9)", "", equal_rates(1.0),
        [](const Example& e) { return e.S / e.v_max * asymmetric_velocity_factor(2.0 / 3.0); },
        [](const Example& e) { return 1344.0 / 729.0 * e.S / e.v_max; });
    const GiNaC::ex W_i = GiNaC::numeric(2, 3);
    add_readings(formulas, x.S / x.v * (84 * pow(W_i, 4) - 168 * pow(W_i, 5) + 84 * pow(W_i, 6)),
                 GiNaC::numeric(1344, 729) * x.S / x.v);
}

// Then the law's rates: q̇, q̈ and the jerk along the motion.
void add_asymmetric_motion_formulas(std::vector<Part4Formula>& formulas) {
    const Part4Symbols& x = part4_symbols();
    const GiNaC::ex t = x.t, T = x.T, tau = x.t / x.T;
    const GiNaC::ex half = GiNaC::numeric(1, 2);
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
    add_readings(
        formulas,
        x.S / pow(T, 3) * (84 * pow(t, 2) - 168 / sqrt(T) * pow(t, 5 * half) + 84 / T * pow(t, 3)),
        x.S / T * 84 * pow(tau, 2) * pow(1 - sqrt(tau), 2));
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
    add_readings(
        formulas,
        x.S / pow(T, 3) * (168 * t - 420 / sqrt(T) * pow(t, 3 * half) + 252 / T * pow(t, 2)),
        x.S / pow(T, 2) * 84 * tau * (1 - sqrt(tau)) * (2 - 3 * sqrt(tau)));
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
    add_readings(formulas, x.S / pow(T, 3) * (168 - 630 / sqrt(T) * sqrt(t) + 504 / T * t),
                 x.S / pow(T, 3) * 42 * (4 - 15 * sqrt(tau) + 12 * tau));
}

std::vector<Part4Formula> asymmetric_formulas() {
    std::vector<Part4Formula> formulas;
    add_asymmetric_time_formulas(formulas);
    add_asymmetric_motion_formulas(formulas);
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
        case Part4Quantity::RampDisplacement:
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
