// SPDX-License-Identifier: MIT
// The weight's action matrix in symbols against the numeric route the inverse dynamics uses
// (skew_product of Hg and J0i, math/action_matrix.hpp) at random configurations, with J(i) as
// the robot's numbers and as the named m, xG, ... given the link's values.
#include "symbolic/symbolic_actions.hpp"

#include <catch2/catch.hpp>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/action_matrix.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/notes_text.hpp"
#include "symbolic/symbolic_dynamics.hpp"

using namespace robomech;
using namespace robomech::symbolic;

namespace {

constexpr int kStates = 200;

Eigen::Matrix4d numeric_gravity_action(const Robot& robot, const Eigen::VectorXd& q, int i) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const std::vector<PseudoInertiaMatrix> J_0 = compute_pseudo_inertias_in_0(robot, poses);
    return skew_product(make_gravity_acceleration_matrix(robot.gravity_in_0), J_0[i]).to_matrix();
}

double relative_gap(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("the weight's symbolic action on each link equals skew{Hg J0i} of the numeric route") {
    test::RandomStates random(20261219);
    const Robot robot = load_default_robot();
    const SymbolicChainPoses poses =
        compute_symbolic_forward_kinematics(robot, {{"", "h", "w", "", "", ""}, false});
    std::vector<GiNaC::matrix> actions(robot.dof() + 1);
    for (int i = 1; i <= robot.dof(); ++i)
        actions[i] = compute_symbolic_gravity_action(
            robot, poses, i, make_pseudo_inertia(make_link_inertia(robot, i)));
    for (int k = 0; k < kStates; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        for (int i = 1; i <= robot.dof(); ++i) {
            CAPTURE(k, i, q.transpose());
            REQUIRE(relative_gap(evaluate(actions[i], poses.symbols, q),
                                 numeric_gravity_action(robot, q, i)) <= kDynamicsTol);
        }
    }
}

TEST_CASE("the weight's action written with the named pseudo-inertia reads m g and c × m g") {
    test::RandomStates random(7);
    const Robot robot = load_default_robot();
    const SymbolicChainPoses poses = compute_symbolic_forward_kinematics(robot);
    for (int i = 1; i <= robot.dof(); ++i) {
        const NamedPseudoInertia named = make_named_pseudo_inertia(std::to_string(i));
        const GiNaC::matrix Phi = compute_symbolic_gravity_action(robot, poses, i, named.J);
        const GiNaC::exmap values = named.values_of(make_link_inertia(robot, i));
        // The force column is m g whatever the pose: frame 0's gravity times the link's mass.
        for (int r = 0; r < 3; ++r)
            REQUIRE(GiNaC::expand(Phi(r, 3) - named.m * make_exact_number(robot.gravity_in_0[r])) ==
                    0);
        for (int k = 0; k < 20; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            CAPTURE(i, k, q.transpose());
            REQUIRE(relative_gap(evaluate(Phi, poses.symbols, q, values),
                                 numeric_gravity_action(robot, q, i)) <= kDynamicsTol);
        }
    }
}

TEST_CASE("the weight's symbolic action refuses a link outside the chain") {
    const Robot robot = load_default_robot();
    const SymbolicChainPoses poses = compute_symbolic_forward_kinematics(robot);
    REQUIRE_THROWS_AS(compute_symbolic_gravity_action(robot, poses, 0, make_pseudo_inertia({})),
                      std::invalid_argument);
    REQUIRE_THROWS_AS(compute_symbolic_gravity_action(robot, poses, 7, make_pseudo_inertia({})),
                      std::invalid_argument);
}

TEST_CASE("the ordered plain syntax reads back to the same expression, whatever GiNaC's order") {
    test::RandomStates random(11);
    const Robot robot = load_default_robot();
    const SymbolicChainPoses poses =
        compute_symbolic_forward_kinematics(robot, {{"", "h", "w", "", "", ""}, false});
    const GiNaC::matrix Phi = compute_symbolic_gravity_action(
        robot, poses, 2, make_pseudo_inertia(make_link_inertia(robot, 2)));
    for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c) {
            const std::string text = to_plain(Phi(r, c), poses.symbols);
            CAPTURE(r, c, text);
            const GiNaC::ex back = parse_plain(text, poses.symbols);
            REQUIRE(GiNaC::expand(back - expand_definitions(Phi(r, c), poses.symbols)) == 0);
            // The same text from the sum written in another order.
            const GiNaC::ex shuffled = GiNaC::expand(expand_definitions(Phi(r, c), poses.symbols));
            REQUIRE(to_plain(shuffled, poses.symbols) == to_plain(back, poses.symbols));
        }
    const GiNaC::symbol a("a"), b("b");
    REQUIRE(to_plain(b * a - GiNaC::numeric(3, 4) * GiNaC::sin(a), {}) == "a*b - 3/4*sin(a)");
}
