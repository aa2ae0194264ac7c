// SPDX-License-Identifier: MIT
// What the report shows of each lesson besides its figures and cross-checks: the course's
// formulas (in its notation, as docs/notation.md maps it) and the lesson's numbers as tables —
// the DH table, M0n and M0t, the four IK solutions, the Jacobian, the trajectory times, the
// joint actions. Everything is read from the lesson's JSON (SI) and shown in course units
// (degrees for revolute joints, metres for prismatic). A field a lesson does not write is
// left out, never guessed; a lesson the report does not know gets no body of its own.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "model/robot.hpp"

namespace robomech {

struct SectionContext {
    const Robot& robot;
    bool course_robot = true;
    std::string paul_mismatch;  // empty when Paul's closed form applies to the robot
};

// The HTML of lesson `lesson_name`'s section body (formulas, numbers, tables) from its JSON.
std::string make_lesson_body(const SectionContext& context, const std::string& lesson_name,
                             const nlohmann::json& lesson_json);

// The DH table of the robot lesson 1 ran on (as it prints it), HTML, from its JSON's
// "dh_convention" and "dh_table" (SI); empty when the JSON holds no readable table.
std::string make_dh_table(const nlohmann::json& lesson01_json);

}  // namespace robomech
