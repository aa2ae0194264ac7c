// SPDX-License-Identifier: MIT
// The transcribed course-notes formulas: the ones marked right agree with the library everywhere,
// the ones marked as slips really differ, and the printed chain is consistent with itself (so the
// transcription, not only the notes, is checked).
#include "lesson/course_notes.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("Course notes Part 1: right formulas agree, slips differ", "[course_notes]") {
    const Robot robot = load_default_robot();
    REQUIRE(is_course_robot(robot));
    test::RandomStates random(91);
    const auto frames = course_notes_part1_frames(robot);
    REQUIRE(frames.size() == 11);
    for (const CourseNotesFormula<Part1State>& frame : frames) {
        double largest = 0.0;
        for (int k = 0; k < 200; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Part1State state{q, compute_forward_kinematics(robot, q)};
            largest = std::max(
                largest,
                (frame.printed_value(state) - frame.correct_value(state)).cwiseAbs().maxCoeff());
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
    // The right value of M03 is the product of the right M01, M12, M23 (a check of the table's
    // correct readings), and the printed M04..M06 follow from the printed M03 and the printed
    // (offset-free) M34, M45, M56.
    for (int k = 0; k < 200; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Part1State state{q, compute_forward_kinematics(robot, q)};
        const Eigen::MatrixXd M_0_3 = frames[0].correct_value(state) *
                                      frames[1].correct_value(state) *
                                      frames[2].correct_value(state);
        CHECK((M_0_3 - frames[7].correct_value(state)).cwiseAbs().maxCoeff() <
              robomech::kKinematicsTol);
        Eigen::MatrixXd chain = frames[7].printed_value(state);  // M03
        for (int i = 4; i <= 6; ++i) {
            chain = chain * frames[i - 1].printed_value(state);
            CAPTURE(i, q);
            CHECK((chain - frames[4 + i].printed_value(state)).cwiseAbs().maxCoeff() <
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

TEST_CASE("Course notes Part 2: each printed column misses the goal the library's solutions reach",
          "[course_notes]") {
    const Robot robot = load_default_robot();
    const auto columns = course_notes_part2_hand_table(robot);
    REQUIRE(columns.size() == 4);
    test::RandomStates random(96);
    for (int k = 0; k < 100; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
        const PaulIkResult paul = solve_paul_inverse_kinematics(robot, goal, q);
        CAPTURE(q);
        for (const auto& column : columns) {
            CAPTURE(column.name);
            const Eigen::MatrixXd correct = column.correct_value(paul);
            CHECK((correct - goal).cwiseAbs().maxCoeff() == 0.0);
            // Every slip of the table shows: the printed column's tool pose is not the goal.
            CHECK((column.printed_value(paul) - correct).cwiseAbs().maxCoeff() > 1e-6);
        }
        // The correct value is the goal the library's four solutions reach (an independent route).
        for (const IkSolution& solution : paul.solutions)
            CHECK((compute_forward_kinematics(robot, solution.q).M_0_t.to_matrix() - goal)
                      .cwiseAbs()
                      .maxCoeff() < robomech::kPoseTol);
    }
}
