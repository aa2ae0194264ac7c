// SPDX-License-Identifier: MIT
#include "kinematics/joint_distance.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

// The independent route: the revolute difference is the d + 2πk of smallest magnitude, found
// by trying every k that can matter for values within ±4π.
double brute_force_difference(JointType type, double d) {
    if (type != JointType::Revolute) return d;
    double best = d;
    for (int k = -6; k <= 6; ++k)
        if (std::abs(d + 2 * kPi * k) < std::abs(best)) best = d + 2 * kPi * k;
    return best;
}

double brute_force_distance(const Robot& robot, const Eigen::VectorXd& a,
                            const Eigen::VectorXd& b) {
    double largest = 0.0;
    for (int i = 0; i < robot.dof(); ++i)
        largest = std::max(largest,
                           std::abs(brute_force_difference(robot.joints[i].dh.type, a[i] - b[i])));
    return largest;
}

IkSolution solution_at(const Eigen::VectorXd& q) {
    IkSolution solution;
    solution.q = q;
    return solution;
}

}  // namespace

TEST_CASE(
    "compute_joint_difference wraps revolute joints to the nearest 2π shift, prismatic "
    "ones not at all",
    "[kinematics][joint_distance]") {
    test::RandomStates random(1201);
    for (int trial = 0; trial < 40; ++trial) {
        const int n = 2 + trial % 7;
        const Robot robot =
            random.chain(n, trial % 2 ? DhConvention::Standard : DhConvention::Modified);
        const Eigen::VectorXd q_a = random.uniform_vector(n, -2 * kPi, 2 * kPi);
        const Eigen::VectorXd q_b = random.uniform_vector(n, -2 * kPi, 2 * kPi);
        CAPTURE(trial, q_a.transpose(), q_b.transpose());
        const Eigen::VectorXd difference = compute_joint_difference(robot, q_a, q_b);
        REQUIRE(difference.size() == n);
        for (int i = 0; i < n; ++i) {
            const double expected =
                brute_force_difference(robot.joints[i].dh.type, q_a[i] - q_b[i]);
            CHECK(difference[i] == Approx(expected).margin(kRoundingTol * 4 * kPi));
            if (robot.joints[i].dh.type == JointType::Revolute)
                CHECK(std::abs(difference[i]) <= kPi * (1 + kRoundingTol));
        }
        CHECK(compute_joint_distance(robot, q_a, q_b) ==
              Approx(brute_force_distance(robot, q_a, q_b)).margin(kRoundingTol * 4 * kPi));
    }
}

TEST_CASE(
    "A revolute joint turned by whole turns is the same posture, but a prismatic one moved by "
    "2π m is not",
    "[kinematics][joint_distance]") {
    test::RandomStates random(1202);
    for (int trial = 0; trial < 30; ++trial) {
        const Robot robot = random.chain(3 + trial % 6);
        const int n = robot.dof();
        const Eigen::VectorXd q = random.configuration(robot);
        Eigen::VectorXd turned = q, shifted = q;
        bool has_prismatic = false;
        for (int i = 0; i < n; ++i) {
            shifted[i] += 2 * kPi;
            if (robot.joints[i].dh.type == JointType::Revolute)
                turned[i] += 2 * kPi * static_cast<int>(random.uniform(-3, 3));
            else
                has_prismatic = true;
        }
        CAPTURE(trial, q.transpose());
        CHECK(compute_joint_distance(robot, turned, q) <= kRoundingTol * 8 * kPi);
        CHECK(compute_joint_distance(robot, shifted, q) ==
              Approx(has_prismatic ? 2 * kPi : 0.0).margin(kRoundingTol * 8 * kPi));
    }
}

TEST_CASE("compute_distance_to_nearest_solution is the smallest distance to any solution",
          "[kinematics][joint_distance]") {
    test::RandomStates random(1203);
    for (int trial = 0; trial < 20; ++trial) {
        const Robot robot = random.chain(6);
        const Eigen::VectorXd q = random.configuration(robot);
        std::vector<IkSolution> solutions;
        double expected = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 4; ++k) {
            const Eigen::VectorXd q_k = q + random.uniform_vector(6, -1.0, 1.0);
            solutions.push_back(solution_at(q_k));
            expected = std::min(expected, brute_force_distance(robot, q_k, q));
        }
        CAPTURE(trial);
        CHECK(compute_distance_to_nearest_solution(robot, solutions, q) ==
              Approx(expected).margin(kRoundingTol));
        // One of them at the configuration itself, a whole turn away where a joint allows it.
        Eigen::VectorXd same = q;
        if (robot.joints[0].dh.type == JointType::Revolute) same[0] -= 2 * kPi;
        solutions.push_back(solution_at(same));
        CHECK(compute_distance_to_nearest_solution(robot, solutions, q) <= kRoundingTol * 2 * kPi);
    }
    const Robot robot = random.chain(3);
    CHECK(std::isinf(compute_distance_to_nearest_solution(robot, {}, random.configuration(robot))));
}

TEST_CASE("compute_joint_difference refuses configurations of the wrong size",
          "[kinematics][joint_distance]") {
    test::RandomStates random(1204);
    const Robot robot = random.chain(4);
    const Eigen::VectorXd three = Eigen::VectorXd::Zero(3), four = Eigen::VectorXd::Zero(4),
                          five = Eigen::VectorXd::Zero(5);
    CHECK_THROWS_AS(compute_joint_difference(robot, three, four), std::invalid_argument);
    CHECK_THROWS_AS(compute_joint_distance(robot, four, five), std::invalid_argument);
    CHECK_NOTHROW(compute_joint_distance(robot, four, four));
}
