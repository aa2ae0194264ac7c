// SPDX-License-Identifier: MIT
// A student's hand-computed answers (docs/answers-format.md): a YAML file listing, for each
// exercise, what was given (a configuration, a goal, a motion) and the numbers the student found
// (M0i, the four IK solutions, T, the joint actions φ). This file only reads and checks the
// structure; the numbers are compared with the library by report/answer_checker. Values stay in
// the course units they were typed in (degrees for revolute joints, metres for prismatic), with
// the file, line and field they came from, because their count can only be checked once the
// robot is known. Tested in tests/report/answers_file_test.cpp (and fuzzed through parse_answers).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace robomech {

// Where a value was written, for messages: "SOURCE:LINE: field 'answers[2].q': ...".
struct AnswerLocation {
    std::string source;
    int line = 1;       // 1-based
    std::string field;  // "answers[2].q"
};

// "SOURCE:LINE: field 'FIELD': MESSAGE" as an InputError.
[[noreturn]] void fail_at(const AnswerLocation& where, const std::string& message);

// A list of numbers as typed, with where it was typed.
struct LocatedNumbers {
    std::vector<double> values;
    AnswerLocation where;
};

// M0i (frame 1..n) or M0t (the tool) at configuration q.
struct PoseAnswer {
    LocatedNumbers q;  // course units
    int frame = -1;    // 1..n; kToolFrame for M0t
    AnswerLocation frame_where;
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();  // the student's matrix (m for positions)
};
constexpr int kToolFrame = -1;

// The solutions of the inverse kinematics for a goal pose of the tool, in any order.
struct InverseKinematicsAnswer {
    Eigen::Matrix4d goal = Eigen::Matrix4d::Identity();  // M0t, checked to be rigid
    std::optional<LocatedNumbers> q_current;             // course units; decides free joints
    std::vector<LocatedNumbers> solutions;               // 1..4 rows, course units
};

// The synchronised motion time T from q_initial to q_final, optionally each joint's own T_i.
struct MotionTimeAnswer {
    std::string profile = "trapezoidal";  // a profile name of trajectory/profile
    AnswerLocation profile_where;
    LocatedNumbers q_initial;  // course units
    LocatedNumbers q_final;
    double T = 0.0;  // s
    std::optional<LocatedNumbers> T_joints;
};

// One joint's minimum time for a displacement under its limits.
struct JointTimeAnswer {
    int joint = 1;  // 1..n
    AnswerLocation joint_where;
    std::string profile = "trapezoidal";
    AnswerLocation profile_where;
    double displacement = 0.0;  // course units (° or m)
    double T = 0.0;             // s
};

// The joint actions φ at one instant (q, q̇, q̈), by inverse dynamics.
struct JointActionsAnswer {
    LocatedNumbers q;    // ° or m
    LocatedNumbers qd;   // °/s or m/s
    LocatedNumbers qdd;  // °/s² or m/s²
    bool gravity = true;
    bool armature = false;
    std::optional<double> payload_ratio;  // in [0, 1]; the robot's own when absent
    LocatedNumbers phi;                   // N m (revolute) or N (prismatic)
};

using AnswerBody = std::variant<PoseAnswer, InverseKinematicsAnswer, MotionTimeAnswer,
                                JointTimeAnswer, JointActionsAnswer>;

struct Answer {
    std::string name;        // as given, or "answer K" (1-based)
    std::string kind;        // pose, inverse_kinematics, motion_time, joint_time, joint_actions
    AnswerLocation where;    // the answer's own map
    double tolerance = 0.0;  // relative error accepted
    AnswerBody body;
};

struct AnswersFile {
    std::string source;
    double tolerance = 1e-3;  // the file's default relative tolerance
    std::vector<Answer> answers;
};

// The answer kinds, in the order docs/answers-format.md lists them.
const std::vector<std::string>& answer_kind_names();

constexpr double kDefaultAnswerTolerance = 1e-3;
constexpr std::size_t kMaxAnswersFileBytes = 1024u * 1024u;
constexpr std::size_t kMaxAnswers = 1000;

// Parses the text of an answers file; `source_name` names it in every message. Throws
// InputError "SOURCE:LINE: field 'answers[2].M': expected 4 rows of 4 numbers, got ..." on any
// mistake (not YAML, unknown key or kind, a missing field, a wrong matrix size, a value that
// is not a finite number). Never throws anything else.
AnswersFile parse_answers(const std::string& text, const std::string& source_name);

// Reads the file at `path` (InputError naming it when it cannot be read or is too large).
AnswersFile load_answers(const std::string& path);

}  // namespace robomech
