// SPDX-License-Identifier: MIT
// The motion options of lessons 2 and 5-7, declared once with one set of bounds: --q, --q-final,
// --pose/--euler, --profile, --frames, --payload, --no-motors, --mass-from-meshes. A lesson's
// main() chooses which of them it offers (MotionOptionChoice); once the robot is known,
// MotionOptions::read gives the typed values in SI units, or throws InputError naming the option
// and what it takes. The parsing itself is the one of io/ (parse_joint_values,
// parse_pose_with_euler_angles, the strict numbers) and of lesson/mesh_masses.hpp.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lesson/lesson_cli.hpp"
#include "lesson/lesson_motion.hpp"
#include "model/robot.hpp"
#include "trajectory/profile.hpp"

namespace robomech {

// The fewest samples --frames takes in every lesson: lesson 6's power balance differentiates the
// energy by central differences, which need a sample on each side of an inner one.
constexpr int kMinLessonFrames = 3;

// Which motion options a lesson offers, and the words that are its own. --q is always offered.
struct MotionOptionChoice {
    std::string q_help = "Initial configuration (default: Qin)";
    bool q_final = false;  // --q-final V1..Vn
    bool pose = false;     // --pose x y z a b c and --euler
    std::string pose_help = "Goal of the tool: x y z (m) and Euler angles (degrees)";
    bool profile = false;  // --profile NAME
    bool frames = false;   // --frames N
    int default_frames = 201;
    std::string frames_help = "Samples along the motion";
    bool payload = false;           // --payload p
    bool motors = false;            // --no-motors
    bool mass_from_meshes = false;  // --mass-from-meshes DENSITY
};

// The typed values, SI units. What a lesson did not offer keeps its default.
struct MotionValues {
    Eigen::VectorXd q_initial;                 // --q, default default_lesson_configuration(robot)
    std::optional<Eigen::Matrix4d> goal_pose;  // --pose with --euler
    std::optional<Eigen::VectorXd> q_final;    // --q-final
    ProfileKind profile = ProfileKind::Quintic;
    int frames = 201;
    double payload = 1.0;       // the payload ratio p in [0, 1]
    bool motors = true;         // false with --no-motors
    double mesh_density = 0.0;  // kg/m³, 0 without --mass-from-meshes

    // The option that defines the goal, for messages: "--pose", "--q-final" or "--q".
    std::string goal_option() const;
};

class MotionOptions {
public:
    // Declares the chosen options on `cli` (before cli.run). The object must outlive the parse.
    MotionOptions(LessonCli& cli, MotionOptionChoice choice);
    // CLI11 writes into the members: a copy would not see the command line.
    MotionOptions(const MotionOptions&) = delete;
    MotionOptions& operator=(const MotionOptions&) = delete;

    // The typed values, once the command line is parsed and the robot known. InputError naming
    // the option and its range for a value outside it (--frames outside 3..kMaxLessonFrames,
    // --payload outside [0, 1], a density outside its range, an unknown profile, joint values
    // outside the joint ranges, a goal given both as --pose and as --q-final).
    MotionValues read(const Robot& robot) const;

    const MotionOptionChoice& choice() const { return choice_; }

private:
    MotionOptionChoice choice_;
    std::vector<std::string> q_text_, q_final_text_, pose_text_;
    std::string euler_name_ = "XYZ";
    std::string profile_name_ = "quintic";
    int frames_ = 0;
    double payload_ = 1.0;
    bool no_motors_ = false;
    std::string density_text_;
};

// The robot file's robot with the links' masses from the meshes (--mass-from-meshes) and the
// payload ratio (--payload) applied.
Robot make_lesson_robot(const Robot& robot_file, const MotionValues& values);

// From values.q_initial to the goal (--pose, --q-final or the worked example's) with the chosen
// profile, every joint synchronised (plan_lesson_motion); InputError naming the goal's option for
// a motion of zero length.
LessonMotion plan_lesson_motion(const Robot& robot, const MotionValues& values);

}  // namespace robomech
