// SPDX-License-Identifier: MIT
// The three-parallel-axes closed form (kinematics/parallel_axes_inverse_kinematics.cpp) on a UR5
// and random members of the family, and the SCARA closed form on R-R-P-R and R-R-P arms: FK → IK
// for 2000 random configurations each; every solution reproduces the pose, the configuration is
// among them, and the count is the family's.
#include <catch2/catch.hpp>
#include <map>

#include "ik_round_trips.hpp"
#include "kinematics/closed_form_inverse_kinematics.hpp"
#include "kinematics/ik_test_robots.hpp"
#include "math/tolerances.hpp"
#include "model/dh_convention_change.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {

// A 6R arm with axes 2-4 parallel and axes 5, 6 meeting, other constants random.
Robot make_random_parallel_axes_arm(test::RandomStates& random) {
    Robot robot = random.chain(6);
    robot.name = "random three-parallel-axes arm";
    for (Joint& joint : robot.joints) {
        joint.dh.type = JointType::Revolute;
        joint.limits = {-kPi, kPi, 2.0, 4.0, 4.0};
    }
    auto& j = robot.joints;
    const auto sign = [&] { return random.uniform(0, 1) < 0.5 ? 1.0 : -1.0; };
    j[0].dh.set_alpha(sign() * random.uniform(0.4, 2.7));
    j[1].dh.set_alpha(random.uniform(0, 1) < 0.5 ? 0.0 : kPi);
    j[2].dh.set_alpha(random.uniform(0, 1) < 0.5 ? 0.0 : kPi);
    j[3].dh.set_alpha(sign() * random.uniform(0.4, 2.7));
    j[4].dh.set_alpha(sign() * random.uniform(0.4, 2.7));
    j[4].dh.a = 0.0;
    j[1].dh.a = sign() * random.uniform(0.2, 0.6);
    j[2].dh.a = sign() * random.uniform(0.2, 0.6);
    return robot;
}

}  // namespace

TEST_CASE("Parallel-axes IK: a UR5 comes back from 2000 random poses, up to eight solutions",
          "[ik][closed_form][ur]") {
    const Robot robot = test::make_ur5();
    REQUIRE(detect_ik_family(robot).family == IkFamily::ThreeParallelAxes);
    test::RandomStates random(5);
    const std::map<std::size_t, int> counts = check_round_trips(robot, random, 2000).counts;
    for (const auto& [count, goals] : counts) {
        CAPTURE(count, goals);
        CHECK(count % 2 == 0);
        CHECK(count <= 8);
    }
    // Most poses of the UR5 have all eight (the other shoulder can leave the elbow short).
    CHECK(counts.count(8) == 1);
    CHECK(counts.at(8) >= 1000);
}

TEST_CASE("Parallel-axes IK: random arms of the family", "[ik][closed_form][ur]") {
    test::RandomStates random(77);
    for (int r = 0; r < 40; ++r) {
        const Robot robot = make_random_parallel_axes_arm(random);
        const IkFamilyMatch family = detect_ik_family(robot);
        CAPTURE(r, family.reason);
        REQUIRE(family.family == IkFamily::ThreeParallelAxes);
        for (const auto& [count, goals] : check_round_trips(robot, random, 50).counts)
            CHECK(count <= 8);
    }
}

TEST_CASE("Parallel-axes IK: arms of the family written in modified DH, in closed form too",
          "[ik][closed_form][ur]") {
    // The UR5 and random arms of the family, each rewritten in Craig's convention (the same
    // robot: model/dh_convention_change.hpp): still the family, every round trip comes back,
    // and the UR5's solutions are the standard table's, joint for joint.
    test::RandomStates random(78);
    const Robot ur5 = test::make_ur5();
    const Robot ur5_modified = change_dh_convention(ur5, DhConvention::Modified).robot;
    REQUIRE(ur5_modified.convention == DhConvention::Modified);
    const IkFamilyMatch family = detect_ik_family(ur5_modified);
    CAPTURE(family.reason);
    REQUIRE(family.family == IkFamily::ThreeParallelAxes);
    for (int k = 0; k < 100; ++k) {
        const Eigen::VectorXd q = random.configuration(ur5);
        const Eigen::Matrix4d goal = test::tool_pose(ur5, q);
        const ClosedFormIkResult standard = solve_closed_form_inverse_kinematics(ur5, goal, q);
        const ClosedFormIkResult modified =
            solve_closed_form_inverse_kinematics(ur5_modified, goal, q);
        CAPTURE(k, q);
        REQUIRE(modified.solutions.size() == standard.solutions.size());
        for (std::size_t s = 0; s < standard.solutions.size(); ++s)
            CHECK((modified.solutions[s].q - standard.solutions[s].q).cwiseAbs().maxCoeff() <=
                  kKinematicsTol);
    }
    for (int r = 0; r < 20; ++r) {
        const Robot robot =
            change_dh_convention(make_random_parallel_axes_arm(random), DhConvention::Modified)
                .robot;
        const IkFamilyMatch match = detect_ik_family(robot);
        CAPTURE(r, match.reason);
        REQUIRE(match.family == IkFamily::ThreeParallelAxes);
        for (const auto& [count, goals] : check_round_trips(robot, random, 50).counts)
            CHECK(count <= 8);
    }
}

TEST_CASE("Parallel-axes IK: at the wrist singularity q6 is kept and flagged",
          "[ik][closed_form][ur][singular]") {
    const Robot robot = test::make_ur5();
    Eigen::VectorXd q(6), q_current = Eigen::VectorXd::Zero(6);
    q << 0.3, -1.0, 1.2, -0.4, 0.0, 0.8;  // q5 = 0: axis 6 parallel to axes 2-4
    q_current[5] = -0.7;
    const ClosedFormIkResult result =
        solve_closed_form_inverse_kinematics(robot, test::tool_pose(robot, q), q_current);
    CHECK(result.wrist_singular);
    REQUIRE(!result.solutions.empty());
    for (const IkSolution& solution : result.solutions) {
        CHECK(solution.pose_error <= kNearSingularIkPoseTol);
        if (solution.singular && std::abs(std::sin(solution.q[4])) < 1e-6)
            CHECK(std::abs(std::remainder(solution.q[5] + 0.7, 2 * kPi)) <= kIkJointMatchTol);
    }
}

TEST_CASE("Parallel-axes IK: an unreachable goal says which constraint fails",
          "[ik][closed_form][ur]") {
    const Robot robot = test::make_ur5();
    Eigen::Matrix4d goal = Eigen::Matrix4d::Identity();
    goal(0, 3) = 2.5;
    const ClosedFormIkResult result =
        solve_closed_form_inverse_kinematics(robot, goal, Eigen::VectorXd::Zero(6));
    CHECK(result.solutions.empty());
    CHECK_THAT(result.failure, Contains("elbow"));
}

TEST_CASE("SCARA IK: elbow up and down for 2000 random poses", "[ik][closed_form][scara]") {
    for (const bool with_wrist : {true, false}) {
        const Robot robot = test::make_scara(with_wrist);
        REQUIRE(detect_ik_family(robot).family == IkFamily::Scara);
        test::RandomStates random(with_wrist ? 600 : 601);
        const std::map<std::size_t, int> counts = check_round_trips(robot, random, 2000).counts;
        // R-R-P-R: elbow up and down. R-R-P: the two elbows point the tool differently (the
        // tool turns with q1 + q2), so a full pose keeps one of them.
        CHECK(counts.size() == 1);
        CHECK(counts.count(with_wrist ? 2 : 1) == 1);
    }
}

TEST_CASE("SCARA IK: at full stretch one solution, flagged", "[ik][closed_form][scara]") {
    const Robot robot = test::make_scara();
    Eigen::VectorXd q(4);
    q << 0.4, 0.0, 0.1, 0.3;
    const ClosedFormIkResult result =
        solve_closed_form_inverse_kinematics(robot, test::tool_pose(robot, q), q);
    CHECK(result.full_stretch);
    REQUIRE(result.solutions.size() == 1);
    CHECK(result.solutions[0].pose_error <= kNearSingularIkPoseTol);
}
