// SPDX-License-Identifier: MIT
// The course notes' own printed formulas, transcribed as printed (slips included), so a lesson
// can evaluate them next to the library's result and say in one line where the notes differ.
// They describe the course robot only: is_course_robot() tells whether a robot has its DH table.
// In the notes h and w stand for the carriage height d2 = q2 + 0.80 m and the arm length
// d3 = q3 + 0.50 m; we read them so.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "lesson/course_notes_formula.hpp"
#include "model/robot.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// Part 1 is evaluated at a configuration, against the library's poses there.
struct Part1State {
    Eigen::VectorXd q;  // SI
    ChainPoses poses;   // compute_forward_kinematics(course_robot, q)
};

// Part 1: M01 ... M56 and M02 ... M06 as printed; the correct value of M(i,j) is the library's
// pose of frame j in frame i at the state (compute_relative_pose).
std::vector<CourseNotesFormula<Part1State>> course_notes_part1_frames(const Robot& course_robot);

// Prints the Part 1 matrices that differ at q (one line each, with the largest entry's gap);
// returns them as JSON (print_course_notes).
nlohmann::json print_course_notes_part1(const Robot& course_robot, const Part1State& state);

// The worked example's initial configuration Qin = [-90°, 0.10 m, 0.40 m, 60°, 50°, 20°] (SI).
Eigen::VectorXd worked_example_q_initial();

// The worked example's goal pose of the tool: position (0.12, 1.23, 1.30) m, orientation
// XYZ = (180°, 0°, 11°), i.e. R = Rx(180°) Ry(0°) Rz(11°).
Eigen::Matrix4d worked_example_goal_pose();

// The configuration a lesson starts from without --q: Qin for the course robot; for any other
// robot each q = 0 where its range allows it, else the middle of the range.
Eigen::VectorXd default_lesson_configuration(const Robot& robot);

// Part 2: the four columns NS1..NS4 of the notes' hand table of inverse-kinematics solutions,
// evaluated as printed from the goal of frame 6 (M06 = M0t·M6t⁻¹) with R36 = R03⁻¹ R06.
std::vector<Eigen::VectorXd> course_notes_part2_solutions(const Robot& course_robot,
                                                          const Eigen::Matrix4d& M_0_6);

// Part 2's hand table as formulas: one per column NS1..NS4, evaluated at the library's inverse
// kinematics of a goal (solve_paul_inverse_kinematics). The printed value is the tool pose the
// printed column reaches, the correct value is the goal itself.
std::vector<CourseNotesFormula<PaulIkResult>> course_notes_part2_hand_table(
    const Robot& course_robot);

// Prints, for each column that misses the goal, the joints in which it differs from the
// library's solution of the same arm and by how much its tool pose misses; returns the columns as
// JSON (print_course_notes).
nlohmann::json print_course_notes_part2(const Robot& course_robot, const PaulIkResult& paul);

// The joint velocities and accelerations lessons 3 and 4 show without --qd / --qdd: on the course
// robot a mix of every joint well inside its limits; elsewhere half of each limit, alternating.
Eigen::VectorXd default_lesson_velocities(const Robot& robot);
Eigen::VectorXd default_lesson_accelerations(const Robot& robot);

// True when the robot has the course robot's joint types and DH constants (1e-12).
bool is_course_robot(const Robot& robot);

// ---- Part 3: velocity and acceleration, as printed ------------------------------------------

// The library's results at one state of the course robot, against which the printed Part 3
// formulas are evaluated. `accelerations` may be left empty for the velocity formulas.
struct Part3State {
    Eigen::VectorXd q, qd, qdd;  // SI
    ChainPoses poses;
    ChainScrews screws;
    ChainVelocities velocities;
    ChainAccelerations accelerations;
};

// Part 3, screw and velocity matrices, the TCP's velocity, the Jacobian and its inverse.
std::vector<CourseNotesFormula<Part3State>> course_notes_part3_velocity(const Robot& course_robot);
// Part 3, acceleration matrices and the TCP's acceleration.
std::vector<CourseNotesFormula<Part3State>> course_notes_part3_acceleration(
    const Robot& course_robot);

// Print the Part 3 table at the state and the slips that show there (print_course_notes); return
// the formulas as JSON. The acceleration formulas need `state.accelerations`.
nlohmann::json print_course_notes_part3_velocity(const Robot& course_robot,
                                                 const Part3State& state);
nlohmann::json print_course_notes_part3_acceleration(const Robot& course_robot,
                                                     const Part3State& state);

}  // namespace robomech
