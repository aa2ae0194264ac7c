// SPDX-License-Identifier: MIT
#include "velocity/inverse_velocity.hpp"

#include <Eigen/QR>
#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/motion_fixtures.hpp"
#include "velocity/tcp_motion.hpp"

using namespace robomech;
using robomech::kInverseRoundTripTol;
using robomech::kMotionTol;
using robomech::test::max_abs;

namespace {

struct Forward {
    Eigen::MatrixXd J, J_dot;
    Eigen::VectorXd twist, twist_rate;
};

// The forward problem: J, J̇, the tool twist and its rate from the joint state.
Forward forward_at(const Robot& robot, const test::MotionState& s) {
    const test::ChainMotion m = test::compute_chain_motion(robot, s);
    return {compute_tool_jacobian(m.poses, m.screws),
            compute_tool_jacobian_derivative(m.poses, m.screws, m.velocities),
            to_twist(make_tcp_velocity(m.poses, m.velocities)),
            to_twist_rate(make_tcp_acceleration(m.poses, m.accelerations))};
}

// Away from singularities: a well-conditioned J, far above tiny.
bool well_conditioned(const Eigen::MatrixXd& J) {
    const JacobianProperties p = compute_jacobian_properties(J);
    return p.condition_number < 1e4 && p.manipulability > 100 * kDefaultTiny;
}

}  // namespace

TEST_CASE("Course robot: q̇ = J⁻¹ (J q̇) and q̈ = J⁻¹ (J q̈ + J̇ q̇ - J̇ q̇) on 1000 states",
          "[inverse][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(461);
    int round_trips = 0;
    while (round_trips < 1000) {
        const test::MotionState s = test::draw_state(random, robot);
        const Forward f = forward_at(robot, s);
        if (!well_conditioned(f.J)) continue;
        const InverseSolution velocity = compute_inverse_velocity(f.J, f.twist);
        const InverseSolution acceleration =
            compute_inverse_acceleration(f.J, f.J_dot * velocity.x, f.twist_rate);
        CAPTURE(s.q, s.qd, s.qdd);
        REQUIRE(velocity.method == InverseMethod::Inverse);
        REQUIRE(acceleration.method == InverseMethod::Inverse);
        REQUIRE(max_abs(velocity.x - s.qd) <= kInverseRoundTripTol);
        REQUIRE(max_abs(acceleration.x - s.qdd) <= kInverseRoundTripTol);
        REQUIRE(velocity.residual <= kInverseRoundTripTol);
        ++round_trips;
    }
}

TEST_CASE("Random chains: the inverse (n = 6), J⁺ least squares (n < 6), J⁺ minimum norm (n > 6)",
          "[inverse]") {
    test::RandomStates random(462);
    int round_trips = 0;
    for (int n = 1; n <= 12; ++n)
        for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified})
            for (int chain = 0; chain < 4; ++chain) {
                // Some random chains are never well conditioned (say, three parallel sliders):
                // they give up after 200 tries.
                const Robot robot = random.chain(n, convention);
                for (int k = 0, tries = 0; k < 14 && tries < 200; ++tries) {
                    const test::MotionState s = test::draw_state(random, robot);
                    const Forward f = forward_at(robot, s);
                    if (!well_conditioned(f.J)) continue;
                    ++k;
                    ++round_trips;
                    const InverseSolution v = compute_inverse_velocity(f.J, f.twist);
                    const InverseSolution a =
                        compute_inverse_acceleration(f.J, f.J_dot * s.qd, f.twist_rate);
                    CAPTURE(n, convention == DhConvention::Standard, s.q, s.qd, s.qdd);
                    REQUIRE(v.method ==
                            (n == 6 ? InverseMethod::Inverse : InverseMethod::PseudoInverse));
                    REQUIRE(v.residual <= kInverseRoundTripTol);
                    REQUIRE(a.residual <= kInverseRoundTripTol);
                    if (n <= 6) {
                        REQUIRE(max_abs(v.x - s.qd) <= kInverseRoundTripTol);
                        REQUIRE(max_abs(a.x - s.qdd) <= kInverseRoundTripTol);
                    } else {
                        // Redundant: the minimum-norm rates, orthogonal to J's null space.
                        const Eigen::MatrixXd J_plus =
                            f.J.completeOrthogonalDecomposition().pseudoInverse();
                        REQUIRE(max_abs(v.x - J_plus * f.twist) <= kInverseRoundTripTol);
                        REQUIRE(v.x.norm() <= s.qd.norm() + kInverseRoundTripTol);
                    }
                }
            }
    CHECK(round_trips >= 1000);
}

TEST_CASE("Course robot at the wrist singularity q5 = ±90°: damped, finite, bounded, flagged",
          "[inverse][singular][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(463);
    for (int k = 0; k < 200; ++k) {
        test::MotionState s = test::draw_state(random, robot);
        s.q[4] = k % 2 ? kPi / 2 : -kPi / 2;
        const Forward f = forward_at(robot, s);
        const InverseSolution v = compute_inverse_velocity(f.J, f.twist);
        CAPTURE(s.q, s.qd);
        REQUIRE(v.singular());
        REQUIRE(v.method == InverseMethod::DampedLeastSquares);
        REQUIRE(v.measure < 1e-12);
        REQUIRE(v.damping == Approx(kDefaultMaxDamping).epsilon(1e-12));
        REQUIRE(v.x.allFinite());
        REQUIRE(v.x.norm() <= f.twist.norm() / (2 * v.damping));
        // The twist J q̇ is reachable, so damping costs little: residual ~ λ² / σ².
        CHECK(v.residual <= 1e-3 * f.twist.norm());
        // Joints 4 and 6 share an axis here: the rates differ from q̇ only along the motion
        // that moves nothing (J's null direction), and hold none of it themselves.
        const Eigen::VectorXd null = compute_jacobian_properties(f.J).weakest_joint_motion;
        const Eigen::VectorXd change = v.x - s.qd;
        CHECK((change - null * null.dot(change)).norm() <= 1e-3 * f.twist.norm());
        CHECK(std::abs(null.dot(v.x)) <= 1e-9);
        CHECK(std::abs(null[3]) == Approx(std::sqrt(0.5)).epsilon(1e-9));
        CHECK(std::abs(null[5]) == Approx(std::sqrt(0.5)).epsilon(1e-9));
        const InverseSolution a = compute_inverse_acceleration(f.J, f.J_dot * s.qd, f.twist_rate);
        REQUIRE(a.singular());
        REQUIRE(a.x.allFinite());
    }
}

TEST_CASE("A twist the singular J cannot give: damped rates stay within |v| / 2λ",
          "[inverse][singular]") {
    // J with two equal columns and a weak direction (rank 5): the twist along the missing
    // direction has no solution; the damped rates stay bounded instead of blowing up.
    Eigen::MatrixXd J = Eigen::MatrixXd::Identity(6, 6);
    J.col(5) = J.col(4);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
    v[5] = 1.0;
    for (const double max_damping : {1e-3, 1e-2, 1e-1}) {
        const InverseSolution s = compute_inverse_velocity(J, v, {kDefaultTiny, max_damping});
        CAPTURE(max_damping);
        CHECK(s.singular());
        CHECK(s.x.allFinite());
        CHECK(s.x.norm() <= v.norm() / (2 * max_damping));
        CHECK(s.residual == Approx(1.0).epsilon(1e-12));  // nothing of v[5] can be produced
    }
    const InverseSolution zero = compute_inverse_velocity(Eigen::MatrixXd::Zero(6, 6), v);
    CHECK(zero.singular());
    CHECK(zero.x == Eigen::VectorXd::Zero(6));
}

TEST_CASE("The damping grows from zero at |det J| = tiny: no jump where the method switches",
          "[inverse][singular]") {
    // A diagonal J whose determinant is the last entry; a twist along every axis.
    const Eigen::VectorXd v = Eigen::VectorXd::Ones(6);
    const double tiny = 1e-3;
    Eigen::MatrixXd J = Eigen::MatrixXd::Identity(6, 6);
    J(5, 5) = tiny * (1 + 1e-9);
    const InverseSolution above = compute_inverse_velocity(J, v, {tiny, 1e-2});
    J(5, 5) = tiny * (1 - 1e-9);
    const InverseSolution below = compute_inverse_velocity(J, v, {tiny, 1e-2});
    CHECK(above.method == InverseMethod::Inverse);
    CHECK(below.method == InverseMethod::DampedLeastSquares);
    CHECK(below.damping < 1e-5);
    CHECK(max_abs(above.x - below.x) < 1e-3);
    J(5, 5) = 0.5 * tiny;
    CHECK(compute_inverse_velocity(J, v, {tiny, 1e-2}).damping ==
          Approx(1e-2 * std::sqrt(0.75)).epsilon(1e-12));
}

TEST_CASE("The user's tiny decides the method", "[inverse]") {
    Eigen::MatrixXd J = Eigen::MatrixXd::Identity(6, 6);
    J(0, 0) = 0.01;  // det J = 0.01
    const Eigen::VectorXd v = Eigen::VectorXd::Ones(6);
    CHECK(compute_inverse_velocity(J, v, {1e-3, 1e-2}).method == InverseMethod::Inverse);
    CHECK(compute_inverse_velocity(J, v, {1e-1, 1e-2}).method == InverseMethod::DampedLeastSquares);
    CHECK(to_string(InverseMethod::DampedLeastSquares) == "damped least squares");
}

TEST_CASE("Bad sizes and options are refused", "[inverse]") {
    const Eigen::MatrixXd J = Eigen::MatrixXd::Identity(6, 6);
    CHECK_THROWS_AS(compute_inverse_velocity(J, Eigen::VectorXd::Zero(5)), std::invalid_argument);
    CHECK_THROWS_AS(compute_inverse_velocity(J, Eigen::VectorXd::Zero(6), {0.0, 1e-2}),
                    std::invalid_argument);
    CHECK_THROWS_AS(compute_inverse_velocity(J, Eigen::VectorXd::Zero(6), {1e-3, -1.0}),
                    std::invalid_argument);
    CHECK_THROWS_AS(compute_inverse_velocity(J, Eigen::VectorXd::Zero(6), {NAN, 1e-2}),
                    std::invalid_argument);
    CHECK_THROWS_AS(
        compute_inverse_acceleration(J, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(6)),
        std::invalid_argument);
}
