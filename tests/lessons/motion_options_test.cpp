// SPDX-License-Identifier: MIT
// The motion options lessons 2 and 5-7 share: the defaults where an option is left out, course
// units in and SI out, one set of bounds whichever options a lesson offers, and errors that name
// the option and its range.
#include "lesson/motion_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "math/euler_angles.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {

using Arguments = std::vector<std::string>;

// The choices of the lessons that offer motion options, as their main() makes them.
MotionOptionChoice choose_like_lesson(int lesson) {
    MotionOptionChoice choice;
    choice.pose = true;
    if (lesson == 2) return choice;
    choice.q_final = choice.profile = choice.frames = true;
    if (lesson == 5) return choice;
    choice.payload = choice.motors = choice.mass_from_meshes = true;
    return choice;
}

// What a lesson's main() does: declare the options, parse the command line, read the values.
MotionValues read_values(const MotionOptionChoice& choice, Arguments arguments) {
    LessonCli cli("motion_options_test", "test");
    const MotionOptions options(cli, choice);
    std::reverse(arguments.begin(), arguments.end());  // CLI11 takes a vector last-first
    cli.app().parse(arguments);
    return options.read(load_default_robot());
}

std::string help_of(const MotionOptionChoice& choice, const std::string& option) {
    LessonCli cli("motion_options_test", "test");
    const MotionOptions options(cli, choice);
    return cli.app().get_option(option)->get_description();
}

Arguments with(Arguments first, const Arguments& second) {
    first.insert(first.end(), second.begin(), second.end());
    return first;
}

}  // namespace

TEST_CASE("Motion options: defaults where nothing is given", "[motion_options]") {
    const Robot robot = load_default_robot();
    for (const int lesson : {2, 5, 7}) {
        CAPTURE(lesson);
        MotionOptionChoice choice = choose_like_lesson(lesson);
        choice.default_frames = 777;
        const MotionValues values = read_values(choice, {});
        CHECK(values.q_initial == default_lesson_configuration(robot));
        CHECK_FALSE(values.goal_pose);
        CHECK_FALSE(values.q_final);
        CHECK(values.goal_option() == "--q");
        CHECK(values.profile == ProfileKind::Quintic);
        CHECK(values.frames == 777);
        CHECK(values.payload == 1.0);
        CHECK(values.motors);
        CHECK(values.mesh_density == 0.0);
    }
}

TEST_CASE("Motion options: course units in, SI out", "[motion_options]") {
    const Robot robot = load_default_robot();
    const MotionValues values =
        read_values(choose_like_lesson(7), {"--q",         "30",
                                            "0.2",         "0.3",
                                            "10",          "20",
                                            "-40",         "--q-final",
                                            "-30",         "0.4",
                                            "0.5",         "0",
                                            "10",          "40",
                                            "--profile",   "trapezoidal",
                                            "--frames",    "3",
                                            "--payload",   "0.25",
                                            "--no-motors", "--mass-from-meshes",
                                            "2700"});
    const double deg = kPi / 180.0;
    Eigen::VectorXd q_expected(6), q_final_expected(6);
    q_expected << 30 * deg, 0.2, 0.3, 10 * deg, 20 * deg, -40 * deg;
    q_final_expected << -30 * deg, 0.4, 0.5, 0.0, 10 * deg, 40 * deg;
    CHECK((values.q_initial - q_expected).cwiseAbs().maxCoeff() <= kRoundingTol);
    REQUIRE(values.q_final);
    CHECK((*values.q_final - q_final_expected).cwiseAbs().maxCoeff() <= kRoundingTol);
    CHECK(values.goal_option() == "--q-final");
    CHECK(values.profile == ProfileKind::Trapezoidal);
    CHECK(values.frames == 3);
    CHECK(values.payload == 0.25);
    CHECK_FALSE(values.motors);
    CHECK(values.mesh_density == 2700.0);
    // The lesson's robot carries the payload ratio (the meshes' masses are lesson 6's and 7's
    // tests, here they would only slow the test down).
    MotionValues without_meshes = values;
    without_meshes.mesh_density = 0.0;
    CHECK(make_lesson_robot(robot, without_meshes).payload.ratio == 0.25);
    CHECK(robot.payload.ratio == 1.0);
}

TEST_CASE("Motion options: a goal pose's plan ends on the pose (forward kinematics)",
          "[motion_options]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(20261219);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q_goal = random.configuration(robot);
        const Eigen::Matrix4d M_0_t = compute_forward_kinematics(robot, q_goal).M_0_t.to_matrix();
        const Eigen::Vector3d angles =
            to_euler_angles(EulerConvention::ZYZ, M_0_t.topLeftCorner<3, 3>()).branch_1 * 180.0 /
            kPi;
        Arguments pose = {"--pose", "--euler", "ZYZ"};
        pose.insert(pose.begin() + 1,
                    {fmt::format("{:.17g}", M_0_t(0, 3)), fmt::format("{:.17g}", M_0_t(1, 3)),
                     fmt::format("{:.17g}", M_0_t(2, 3)), fmt::format("{:.17g}", angles[0]),
                     fmt::format("{:.17g}", angles[1]), fmt::format("{:.17g}", angles[2])});
        CAPTURE(trial, q_goal.transpose(), pose);
        const MotionValues values =
            read_values(choose_like_lesson(5), with(pose, {"--profile", "septic"}));
        REQUIRE(values.goal_pose);
        CHECK(values.goal_option() == "--pose");
        CHECK((*values.goal_pose - M_0_t).cwiseAbs().maxCoeff() <= kPoseTol);
        if ((q_goal - values.q_initial).cwiseAbs().maxCoeff() < 1e-3) continue;
        const LessonMotion motion = plan_lesson_motion(robot, values);
        const Eigen::Matrix4d reached =
            compute_forward_kinematics(robot, motion.q_final).M_0_t.to_matrix();
        CHECK((reached - M_0_t).cwiseAbs().maxCoeff() <= kPoseTol);
        REQUIRE(motion.plan.setting_joint >= 0);
        CHECK(motion.plan.joints[motion.plan.setting_joint].profile.kind == ProfileKind::Septic);
    }
}

TEST_CASE("Motion options: --frames has the same bounds whichever lesson", "[motion_options]") {
    const std::string range = fmt::format("--frames: must be a whole number from {} to {}, got ",
                                          kMinLessonFrames, kMaxLessonFrames);
    const std::string allowed = fmt::format("({} to {})", kMinLessonFrames, kMaxLessonFrames);
    CHECK(kMinLessonFrames == 3);
    for (const int lesson : {5, 6, 7}) {
        CAPTURE(lesson);
        MotionOptionChoice choice = choose_like_lesson(lesson == 6 ? 7 : lesson);
        choice.frames_help = "Samples, lesson " + std::to_string(lesson);
        CHECK_THAT(help_of(choice, "--frames"), Contains(allowed) && Contains("every lesson"));
        for (const int frames : {-5, 0, 1, 2, kMaxLessonFrames + 1}) {
            CAPTURE(frames);
            CHECK_THROWS_WITH(read_values(choice, {"--frames", std::to_string(frames)}),
                              Contains(range + std::to_string(frames)));
        }
        CHECK(read_values(choice, {"--frames", "3"}).frames == 3);
        CHECK(read_values(choice, {"--frames", std::to_string(kMaxLessonFrames)}).frames ==
              kMaxLessonFrames);
    }
}

TEST_CASE("Motion options: bad values name the option and what it takes", "[motion_options]") {
    const MotionOptionChoice choice = choose_like_lesson(7);
    CHECK_THROWS_WITH(read_values(choice, {"--payload", "1.5"}),
                      Contains("--payload: the payload ratio must lie in [0, 1], got 1.5"));
    CHECK_THROWS_WITH(read_values(choice, {"--payload", "-0.25"}),
                      Contains("--payload: the payload ratio must lie in [0, 1], got -0.25"));
    CHECK_THROWS_WITH(read_values(choice, {"--mass-from-meshes", "0"}),
                      Contains("--mass-from-meshes: expected a density in [1, 1e5] kg/m³, got 0"));
    CHECK_THROWS_WITH(read_values(choice, {"--profile", "linear"}),
                      Contains("--profile: unknown profile 'linear'"));
    CHECK_THROWS_WITH(read_values(choice, {"--q-final", "0", "0.5"}),
                      Contains("--q-final: expected 6 values") && Contains("got 2"));
    CHECK_THROWS_WITH(read_values(choice, {"--q", "0", "0.5", "-0.1", "0", "0", "0"}),
                      Contains("--q: joint 3 (prismatic) value -0.1 m is outside its range"));
    CHECK_THROWS_WITH(
        read_values(choice, {"--pose", "0.5", "0.5", "1", "180", "0", "0", "--euler", "XYX"}),
        Contains("--euler: unknown Euler convention 'XYX'"));
    CHECK_THROWS_WITH(read_values(choice, {"--pose", "0.5", "0.5", "1", "180", "0", "0",
                                           "--q-final", "-90", "0.1", "0.4", "60", "50", "20"}),
                      Contains("--pose and --q-final: give the goal one way, not both"));
    // A motion of zero length is refused naming the option that set the goal.
    const Robot robot = load_default_robot();
    const MotionValues still =
        read_values(choice, {"--q", "-90", "0.1", "0.4", "60", "50", "20", "--q-final", "-90",
                             "0.1", "0.4", "60", "50", "20"});
    CHECK_THROWS_AS(plan_lesson_motion(robot, still), InputError);
    CHECK_THROWS_WITH(plan_lesson_motion(robot, still),
                      Contains("--q-final: the goal equals the start"));
}

TEST_CASE("Motion options: a lesson offers only the options it chose, and help says the units",
          "[motion_options]") {
    const MotionOptionChoice lesson2 = choose_like_lesson(2);
    CHECK_THROWS_AS(read_values(lesson2, {"--frames", "10"}), CLI::ParseError);
    CHECK_THROWS_AS(read_values(lesson2, {"--payload", "0.5"}), CLI::ParseError);
    CHECK_THROWS_AS(read_values(lesson2, {"--no-motors"}), CLI::ParseError);
    MotionOptionChoice choice = choose_like_lesson(5);
    choice.q_help = "Current configuration (default: the worked example's Qin)";
    CHECK_THAT(help_of(choice, "--q"), Contains("Current configuration") &&
                                           Contains("degrees for revolute") &&
                                           Contains("metres for prismatic"));
    CHECK_THAT(help_of(choice, "--q-final"), Contains("degrees for revolute"));
    CHECK_THAT(help_of(choice, "--pose"), Contains("(m)") && Contains("(degrees)"));
    for (const ProfileKind kind : all_profile_kinds())
        CHECK_THAT(help_of(choice, "--profile"), Contains(profile_kind_name(kind)));
}
