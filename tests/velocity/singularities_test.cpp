// SPDX-License-Identifier: MIT
#include "velocity/singularities.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "model/dh.hpp"
#include "support/random_states.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/motion_fixtures.hpp"

using namespace robomech;
using robomech::test::max_abs;

namespace {

struct AtQ {
    ChainPoses poses;
    ChainScrews screws;
    double det_J = 0.0;
};

AtQ at(const Robot& robot, const Eigen::VectorXd& q) {
    AtQ a;
    a.poses = compute_forward_kinematics(robot, q);
    a.screws = compute_screws(robot, a.poses);
    a.det_J = *compute_jacobian_properties(compute_tool_jacobian(a.poses, a.screws)).determinant;
    return a;
}

// A random arm with a spherical wrist in the standard convention: a4 = a5 = d5 = 0 puts O4 = O5
// on the axes of joints 4, 5 and 6 (z3, z4, z5).
Robot spherical_wrist_arm(test::RandomStates& random) {
    Robot robot = random.chain(6, DhConvention::Standard);
    for (int i = 3; i < 6; ++i) robot.joints[i].dh.type = JointType::Revolute;
    for (int i = 3; i < 6; ++i) robot.joints[i].limits = {-kPi, kPi, 2, 4, 4};
    robot.joints[3].dh.a = 0.0;
    robot.joints[4].dh.a = 0.0;
    robot.joints[4].dh.d = 0.0;
    return robot;
}

Eigen::VectorXd with_joint(Eigen::VectorXd q, int joint, double value) {
    q[joint - 1] = value;
    return q;
}

// Whether some value + 2πk, k = -3..3, lies in [lo, hi]: by enumeration, not by is_within_limits.
bool some_turn_within(double value, double lo, double hi) {
    for (int k = -3; k <= 3; ++k)
        if (value + 2 * kPi * k >= lo && value + 2 * kPi * k <= hi) return true;
    return false;
}

// The course robot with a random offset of joint 3 (d3 = q3 + offset) and random limits of
// joint 3 on either side of the shoulder singularity q3 = -offset.
Robot course_robot_with_random_radial_arm(test::RandomStates& random) {
    Robot robot = load_default_robot();
    robot.joints[2].dh.d = random.uniform(-0.6, 0.6);
    const double lo = random.uniform(-1.0, 0.5);
    robot.joints[2].limits.q_min = lo;
    robot.joints[2].limits.q_max = lo + random.uniform(0.1, 1.0);
    return robot;
}

}  // namespace

TEST_CASE("Course robot: det J = -d3 cos q5, arm factor d3, wrist factor cos q5",
          "[singularities][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(471);
    for (int k = 0; k < 1000; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const AtQ a = at(robot, q);
        const WristDecoupling w = compute_wrist_decoupling(a.screws);
        const double d3 = joint_d(robot.joints[2].dh, q[2]);
        CAPTURE(q);
        REQUIRE(w.spherical_wrist);
        CHECK(max_abs(w.wrist_centre_0 - a.poses.M_0[4].p) < 1e-12);
        CHECK(w.arm_factor == Approx(d3).epsilon(1e-12));
        CHECK(w.wrist_factor == Approx(std::cos(q[4])).margin(1e-12));
        CHECK(a.det_J == Approx(-d3 * std::cos(q[4])).margin(1e-12));
        CHECK(a.det_J == Approx(-w.arm_factor * w.wrist_factor).margin(1e-12));
    }
}

TEST_CASE("Random spherical-wrist arms: det J = -arm factor · wrist factor", "[singularities]") {
    test::RandomStates random(472);
    for (int k = 0; k < 200; ++k) {
        const Robot robot = spherical_wrist_arm(random);
        const Eigen::VectorXd q = random.configuration(robot);
        const AtQ a = at(robot, q);
        const WristDecoupling w = compute_wrist_decoupling(a.screws);
        CAPTURE(k, q);
        REQUIRE(w.spherical_wrist);
        CHECK(a.det_J == Approx(-w.arm_factor * w.wrist_factor).epsilon(1e-10).margin(1e-13));
    }
}

TEST_CASE("No spherical wrist: a general 6-joint chain, or n ≠ 6", "[singularities]") {
    test::RandomStates random(473);
    const Robot general = random.chain(6);
    const Eigen::VectorXd q = random.configuration(general);
    CHECK_FALSE(compute_wrist_decoupling(at(general, q).screws).spherical_wrist);
    const Robot two = test::planar_2r(1, 1);
    const ChainPoses poses = compute_forward_kinematics(two, Eigen::VectorXd::Zero(2));
    CHECK_FALSE(compute_wrist_decoupling(compute_screws(two, poses)).spherical_wrist);
}

TEST_CASE("Course robot sweeps: det J follows q3 and q5 only", "[singularities][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(474);
    const Eigen::VectorXd q = random.configuration(robot);
    for (int joint = 1; joint <= 6; ++joint) {
        const JointLimits& limits = robot.joints[joint - 1].limits;
        std::vector<double> values;
        for (int k = 0; k <= 8; ++k)
            values.push_back(limits.q_min + k * (limits.q_max - limits.q_min) / 8);
        const std::vector<double> dets = compute_determinant_sweep(robot, q, joint, values);
        REQUIRE(dets.size() == values.size());
        for (std::size_t k = 0; k < values.size(); ++k) {
            Eigen::VectorXd q_k = q;
            q_k[joint - 1] = values[k];
            const double expected = -joint_d(robot.joints[2].dh, q_k[2]) * std::cos(q_k[4]);
            CAPTURE(joint, values[k]);
            CHECK(dets[k] == Approx(expected).margin(1e-12));
        }
    }
    CHECK_THROWS_AS(compute_determinant_sweep(robot, q, 7, {0.0}), std::out_of_range);
}

TEST_CASE("Course robot: the wrist is singular at q5 = ±90°, within its limits, Z3 ∥ Z5",
          "[singularities][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(475);
    for (int k = 0; k < 200; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const WristSingularity wrist = find_wrist_singularity(robot, q);
        CAPTURE(q);
        REQUIRE(wrist.found);
        CHECK(wrist.joint == 5);
        CHECK(wrist.values[0] == Approx(kPi / 2).margin(kKinematicsTol));
        CHECK(wrist.values[1] == Approx(-kPi / 2).margin(kKinematicsTol));
        CHECK(wrist.within_limits[0]);
        CHECK(wrist.within_limits[1]);
        CHECK(wrist.axes_aligned);
        CHECK(max_abs(wrist.q_singular - with_joint(q, 5, kPi / 2)) < kKinematicsTol);
        CHECK(at(robot, wrist.q_singular).det_J == Approx(0.0).margin(kKinematicsTol));
    }
}

TEST_CASE("Random spherical-wrist arms: det J = 0 at both wrist values, A sin(q5 - q5*) around",
          "[singularities]") {
    test::RandomStates random(476);
    int checked_shape = 0;
    for (int k = 0; k < 200; ++k) {
        Robot robot = spherical_wrist_arm(random);
        const double lo = random.uniform(-kPi, kPi);
        robot.joints[4].limits.q_min = lo;
        robot.joints[4].limits.q_max = lo + random.uniform(0.2, 4.0);
        const Eigen::VectorXd q = random.configuration(robot);
        const WristSingularity wrist = find_wrist_singularity(robot, q);
        CAPTURE(k, q);
        REQUIRE(wrist.found);
        CHECK(std::abs(wrist.values[0]) <= kPi / 2);
        CHECK(std::abs(std::abs(wrist.values[0] - wrist.values[1]) - kPi) < kKinematicsTol);
        for (int v = 0; v < 2; ++v) {
            CHECK(at(robot, with_joint(q, 5, wrist.values[v])).det_J ==
                  Approx(0.0).margin(kKinematicsTol));
            CHECK(wrist.within_limits[v] == some_turn_within(wrist.values[v],
                                                             robot.joints[4].limits.q_min,
                                                             robot.joints[4].limits.q_max));
        }
        const double q5 = wrist.q_singular[4];
        CHECK(at(robot, wrist.q_singular).det_J == Approx(0.0).margin(kKinematicsTol));
        CHECK(max_abs(wrist.q_singular - with_joint(q, 5, q5)) == 0.0);
        if (wrist.within_limits[0] || wrist.within_limits[1]) {
            CHECK(q5 >= robot.joints[4].limits.q_min);
            CHECK(q5 <= robot.joints[4].limits.q_max);
        }
        // det J = -det C · det B, det C does not move with q5 and det B = a cos δ + b sin δ:
        // det J(q5* + ε) = A sin ε with A its value a quarter turn on, nonzero next to q5*.
        const double A = at(robot, with_joint(q, 5, q5 + kPi / 2)).det_J;
        if (std::abs(A) < 1e-3) continue;
        ++checked_shape;
        for (const double epsilon : {-0.3, -1e-2, 1e-3, 0.2, 1.0}) {
            const double det_J = at(robot, with_joint(q, 5, q5 + epsilon)).det_J;
            CAPTURE(epsilon, A);
            CHECK(det_J == Approx(A * std::sin(epsilon)).margin(kKinematicsTol));
            CHECK(std::abs(det_J) > 1e3 * kKinematicsTol);
        }
    }
    CHECK(checked_shape > 150);
}

TEST_CASE("No wrist singularity to find without a spherical wrist", "[singularities]") {
    test::RandomStates random(477);
    const Robot general = random.chain(6);
    CHECK_FALSE(find_wrist_singularity(general, random.configuration(general)).found);
    CHECK_FALSE(find_shoulder_singularity(general, random.configuration(general)).found);
    const Robot two = test::planar_2r(1, 1);
    CHECK_FALSE(find_wrist_singularity(two, Eigen::VectorXd::Zero(2)).found);
    CHECK_FALSE(find_shoulder_singularity(two, Eigen::VectorXd::Zero(2)).found);
}

TEST_CASE("Course robot: the shoulder singularity is q3 = -0.5 m (d3 = 0), out of reach",
          "[singularities][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(478);
    for (int k = 0; k < 50; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const ShoulderSingularity shoulder = find_shoulder_singularity(robot, q);
        CAPTURE(q);
        REQUIRE(shoulder.found);
        CHECK_FALSE(shoulder.within_limits);
        CHECK(max_abs(shoulder.q_singular - with_joint(q, 3, -0.5)) < kPoseTol);
        CHECK(joint_d(robot.joints[2].dh, shoulder.q_singular[2]) == Approx(0.0).margin(kPoseTol));
        CHECK(at(robot, shoulder.q_singular).det_J == Approx(0.0).margin(kKinematicsTol));
    }
}

TEST_CASE(
    "Course robot, random radial offset and limits: shoulder at q3 = -offset, reachable "
    "when the limits hold it",
    "[singularities]") {
    test::RandomStates random(479);
    int reachable = 0, unreachable = 0;
    for (int k = 0; k < 100; ++k) {
        const Robot robot = course_robot_with_random_radial_arm(random);
        const Eigen::VectorXd q = random.configuration(robot);
        const ShoulderSingularity shoulder = find_shoulder_singularity(robot, q);
        const double root = -robot.joints[2].dh.d;
        const JointLimits& limits = robot.joints[2].limits;
        CAPTURE(k, q, root, limits.q_min, limits.q_max);
        REQUIRE(shoulder.found);
        CHECK(shoulder.within_limits == (root >= limits.q_min && root <= limits.q_max));
        (shoulder.within_limits ? reachable : unreachable) += 1;
        CHECK(shoulder.q_singular[2] == Approx(root).margin(kPoseTol));
        CHECK(at(robot, shoulder.q_singular).det_J == Approx(0.0).margin(kKinematicsTol));
        // det J = -d3 cos q5: next to it, d3 = ε.
        for (const double epsilon : {-1e-2, 1e-3}) {
            const Eigen::VectorXd next = with_joint(shoulder.q_singular, 3, root + epsilon);
            CHECK(at(robot, next).det_J ==
                  Approx(-epsilon * std::cos(next[4])).margin(kKinematicsTol));
        }
    }
    CHECK(reachable > 10);
    CHECK(unreachable > 10);
}

TEST_CASE(
    "Random spherical-wrist arms: where the shoulder search ends, W is on axis 1 and "
    "det J = 0, and next to it det J ≠ 0",
    "[singularities]") {
    test::RandomStates random(480);
    int found = 0;
    for (int k = 0; k < 100; ++k) {
        const Robot robot = spherical_wrist_arm(random);
        const Eigen::VectorXd q = random.configuration(robot);
        const ShoulderSingularity shoulder = find_shoulder_singularity(robot, q);
        if (!shoulder.found) continue;
        ++found;
        CAPTURE(k, q, shoulder.q_singular);
        const AtQ there = at(robot, shoulder.q_singular);
        // Standard convention, a4 = a5 = d5 = 0: W = O4, and axis 1 is Z0 through the origin.
        CHECK(there.poses.M_0[4].p.head<2>().norm() < 1e3 * kOnAxisTolerance);
        CHECK(there.det_J == Approx(0.0).margin(kKinematicsTol));
        CHECK(max_abs(shoulder.q_singular - with_joint(with_joint(q, 2, shoulder.q_singular[1]), 3,
                                                       shoulder.q_singular[2])) == 0.0);
        if (shoulder.within_limits)
            for (int j = 2; j <= 3; ++j) {
                CHECK(shoulder.q_singular[j - 1] >= robot.joints[j - 1].limits.q_min);
                CHECK(shoulder.q_singular[j - 1] <= robot.joints[j - 1].limits.q_max);
            }
        const double next =
            at(robot, with_joint(shoulder.q_singular, 3, shoulder.q_singular[2] + 1e-2)).det_J;
        CHECK(std::abs(next) > 1e3 * kKinematicsTol);
    }
    CHECK(found > 10);
}

TEST_CASE("Determinant range: the course robot's det J depends on q3 and q5 alone",
          "[singularities][course]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(481);
    const Eigen::VectorXd q = random.configuration(robot);
    for (int joint = 1; joint <= 6; ++joint) {
        const DeterminantRange range = compute_determinant_range(robot, q, joint, 24);
        const std::vector<double> dets = compute_determinant_sweep(
            robot, q, joint,
            {robot.joints[joint - 1].limits.q_min, robot.joints[joint - 1].limits.q_max});
        CAPTURE(joint);
        CHECK(range.depends_on_joint == (joint == 3 || joint == 5));
        CHECK(range.smallest <= std::min(dets[0], dets[1]) + kKinematicsTol);
        CHECK(range.largest >= std::max(dets[0], dets[1]) - kKinematicsTol);
        if (joint == 5) {  // -d3 cos q5 over a whole turn: ±d3
            const double d3 = joint_d(robot.joints[2].dh, q[2]);
            CHECK(range.smallest == Approx(-d3).margin(kKinematicsTol));
            CHECK(range.largest == Approx(d3).margin(kKinematicsTol));
        }
    }
    CHECK_THROWS_AS(compute_determinant_range(robot, q, 0, 24), std::out_of_range);
    CHECK_THROWS_AS(compute_determinant_range(robot, q, 1, 0), std::out_of_range);
}
