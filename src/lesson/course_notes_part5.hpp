// SPDX-License-Identifier: MIT
// The course notes' Part 5 (dynamics) formulas as printed, slips included, each next to the
// formula the library uses, so lesson 6 can evaluate both at its state and say in one line where
// the notes differ.
//
// A naming difference that is not a slip: the notes call the 4x4 pseudo-inertia "I" and the 3x3
// inertia tensor "J"; the library follows Legnani and calls the pseudo-inertia J and the tensor I.
// The printed strings below keep the notes' letters.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "lesson/course_notes.hpp"
#include "math/pseudo_inertia_matrix.hpp"
#include "model/robot.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// One state of the course robot with everything the Part 5 formulas read, computed by the
// library (make_part5_state). SI throughout.
struct Part5State {
    Eigen::VectorXd q, qd, qdd;
    ChainPoses poses;
    ChainScrews screws;
    ChainVelocities velocities;
    ChainAccelerations accelerations;
    std::vector<PseudoInertiaMatrix> J_0;  // pseudo-inertias J0i, i = 1..n (index 0 zero)
    std::vector<Eigen::Matrix4d> J_in_0;   // their 4x4 views, for the notes' 4x4 formulas
};

Part5State make_part5_state(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd);

// Pseudo-inertias, mass matrix, the F vector, action matrices, joint actions, kinetic energy,
// gravity, equivalent inertia. The robot's gravity and payload are the ones the library uses;
// the motors' armature is left out (the notes have none).
std::vector<CourseNotesFormula<Part5State>> course_notes_part5_dynamics(const Robot& course_robot);

// Prints the Part 5 table at the state and the slips that show there (print_course_notes);
// returns the formulas as JSON.
nlohmann::json print_course_notes_part5(const Robot& course_robot, const Part5State& state);

}  // namespace robomech
