// SPDX-License-Identifier: MIT
#include "lesson/motion_options.hpp"

#include <fmt/format.h>

#include "io/course_units.hpp"
#include "io/pose_input.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/mesh_masses.hpp"
#include "math/input_error.hpp"

namespace robomech {

namespace {

// "trapezoidal, quintic, ... or septic", from the library's own list.
std::string describe_profile_names() {
    const std::vector<ProfileKind>& kinds = all_profile_kinds();
    std::string names;
    for (std::size_t k = 0; k < kinds.size(); ++k)
        names += (k == 0                  ? ""
                  : k + 1 == kinds.size() ? " or "
                                          : ", ") +
                 std::string(profile_kind_name(kinds[k]));
    return names;
}

void check_frames(int frames) {
    if (frames < kMinLessonFrames || frames > kMaxLessonFrames)
        throw InputError(fmt::format("--frames: must be a whole number from {} to {}, got {}",
                                     kMinLessonFrames, kMaxLessonFrames, frames));
}

void check_payload(double payload) {
    if (!(payload >= 0.0 && payload <= 1.0))
        throw InputError(
            fmt::format("--payload: the payload ratio must lie in [0, 1], got {}", payload));
}

}  // namespace

std::string MotionValues::goal_option() const {
    return goal_pose ? "--pose" : q_final ? "--q-final" : "--q";
}

MotionOptions::MotionOptions(LessonCli& cli, MotionOptionChoice choice)
    : choice_(std::move(choice)), frames_(choice_.default_frames) {
    CLI::App& app = cli.app();
    cli.add_joint_values_option("--q", q_text_, choice_.q_help);
    if (choice_.q_final)
        cli.add_joint_values_option("--q-final", q_final_text_,
                                    "Final configuration (default: from the goal pose)");
    if (choice_.pose) {
        app.add_option("--pose", pose_text_, choice_.pose_help)->expected(1, 6)->allow_extra_args();
        app.add_option("--euler", euler_name_, "Euler convention of --pose: XYZ, ZXZ or ZYZ")
            ->capture_default_str();
    }
    if (choice_.profile)
        app.add_option("--profile", profile_name_, "Motion law: " + describe_profile_names())
            ->capture_default_str();
    if (choice_.frames)
        app.add_option("--frames", frames_,
                       fmt::format("{} ({} to {}), the same bounds in every lesson",
                                   choice_.frames_help, kMinLessonFrames, kMaxLessonFrames))
            ->capture_default_str();
    if (choice_.payload)
        app.add_option("--payload", payload_, "Payload ratio p in [0, 1] (1 = full load)")
            ->capture_default_str();
    if (choice_.motors)
        app.add_flag("--no-motors", no_motors_, "Leave the motors' rotor inertia (armature) out");
    if (choice_.mass_from_meshes) add_mass_from_meshes_option(cli, density_text_);
}

MotionValues MotionOptions::read(const Robot& robot) const {
    MotionValues values;
    values.frames = frames_;
    if (choice_.frames) check_frames(values.frames);
    values.payload = payload_;
    check_payload(values.payload);
    values.motors = !no_motors_;
    values.mesh_density = parse_mass_from_meshes(density_text_);
    values.profile = parse_profile_kind(profile_name_, "--profile");
    values.q_initial = q_text_.empty() ? default_lesson_configuration(robot)
                                       : parse_joint_values(robot, q_text_, "--q");
    if (!pose_text_.empty())
        values.goal_pose = parse_pose_with_euler_angles(pose_text_, euler_name_, "--pose");
    if (!q_final_text_.empty())
        values.q_final = parse_joint_values(robot, q_final_text_, "--q-final");
    if (values.goal_pose && values.q_final)
        throw InputError("--pose and --q-final: give the goal one way, not both");
    return values;
}

Robot make_lesson_robot(const Robot& robot_file, const MotionValues& values) {
    return with_payload_ratio(apply_mass_from_meshes(robot_file, values.mesh_density),
                              values.payload);
}

LessonMotion plan_lesson_motion(const Robot& robot, const MotionValues& values) {
    const LessonMotion motion = plan_lesson_motion(robot, values.profile, values.q_initial,
                                                   values.goal_pose, values.q_final);
    check_motion_has_length(robot, motion.q_initial, motion.q_final, values.goal_option());
    return motion;
}

}  // namespace robomech
