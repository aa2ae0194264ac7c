// SPDX-License-Identifier: MIT
// The joint state lessons 3 and 4 start from, and how their command lines set it: --q (course
// units), --qd (°/s or m/s), --qdd in lesson 4 (°/s² or m/s²), and the inverse's --tiny and
// --damping. Options left out take the lesson's defaults (course_notes.hpp), inside the limits.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lesson/lesson_cli.hpp"
#include "model/robot.hpp"
#include "velocity/inverse_velocity.hpp"

namespace robomech {

// The options' texts as typed: parsed once the robot is known.
struct LessonStateTexts {
    std::vector<std::string> q, qd, qdd;
    std::string tiny, damping;
};

struct LessonState {
    Eigen::VectorXd q;    // rad or m
    Eigen::VectorXd qd;   // rad/s or m/s
    Eigen::VectorXd qdd;  // rad/s² or m/s² (the defaults when --qdd is not an option)
    InverseKinematicsOptions inverse;
    bool qd_given = false, qdd_given = false;  // false: the lesson's defaults were taken
};

// Adds --q, --qd, --tiny, --damping and, when `with_accelerations`, --qdd.
void add_lesson_state_options(LessonCli& cli, LessonStateTexts& texts, bool with_accelerations);

// Parses the texts against the robot (counts, units, ranges, limits): InputError naming the
// option and what it allows.
LessonState parse_lesson_state(const Robot& robot, const LessonStateTexts& texts);

}  // namespace robomech
