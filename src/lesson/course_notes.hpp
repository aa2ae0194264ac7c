// SPDX-License-Identifier: MIT
// The course notes' own printed formulas, transcribed as printed (slips included), so a lesson
// can evaluate them next to the library's result and say in one line where the notes differ.
// They describe the course robot only: is_course_robot() tells whether a robot has its DH table.
// In the notes h and w stand for the carriage height d2 = q2 + 0.80 m and the arm length
// d3 = q3 + 0.50 m; we read them so.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "model/robot.hpp"

namespace robomech {

struct PrintedFrame {
    std::string name;  // "M12", "M04", ...
    int from = 0;      // the matrix is the pose of frame `to` in frame `from`
    int to = 0;
    std::function<Eigen::Matrix4d(const Eigen::VectorXd& q)> printed;  // q in SI
    std::string slip;  // what differs from the DH table, in one line; empty when it is right
};

// Part 1: M01 ... M56 and M02 ... M06 as printed.
std::vector<PrintedFrame> course_notes_part1_frames(const Robot& course_robot);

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

// The joint velocities and accelerations lessons 3 and 4 show without --qd / --qdd: on the course
// robot a mix of every joint well inside its limits; elsewhere half of each limit, alternating.
Eigen::VectorXd default_lesson_velocities(const Robot& robot);
Eigen::VectorXd default_lesson_accelerations(const Robot& robot);

// True when the robot has the course robot's joint types and DH constants (1e-12).
bool is_course_robot(const Robot& robot);

}  // namespace robomech

// ---- Part 3: velocity and acceleration, as printed ------------------------------------------
// (Appended; the velocity headers are included here so the parts above stay as they were.)
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// The library's results at one state of the course robot, against which the printed Part 3
// formulas are evaluated. `accelerations` may be left empty for the velocity formulas.
struct Part3State {
    Eigen::VectorXd q, qd, qdd;  // SI
    ChainPoses poses;
    ChainScrews screws;
    ChainVelocities velocities;
    ChainAccelerations accelerations;
};

// One printed formula next to the one the library uses. `printed_value` and `correct_value`
// evaluate both at a state (as matrices of the same size); both are empty when the slip is in
// the words rather than in a formula that can be evaluated.
template <typename State>
struct PrintedStateFormula {
    std::string name;     // what it computes
    std::string printed;  // as printed in the notes
    std::string correct;  // as the library computes it
    std::string slip;     // one line; empty when the printed formula is right
    std::function<Eigen::MatrixXd(const State&)> printed_value;
    std::function<Eigen::MatrixXd(const State&)> correct_value;
};
using PrintedPart3Formula = PrintedStateFormula<Part3State>;

// Part 3, screw and velocity matrices, the TCP's velocity, the Jacobian and its inverse.
std::vector<PrintedPart3Formula> course_notes_part3_velocity(const Robot& course_robot);
// Part 3, acceleration matrices and the TCP's acceleration.
std::vector<PrintedPart3Formula> course_notes_part3_acceleration(const Robot& course_robot);

}  // namespace robomech
