// SPDX-License-Identifier: MIT
// The notes' Part 5 formulas on many random states of the course robot: every formula printed
// right agrees with the library to round-off, every printed slip differs at every state.
#include "lesson/course_notes_part5.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>

#include "dynamics/energy.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "io/robot_file.hpp"
#include "lesson/course_notes_report.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/symbolic_dynamics.hpp"

using namespace robomech;

TEST_CASE("Course notes Part 5 (dynamics): right formulas agree, slips differ", "[course_notes]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(5150);
    const auto formulas = course_notes_part5_dynamics(robot);
    REQUIRE(formulas.size() == 13);
    int slips = 0;
    for (const CourseNotesFormula<Part5State>& f : formulas) {
        CAPTURE(f.name, f.slip);
        if (!f.slip.empty()) ++slips;
        if (!f.printed_value) {
            CHECK_FALSE(f.slip.empty());  // a wording slip has nothing to evaluate
            continue;
        }
        double smallest = 1e300, largest_relative = 0.0;
        for (int k = 0; k < 100; ++k) {
            const Part5State s =
                make_part5_state(robot, random.configuration(robot), random.velocities(robot),
                                 random.accelerations(robot));
            const Eigen::MatrixXd correct = f.correct_value(s);
            const double gap = (f.printed_value(s) - correct).cwiseAbs().maxCoeff();
            smallest = std::min(smallest, gap);
            largest_relative =
                std::max(largest_relative, gap / std::max(1.0, correct.cwiseAbs().maxCoeff()));
        }
        if (f.slip.empty())
            CHECK(largest_relative < robomech::kDynamicsTol);
        else
            CHECK(smallest > 1e-6);
    }
    CHECK(slips == 8);
}

TEST_CASE("Course notes Part 5: the evaluation flags exactly the slips that show",
          "[course_notes]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(77);
    const Part5State s = make_part5_state(robot, random.configuration(robot),
                                          random.velocities(robot), random.accelerations(robot));
    const auto formulas = course_notes_part5_dynamics(robot);
    const std::vector<EvaluatedFormula> evaluated = evaluate_course_notes(formulas, s);
    REQUIRE(evaluated.size() == formulas.size());
    for (const EvaluatedFormula& e : evaluated) {
        CAPTURE(e.name);
        CHECK(e.agrees == e.slip.empty());
    }
}

namespace {

const CourseNotesFormula<Part5State>& formula_named(
    const std::vector<CourseNotesFormula<Part5State>>& formulas, const std::string& name) {
    for (const CourseNotesFormula<Part5State>& f : formulas)
        if (f.name == name) return f;
    FAIL("no Part 5 formula named " << name);
    return formulas.front();
}

// Each symbol of e that `values` names (m1, xG1, qd1, ...) given its value: the readings make
// their own symbols, equal to the test's by name only.
GiNaC::exmap values_by_name(const GiNaC::ex& e, const std::map<std::string, double>& values) {
    GiNaC::exmap by_symbol;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) {
            const auto found = values.find(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
            if (found != values.end()) by_symbol[*it] = found->second;
        }
    return by_symbol;
}

}  // namespace

TEST_CASE("Course notes Part 5: the pseudo-inertia's two slips show symbol by symbol",
          "[course_notes]") {
    const auto formulas = course_notes_part5_dynamics(load_default_robot());
    const CourseNotesFormula<Part5State>& f =
        formula_named(formulas, "pseudo-inertia from the inertia tensor");
    REQUIRE(f.symbolic);
    // Izz printed as Ixx's formula: (-Jxx+Jyy+Jzz)/2 - (Jxx+Jyy-Jzz)/2; Ixz = -Jzz for -Jxz.
    CHECK(compare_symbolically(f.symbolic()) ==
          std::vector<std::string>{"(1,3): Jxz - Jzz", "(3,1): Jxz - Jzz", "(3,3): -Jxx + Jzz"});
}

TEST_CASE("Course notes Part 5: the printed F's velocity sign costs 2c, held to the numbers",
          "[course_notes]") {
    const Robot robot = load_default_robot();
    const auto formulas = course_notes_part5_dynamics(robot);
    const CourseNotesFormula<Part5State>& f = formula_named(formulas, "the F vector");
    REQUIRE(f.symbolic);
    const SymbolicReadings readings = f.symbolic();
    REQUIRE(compare_symbolically(readings).size() == 3);
    test::RandomStates random(515);
    for (int k = 0; k < 20; ++k) {
        const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
        std::map<std::string, double> rates;
        for (int i = 0; i < robot.dof(); ++i) rates["qd" + std::to_string(i + 1)] = qd[i];
        // c = F at rest - F moving (the numeric matrix method).
        const Eigen::VectorXd c =
            compute_joint_space_dynamics(robot, q, Eigen::VectorXd::Zero(robot.dof())).F -
            compute_joint_space_dynamics(robot, q, qd).F;
        for (unsigned r = 0; r < 3; ++r) {
            const GiNaC::ex gap = readings.printed(r, 0) - readings.correct(r, 0);
            CAPTURE(k, r);
            CHECK(symbolic::evaluate(gap, readings.symbols, q, values_by_name(gap, rates)) ==
                  Approx(2.0 * c[r]).margin(kDynamicsTol * std::max(1.0, std::abs(c[r]))));
        }
    }
}

TEST_CASE("Course notes Part 5: the summary's kinetic energy is -E, so printed - correct = -2E",
          "[course_notes]") {
    const Robot robot = load_default_robot();
    const auto formulas = course_notes_part5_dynamics(robot);
    const CourseNotesFormula<Part5State>& f = formula_named(formulas, "kinetic energy (summary)");
    REQUIRE(f.symbolic);
    const SymbolicReadings readings = f.symbolic();
    REQUIRE(compare_symbolically(readings).size() == 1);
    const symbolic::NamedPseudoInertia named = symbolic::make_named_pseudo_inertia("1");
    std::map<std::string, double> values;
    for (const auto& [symbol, value] : named.values_of(make_link_inertia(robot, 1)))
        values[GiNaC::ex_to<GiNaC::symbol>(symbol).get_name()] =
            GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(value)).to_double();
    test::RandomStates random(516);
    for (int k = 0; k < 20; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        Eigen::VectorXd qd = Eigen::VectorXd::Zero(robot.dof());
        qd[0] = random.velocities(robot)[0];  // link 1 moves with joint 1 alone
        values["qd1"] = qd[0];
        const Part5State s = make_part5_state(robot, q, qd, Eigen::VectorXd::Zero(robot.dof()));
        const double E1 = compute_energy(robot, s.velocities, s.J_0).kinetic[0];
        const GiNaC::ex gap = readings.printed(0, 0) - readings.correct(0, 0);
        CAPTURE(k);
        CHECK(symbolic::evaluate(gap, readings.symbols, q, values_by_name(gap, values)) ==
              Approx(-2.0 * E1).margin(kDynamicsTol * std::max(1.0, E1)));
    }
}

namespace {

// printed - correct of a reading, evaluated entry by entry at q with the named values.
Eigen::MatrixXd evaluate_gap(const SymbolicReadings& readings, const Eigen::VectorXd& q,
                             const std::map<std::string, double>& values) {
    Eigen::MatrixXd gap(readings.printed.rows(), readings.printed.cols());
    for (unsigned r = 0; r < readings.printed.rows(); ++r)
        for (unsigned c = 0; c < readings.printed.cols(); ++c) {
            const GiNaC::ex e = readings.printed(r, c) - readings.correct(r, c);
            gap(r, c) = symbolic::evaluate(e, readings.symbols, q, values_by_name(e, values));
        }
    return gap;
}

// Link k's named inertia symbols (m2, xG2, ...) with the robot's numbers.
std::map<std::string, double> named_inertia_values(const Robot& robot, int k) {
    std::map<std::string, double> values;
    const symbolic::NamedPseudoInertia named =
        symbolic::make_named_pseudo_inertia(std::to_string(k));
    for (const auto& [symbol, value] : named.values_of(make_link_inertia(robot, k)))
        values[GiNaC::ex_to<GiNaC::symbol>(symbol).get_name()] =
            GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(value)).to_double();
    return values;
}

Eigen::Matrix4d skew_of(const Eigen::Matrix4d& A) { return A - A.transpose(); }

}  // namespace

TEST_CASE(
    "Course notes Part 5: the weight's sign, gravity's frame change and the first mass "
    "matrix, symbol by symbol and held to the numbers",
    "[course_notes]") {
    const Robot robot = load_default_robot();
    const auto formulas = course_notes_part5_dynamics(robot);
    const SymbolicReadings weight = formula_named(formulas, "the weight in the summary").symbolic();
    const SymbolicReadings gravity =
        formula_named(formulas, "gravity's acceleration matrix").symbolic();
    const SymbolicReadings mass =
        formula_named(formulas, "mass matrix (first printing)").symbolic();
    CHECK_FALSE(compare_symbolically(weight).empty());
    CHECK_FALSE(compare_symbolically(gravity).empty());
    CHECK_FALSE(compare_symbolically(mass).empty());
    // The equivalent inertias, labels swapped; the right ones are the arm's M's diagonal
    // (checked at the random states below: each reading has symbols of its own).
    const SymbolicReadings equivalent = formula_named(formulas, "equivalent inertia").symbolic();
    CHECK(compare_symbolically(equivalent).size() == 3);
    const Eigen::Matrix4d Hg = make_gravity_acceleration_matrix(robot.gravity_in_0).to_matrix();
    const std::map<std::string, double> link_2 = named_inertia_values(robot, 2);
    test::RandomStates random(517);
    for (int k = 0; k < 20; ++k) {
        CAPTURE(k);
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::VectorXd rest = Eigen::VectorXd::Zero(robot.dof());
        const Part5State s = make_part5_state(robot, q, rest, rest);
        // -skew(Hg I2) - skew(Hg I2): twice the weight's term, with the wrong sign.
        const Eigen::Matrix4d weight_gap = -2.0 * skew_of(Hg * s.J_in_0[2]);
        CHECK((evaluate_gap(weight, q, link_2) - weight_gap).cwiseAbs().maxCoeff() <=
              kDynamicsTol * std::max(1.0, weight_gap.cwiseAbs().maxCoeff()));
        // M02 (M20 Hg M02) M02ᵀ - Hg.
        const Eigen::Matrix4d M_0_2 = s.poses.M_0[2].to_matrix();
        const Eigen::Matrix4d gravity_gap =
            M_0_2 * (M_0_2.inverse() * Hg * M_0_2) * M_0_2.transpose() - Hg;
        CHECK((evaluate_gap(gravity, q, {}) - gravity_gap).cwiseAbs().maxCoeff() <=
              kDynamicsTol * std::max(1.0, gravity_gap.cwiseAbs().maxCoeff()));
        // trace{Li Îh Liᵀ} - trace{Li Îh Ljᵀ} over the arm's links 1..3.
        Eigen::Matrix3d mass_gap;
        for (int i = 1; i <= 3; ++i)
            for (int j = 1; j <= 3; ++j) {
                Eigen::Matrix4d I_hat = Eigen::Matrix4d::Zero();
                for (int h = std::max(i, j); h <= 3; ++h) I_hat += s.J_in_0[h];
                const Eigen::Matrix4d L_i = s.screws.L_0[i].to_matrix();
                const Eigen::Matrix4d L_j = s.screws.L_0[j].to_matrix();
                mass_gap(i - 1, j - 1) = (L_i * I_hat * (L_i - L_j).transpose()).trace();
            }
        CHECK((evaluate_gap(mass, q, {}) - mass_gap).cwiseAbs().maxCoeff() <=
              kDynamicsTol * std::max(1.0, mass_gap.cwiseAbs().maxCoeff()));
        const Eigen::MatrixXd arm_M = symbolic::evaluate(mass.correct, mass.symbols, q);
        const Eigen::MatrixXd right = symbolic::evaluate(equivalent.correct, equivalent.symbols, q);
        CHECK((right - arm_M.diagonal()).cwiseAbs().maxCoeff() <= kDynamicsTol * arm_M.norm());
    }
}

TEST_CASE(
    "Course notes Part 5: the block diagram's M and the printed H* are right in symbols, "
    "and H*'s derivation is held to the numbers",
    "[course_notes]") {
    const Robot robot = load_default_robot();
    const auto formulas = course_notes_part5_dynamics(robot);
    CHECK(compare_symbolically(formula_named(formulas, "mass matrix (block diagram)").symbolic())
              .empty());
    const SymbolicReadings H_star =
        formula_named(formulas, "velocity-product accelerations").symbolic();
    CHECK(compare_symbolically(H_star).empty());
    test::RandomStates random(518);
    for (int k = 0; k < 20; ++k) {
        CAPTURE(k);
        const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
        const Eigen::VectorXd rest = Eigen::VectorXd::Zero(robot.dof());
        std::map<std::string, double> rates;
        for (int i = 0; i < 3; ++i) rates["qd" + std::to_string(i + 1)] = qd[i];
        // H03 at q̈ = 0 (the numeric W/H recursion) against the derivation, printed and right
        // alike (their difference is zero above).
        const Part5State s = make_part5_state(robot, q, qd, rest);
        const Eigen::Matrix4d expected = s.accelerations.H_0[3].to_matrix();
        Eigen::Matrix4d derived;
        for (unsigned r = 0; r < 4; ++r)
            for (unsigned c = 0; c < 4; ++c) {
                const GiNaC::ex e = H_star.correct(r, c);
                derived(r, c) = symbolic::evaluate(e, H_star.symbols, q, values_by_name(e, rates));
            }
        CHECK((derived - expected).cwiseAbs().maxCoeff() <=
              kKinematicsTol * std::max(1.0, expected.cwiseAbs().maxCoeff()));
    }
}
