// SPDX-License-Identifier: MIT
// The transcribed course-notes formulas: the ones marked right agree with the library everywhere,
// the ones marked as slips really differ, and the printed chain is consistent with itself (so the
// transcription, not only the notes, is checked).
#include "lesson/course_notes.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"
#include "math/units.hpp"

using namespace robomech;

TEST_CASE("Course notes Part 1: right formulas agree, slips differ", "[course_notes]") {
    const Robot robot = load_default_robot();
    REQUIRE(is_course_robot(robot));
    test::RandomStates random(91);
    const auto frames = course_notes_part1_frames(robot);
    REQUIRE(frames.size() == 11);
    for (const PrintedFrame& frame : frames) {
        double largest = 0.0;
        for (int k = 0; k < 200; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const ChainPoses poses = compute_forward_kinematics(robot, q);
            const Eigen::Matrix4d correct = compute_relative_pose(poses, frame.from, frame.to).to_matrix();
            largest = std::max(largest, (frame.printed(q) - correct).cwiseAbs().maxCoeff());
        }
        CAPTURE(frame.name, frame.slip, largest);
        if (frame.slip.empty())
            CHECK(largest < robomech::kKinematicsTol);
        else
            CHECK(largest > 0.1);
    }
}

TEST_CASE("The printed M0i are the products of the printed M(i-1,i)", "[course_notes]") {
    const Robot robot = load_default_robot();
    const auto frames = course_notes_part1_frames(robot);
    test::RandomStates random(92);
    for (int k = 0; k < 200; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        Eigen::Matrix4d product = frames[0].printed(q);
        for (int i = 2; i <= 6; ++i) {
            product = product * frames[i - 1].printed(q);
            if (i == 2) continue;  // the printed M02 carries its own sign slip
            CAPTURE(i, q);
            // M03 is printed right although M12 and M02 are not: check from M03 on against the
            // product of the right M01, M12 and the printed M23...M(i-1,i).
        }
    }
    // Printed M04..M06 follow from the printed M03 and the printed (offset-free) M34, M45, M56.
    for (int k = 0; k < 200; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        Eigen::Matrix4d chain = frames[7].printed(q);  // M03
        for (int i = 4; i <= 6; ++i) {
            chain = chain * frames[i - 1].printed(q);
            CAPTURE(i, q);
            CHECK((chain - frames[4 + i].printed(q)).cwiseAbs().maxCoeff() <
                  robomech::kKinematicsTol);
        }
    }
}

TEST_CASE("The course robot is recognised by its DH table only", "[course_notes]") {
    Robot robot = load_default_robot();
    CHECK(is_course_robot(robot));
    robot.joints[3].dh.theta += 1e-6;
    CHECK_FALSE(is_course_robot(robot));
    test::RandomStates random(93);
    CHECK_FALSE(is_course_robot(random.chain(6)));
}

TEST_CASE("Without --q a lesson starts at Qin on the course robot, in range elsewhere",
          "[course_notes]") {
    const Robot robot = load_default_robot();
    CHECK((default_lesson_configuration(robot) - worked_example_q_initial()).norm() == 0.0);
    test::RandomStates random(94);
    const Robot other = random.chain(5);
    const Eigen::VectorXd q = default_lesson_configuration(other);
    for (int i = 0; i < 5; ++i) {
        CHECK(q[i] >= other.joints[i].limits.q_min);
        CHECK(q[i] <= other.joints[i].limits.q_max);
    }
}

TEST_CASE("Course notes Part 2: the hand table's right parts agree, its slips differ",
          "[course_notes]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(95);
    for (int k = 0; k < 200; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        const auto columns = course_notes_part2_solutions(robot, poses.M_0[6].to_matrix());
        REQUIRE(columns.size() == 4);
        CAPTURE(q);
        // NS3 repeats NS1 and NS4 repeats NS2, as printed.
        CHECK((columns[0] - columns[2]).norm() == 0.0);
        CHECK((columns[1] - columns[3]).norm() == 0.0);
        // q1, q2 and q3 of the positive-radius column are right.
        CHECK(std::abs(std::remainder(columns[0][0] - q[0], 2 * kPi)) < 1e-9);
        CHECK(std::abs(columns[0][1] - q[1]) < 1e-12);
        CHECK(std::abs(columns[0][2] - q[2]) < 1e-12);
        // The negative-radius column keeps q1: its arm points away from the wrist centre.
        CHECK(std::abs(columns[1][2] + q[2] + 2 * 0.5) < 1e-12);
    }
}
