// SPDX-License-Identifier: MIT
// The symbolic screws, velocity matrices and Coriolis terms against the numeric recursion
// (velocity/velocity.hpp, velocity/acceleration.hpp) at random states of the course robot and of
// random chains in both conventions. The Coriolis term is held to what the numeric H0i leaves
// once H0,i-1 and H(i-1,i) = L0i q̈i + (L0i q̇i)² are taken away.
#include "symbolic/symbolic_velocity.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"
#include "symbolic/evaluate.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

using namespace robomech;
using namespace robomech::symbolic;

namespace {

constexpr int kCourseStates = 100;
constexpr int kRandomChainStates = 5;

double max_gap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff();
}

void check_at_random_states(const Robot& robot, const SymbolStyle& style, int states,
                            test::RandomStates& random) {
    const SymbolicChainPoses poses = compute_symbolic_forward_kinematics(robot, style);
    const SymbolicChainVelocities v = compute_symbolic_velocities(robot, poses);
    const int n = robot.dof();
    std::vector<GiNaC::matrix> coriolis(n + 1);
    for (int i = 1; i <= n; ++i) coriolis[i] = compute_symbolic_coriolis_term(robot, poses, v, i);
    for (int k = 0; k < states; ++k) {
        const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot),
                              qdd = random.accelerations(robot);
        CAPTURE(k, q.transpose(), qd.transpose());
        const ChainScrews screws = compute_screws(robot, compute_forward_kinematics(robot, q));
        const ChainVelocities W = compute_velocities(screws, qd);
        const ChainAccelerations H = compute_accelerations(screws, W, qdd);
        const GiNaC::exmap rates = make_rate_values(v, qd);
        for (int i = 1; i <= n; ++i) {
            CAPTURE(i);
            REQUIRE(max_gap(evaluate(v.L_0[i], poses.symbols, q), screws.L_0[i].to_matrix()) <=
                    kKinematicsTol);
            REQUIRE(max_gap(evaluate(v.W_0[i], poses.symbols, q, rates), W.W_0[i].to_matrix()) <=
                    kKinematicsTol);
            const Eigen::Matrix4d L = screws.L_0[i].to_matrix();
            const Eigen::Matrix4d left_over = H.H_0[i].to_matrix() - H.H_0[i - 1].to_matrix() -
                                              L * qdd[i - 1] - L * L * qd[i - 1] * qd[i - 1];
            REQUIRE(max_gap(evaluate(coriolis[i], poses.symbols, q, rates), left_over) <=
                    kKinematicsTol * std::max(1.0, left_over.cwiseAbs().maxCoeff()));
        }
    }
}

}  // namespace

TEST_CASE("the symbolic L0i, W0i and 2 W0,i-1 W(i-1,i) equal the numeric recursion") {
    test::RandomStates random(20261219);
    const Robot course = load_default_robot();
    check_at_random_states(course, {{"", "h", "w", "", "", ""}, false}, kCourseStates, random);
    for (int k = 0; k < 4; ++k) {
        const Robot chain =
            random.chain(2 + k, k % 2 ? DhConvention::Modified : DhConvention::Standard);
        check_at_random_states(chain, {}, kRandomChainStates, random);
    }
}

TEST_CASE("the symbolic Coriolis term asks for a joint of the chain") {
    const Robot robot = load_default_robot();
    const SymbolicChainPoses poses = compute_symbolic_forward_kinematics(robot);
    const SymbolicChainVelocities v = compute_symbolic_velocities(robot, poses);
    CHECK_THROWS_AS(compute_symbolic_coriolis_term(robot, poses, v, 0), std::out_of_range);
    CHECK_THROWS_AS(compute_symbolic_coriolis_term(robot, poses, v, 7), std::out_of_range);
    CHECK_THROWS_AS(make_rate_values(v, Eigen::VectorXd::Zero(5)), std::invalid_argument);
    // Joint 1 moves first: nothing before it to make a Coriolis term with.
    CHECK(evaluate(compute_symbolic_coriolis_term(robot, poses, v, 1), poses.symbols,
                   Eigen::VectorXd::Zero(6), make_rate_values(v, Eigen::VectorXd::Ones(6)))
              .cwiseAbs()
              .maxCoeff() == 0.0);
}
