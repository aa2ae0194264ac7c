// SPDX-License-Identifier: MIT
#include "kinematics/paul_inverse_kinematics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/euler_angles.hpp"
#include "math/homogeneous.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "simbody/simbody_twin.hpp"
#include "support/random_states.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {
// Looser than the published kPoseTol on purpose: within 1e-6 rad of the wrist singularity the
// wrist angles are read from entries of the order of that distance, so their rounding error is
// amplified in the pose they rebuild.
constexpr double kNearSingularPoseTol = 1e-8;

// The largest joint difference, revolute joints compared modulo 2π.
double joint_distance(const Robot& robot, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    double largest = 0.0;
    for (int i = 0; i < robot.dof(); ++i) {
        double gap = a[i] - b[i];
        if (robot.joints[i].dh.type == JointType::Revolute) gap = std::remainder(gap, 2 * kPi);
        largest = std::max(largest, std::abs(gap));
    }
    return largest;
}

double closest_solution(const Robot& robot, const PaulIkResult& result, const Eigen::VectorXd& q) {
    double best = 1e9;
    for (const auto& solution : result.solutions)
        best = std::min(best, joint_distance(robot, solution.q, q));
    return best;
}

// A member of the family with other constants: offsets, twist signs, d1, d6 and a tool.
Robot random_family_member(test::RandomStates& random) {
    Robot robot = load_default_robot();
    const double sign2 = random.uniform(0, 1) < 0.5 ? 1.0 : -1.0;
    robot.joints[0].dh.d = random.uniform(0.0, 0.5);
    robot.joints[0].dh.theta = random.uniform(-kPi, kPi);
    robot.joints[0].dh.set_alpha(random.uniform(0, 1) < 0.5 ? 0.0 : kPi);
    robot.joints[1].dh.theta = random.uniform(-kPi, kPi);
    robot.joints[1].dh.set_alpha(sign2 * kPi / 2);
    robot.joints[1].dh.d = random.uniform(0.2, 1.0);
    robot.joints[2].dh.theta = random.uniform(-kPi, kPi);
    robot.joints[2].dh.set_alpha(random.uniform(-kPi, kPi));
    robot.joints[2].dh.d = random.uniform(0.2, 0.8);
    for (int i = 3; i < 6; ++i) robot.joints[i].dh.theta = random.uniform(-kPi, kPi);
    robot.joints[3].dh.set_alpha((random.uniform(0, 1) < 0.5 ? 1 : -1) * kPi / 2);
    robot.joints[4].dh.set_alpha((random.uniform(0, 1) < 0.5 ? 1 : -1) * kPi / 2);
    robot.joints[5].dh.set_alpha(random.uniform(-kPi, kPi));
    robot.joints[5].dh.d = random.uniform(-0.1, 0.2);
    robot.M_n_t = RigidTransform::from_matrix(
        make_homogeneous(random.rotation(), random.uniform_vector(3, -0.2, 0.2)));
    robot.joints[0].limits.q_min = -kPi;
    robot.joints[0].limits.q_max = kPi;
    return robot;
}
}  // namespace

TEST_CASE("Paul IK: 2000 configurations of the course robot come back among four solutions",
          "[ik][paul]") {
    const Robot robot = load_default_robot();
    REQUIRE(describe_paul_family_mismatch(robot).empty());
    test::RandomStates random(101);
    for (int k = 0; k < 2000; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
        const PaulIkResult result =
            solve_paul_inverse_kinematics(robot, goal, random.configuration(robot));
        CAPTURE(k, q);
        REQUIRE(result.solutions.size() == 4);
        for (const auto& solution : result.solutions) CHECK(solution.pose_error <= kPoseTol);
        CHECK(closest_solution(robot, result, q) < 1e-9);
        CHECK_FALSE(result.wrist_singular);
        // The +r arm branch is the admissible one for this robot (q3 >= 0 needs d3 > 0).
        CHECK(result.solutions[0].admissible);
        CHECK_FALSE(result.solutions[2].admissible);
    }
}

TEST_CASE("Paul IK: the four solutions differ as the two arm and wrist branches say",
          "[ik][paul]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(102);
    for (int k = 0; k < 200; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const PaulIkResult result = solve_paul_inverse_kinematics(
            robot, compute_forward_kinematics(robot, q).M_0_t.to_matrix(), q);
        const auto& s = result.solutions;
        CAPTURE(q);
        // Same arm, same q1..q3; the other arm turns the base by 180° and mirrors the radius.
        CHECK((s[0].q.head<3>() - s[1].q.head<3>()).norm() < 1e-12);
        CHECK(std::abs(std::remainder(s[2].q[0] - s[0].q[0] - kPi, 2 * kPi)) < 1e-12);
        CHECK(std::abs((s[2].q[2] + 0.5) + (s[0].q[2] + 0.5)) < 1e-12);
        CHECK(std::abs(s[2].q[1] - s[0].q[1]) < 1e-12);
        // The two wrist branches: θ5 and -θ5 (q5 + 90° mirrored).
        CHECK(std::abs(std::remainder((s[0].q[4] + kPi / 2) + (s[1].q[4] + kPi / 2), 2 * kPi)) <
              1e-9);
    }
}

TEST_CASE("Paul IK: other members of the family (offsets, twists, d1, d6, tool)", "[ik][paul]") {
    test::RandomStates random(103);
    for (int member = 0; member < 50; ++member) {
        const Robot robot = random_family_member(random);
        REQUIRE(describe_paul_family_mismatch(robot).empty());
        for (int k = 0; k < 20; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const PaulIkResult result = solve_paul_inverse_kinematics(
                robot, compute_forward_kinematics(robot, q).M_0_t.to_matrix(),
                random.configuration(robot));
            CAPTURE(member, k, q);
            for (const auto& solution : result.solutions) CHECK(solution.pose_error <= kPoseTol);
            CHECK(closest_solution(robot, result, q) < 1e-8);
        }
    }
}

TEST_CASE("Paul IK: near the wrist singularity the pose is still reproduced",
          "[ik][paul][singular]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(104);
    for (int k = 0; k < 500; ++k) {
        Eigen::VectorXd q = random.configuration(robot);
        q[4] = (k % 2 ? 1 : -1) * kPi / 2 + random.uniform(-1e-6, 1e-6);
        const PaulIkResult result = solve_paul_inverse_kinematics(
            robot, compute_forward_kinematics(robot, q).M_0_t.to_matrix(), q);
        CAPTURE(k, q);
        for (const auto& solution : result.solutions)
            CHECK(solution.pose_error <= kNearSingularPoseTol);
    }
}

TEST_CASE("Paul IK: at the wrist singularity q4 is kept and the family is flagged",
          "[ik][paul][singular]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(105);
    for (int k = 0; k < 200; ++k) {
        Eigen::VectorXd q = random.configuration(robot);
        q[4] = k % 2 ? kPi / 2 : -kPi / 2;
        Eigen::VectorXd current = random.configuration(robot);
        const PaulIkResult result = solve_paul_inverse_kinematics(
            robot, compute_forward_kinematics(robot, q).M_0_t.to_matrix(), current);
        CAPTURE(k, q, current);
        CHECK(result.wrist_singular);
        for (const auto& solution : result.solutions) {
            CHECK(solution.singular);
            CHECK(solution.pose_error <= kPoseTol);
        }
        CHECK(std::abs(std::remainder(result.solutions[0].q[3] - current[3], 2 * kPi)) < 1e-12);
        CHECK(std::abs(std::remainder(result.solutions[2].q[3] - current[3], 2 * kPi)) < 1e-12);
    }
}

TEST_CASE("Paul IK: a wrist centre on the base axis is flagged, q1 kept", "[ik][paul]") {
    const Robot robot = load_default_robot();
    Eigen::VectorXd q(6);
    q << 0.3, 0.5, -0.5, 0.2, 0.4, 0.6;  // d3 = 0: the wrist centre on Z0 (q3 below its range)
    Eigen::VectorXd current = q;
    current[0] = -1.1;
    const PaulIkResult result = solve_paul_inverse_kinematics(
        robot, compute_forward_kinematics(robot, q).M_0_t.to_matrix(), current);
    CHECK(result.on_base_axis);
    CHECK(std::abs(result.solutions[0].q[0] - current[0]) < 1e-12);
    for (const auto& solution : result.solutions) {
        CHECK(solution.pose_error <= kPoseTol);
        CHECK_FALSE(solution.admissible);
    }
}

TEST_CASE("Paul IK: an unreachable goal names the joint and the shortfall", "[ik][paul]") {
    const Robot robot = load_default_robot();
    Eigen::VectorXd q(6);
    q << 0.3, 1.35, 0.4, 0.2, 0.4, 0.6;  // 0.35 m above the carriage's reach
    const PaulIkResult result = solve_paul_inverse_kinematics(
        robot, compute_forward_kinematics(robot, q).M_0_t.to_matrix(), q);
    for (const auto& solution : result.solutions) {
        CHECK_FALSE(solution.admissible);
        REQUIRE_FALSE(solution.violations.empty());
        CHECK(solution.violations[0].joint == 2);
        CHECK(solution.violations[0].excess == Approx(0.35).margin(1e-12));
    }
    CHECK_THAT(describe_violation(robot, result.solutions[0].violations[0]),
               Contains("joint 2 (prismatic) would need q2 = 1.3500 m, 0.3500 m beyond its range"));
    CHECK(choose_nearest_admissible(robot, result.solutions, q) == -1);
}

TEST_CASE("Paul IK: a goal that is not a rigid transform is refused", "[ik][paul]") {
    const Robot robot = load_default_robot();
    Eigen::Matrix4d goal =
        compute_forward_kinematics(robot, Eigen::VectorXd::Constant(6, 0.2)).M_0_t.to_matrix();
    goal(0, 0) *= 1.01;
    CHECK_THROWS_AS(solve_paul_inverse_kinematics(robot, goal, Eigen::VectorXd::Zero(6)),
                    InputError);
    CHECK_THROWS_WITH(solve_paul_inverse_kinematics(robot, goal, Eigen::VectorXd::Zero(6)),
                      Contains("not orthonormal"));
    goal(0, 0) = std::nan("");
    CHECK_THROWS_WITH(solve_paul_inverse_kinematics(robot, goal, Eigen::VectorXd::Zero(6)),
                      Contains("non-finite"));
}

TEST_CASE("Paul IK: robots outside the family are refused with the reason", "[ik][paul]") {
    test::RandomStates random(106);
    CHECK_THAT(describe_paul_family_mismatch(random.chain(4)), Contains("6 joints"));
    Robot robot = load_default_robot();
    robot.joints[4].dh.d = 0.05;
    CHECK_THAT(describe_paul_family_mismatch(robot), Contains("spherical"));
    CHECK_THROWS_AS(
        solve_paul_inverse_kinematics(robot, Eigen::Matrix4d::Identity(), Eigen::VectorXd::Zero(6)),
        InputError);
}

TEST_CASE("Paul IK: the solutions put the Simbody twin's tool on the goal", "[ik][paul][simbody]") {
    const Robot robot = load_default_robot();
    const SimbodyTwin twin(robot);
    test::RandomStates random(107);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
    for (int k = 0; k < 100; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
        for (const auto& solution : solve_paul_inverse_kinematics(robot, goal, q).solutions) {
            CAPTURE(k, solution.q);
            CHECK((twin.calc_motion(solution.q, zero, zero).X_GT - goal).cwiseAbs().maxCoeff() <=
                  kPoseTol);
        }
    }
}

TEST_CASE("The nearest admissible solution is the one the slowest joint reaches first", "[ik]") {
    const Robot robot = load_default_robot();
    const Eigen::VectorXd from = Eigen::VectorXd::Zero(6);
    std::vector<IkSolution> solutions(3);
    for (auto& s : solutions) s.admissible = true;
    solutions[0].q = (Eigen::VectorXd(6) << 1.0, 0, 0, 0, 0, 0).finished();  // 1 rad at 90°/s
    solutions[1].q = (Eigen::VectorXd(6) << 0, 0, 0, 1.5, 0, 0).finished();  // 1.5 rad at 180°/s
    solutions[2].q = (Eigen::VectorXd(6) << 0.1, 0, 0, 0, 0, 0).finished();
    solutions[2].admissible = false;
    CHECK(choose_nearest_admissible(robot, solutions, from) == 1);  // 0.48 s beats 0.64 s
    solutions[1].q[3] = 2.0;  // 0.64 s: a tie in time, broken by the shorter distance
    CHECK(choose_nearest_admissible(robot, solutions, from) == 0);
    solutions[1].q[3] = 3.5;
    CHECK(choose_nearest_admissible(robot, solutions, from) == 0);
}

TEST_CASE("Angles are wrapped into the range by 2π where that helps", "[ik]") {
    const Robot robot = load_default_robot();
    Eigen::VectorXd q(6);
    q << 1.5 * kPi, 0.5, 0.5, -1.25 * kPi, 0.1, 3 * kPi;
    const Eigen::VectorXd wrapped = wrap_into_ranges(robot, q);
    CHECK(wrapped[0] == Approx(-0.5 * kPi).margin(kKinematicsTol));
    CHECK(wrapped[3] == Approx(0.75 * kPi).margin(kKinematicsTol));
    CHECK(std::abs(std::abs(wrapped[5]) - kPi) < 1e-12);
    CHECK(wrapped[1] == 0.5);
}
