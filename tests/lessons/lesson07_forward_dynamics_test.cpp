// SPDX-License-Identifier: MIT
// Lesson 7 run as a student runs it.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lessons/lesson_test_support.hpp"
#include "math/euler_angles.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "render/animation_timing.hpp"
#include "render/mass_from_meshes.hpp"
#include "render/picture_checks.hpp"
#include "support/run_program.hpp"

using Catch::Matchers::Contains;

using namespace robomech::test;
namespace {

nlohmann::json run_and_read(std::vector<std::string> arguments, int expected_exit = 0,
                            const std::string& lesson = kLesson07) {
    const std::string folder = robomech::test::make_temporary_folder("lesson07");
    arguments.push_back("--json");
    arguments.push_back(folder + "/out.json");
    arguments.push_back("--output");
    arguments.push_back(folder + "/output");
    arguments.push_back("--no-figures");
    const auto result = robomech::test::run_program(lesson, arguments);
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == expected_exit);
    std::ifstream in(folder + "/out.json");
    nlohmann::json json = nlohmann::json::parse(in);
    std::filesystem::remove_all(folder);
    return json;
}
}  // namespace

TEST_CASE("Lesson 7 with dopri5 meets the acceptance tolerances", "[lesson07]") {
    const nlohmann::json json = run_and_read({"--feedback"});
    CHECK(json.at("solver") == "dopri5");
    CHECK(json.at("frames") == 5000);
    REQUIRE(json.at("tracking_error_max").size() == 6);
    for (const auto& error : json.at("tracking_error_max")) CHECK(error.get<double>() <= 1e-5);
    for (const auto& error : json.at("feedback_tracking_error_max"))
        CHECK(error.get<double>() <= 1e-6);
    CHECK(json.at("free_motion_energy_drift").get<double>() <= 1e-8);
    CHECK(json.at("simbody_motion_max_abs_diff").get<double>() <= 1e-6);
    CHECK(json.at("mass_matrix_start").size() == 6);
    CHECK(json.at("F_start").size() == 6);
    CHECK(json.at("steps").get<long>() > 10);
    CHECK(json.at("payload").get<double>() == 1.0);
    CHECK(json.at("motors").get<bool>());
    CHECK_FALSE(json.at("open_loop_unstable").get<bool>());
    CHECK(json.at("tracking_error_max_at_looser_tolerance").is_null());
    CHECK(json.at("all_passed").get<bool>());
}

TEST_CASE("Lesson 7 says which payload and motors it ran with, in its header and JSON",
          "[lesson07]") {
    const std::string folder = robomech::test::make_temporary_folder("lesson07-payload");
    const auto result = robomech::test::run_program(
        kLesson07, {"--payload", "0.25", "--no-motors", "--frames", "400", "--no-figures", "--json",
                    folder + "/out.json", "--output", folder + "/output"});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK_THAT(result.out, Contains("payload ratio p = 0.25, motors' armature left out"));
    std::ifstream in(folder + "/out.json");
    const nlohmann::json json = nlohmann::json::parse(in);
    CHECK(json.at("payload").get<double>() == 0.25);
    CHECK_FALSE(json.at("motors").get<bool>());
    std::filesystem::remove_all(folder);
}

TEST_CASE("Lesson 7 on a goal whose open-loop motion is unstable judges the integrator's error",
          "[lesson07]") {
    using namespace robomech;
    // This goal's open-loop motion drifts from the plan by far more than kOpenLoopTrackingTol:
    // nothing holds it, and the integrator's error grows along it. The lesson shows the error
    // shrinks with the solver's tolerance, and compares with Simbody on the computed-torque loop.
    const nlohmann::json json =
        run_and_read({"--pose", "0.2", "1.2", "1.3", "170", "10", "20", "--euler", "ZXZ"});
    REQUIRE(json.at("open_loop_unstable").get<bool>());
    const double error = to_vector(json.at("tracking_error_max")).maxCoeff();
    const double looser = to_vector(json.at("tracking_error_max_at_looser_tolerance")).maxCoeff();
    CHECK(error > kOpenLoopTrackingTol);
    CHECK(error <= kIntegrationErrorShrinkRatio * looser);
    CHECK(json.at("simbody_motion_max_abs_diff").get<double>() <= kIntegrationAgreementTol);
    bool judged = false, on_computed_torque = false;
    for (const auto& check : json.at("cross_checks")) {
        const std::string quantity = check.at("quantity");
        judged |= quantity.find("over the error at a 100x looser tolerance") != std::string::npos;
        on_computed_torque |= quantity.find("computed torque") != std::string::npos;
    }
    CHECK(judged);
    CHECK(on_computed_torque);
    CHECK(json.at("all_passed").get<bool>());
}

TEST_CASE("Lesson 7 shows F at a moving instant, split into its parts, each against Simbody",
          "[lesson07]") {
    const nlohmann::json json = run_and_read({"--frames", "201"});
    const nlohmann::json& moving = json.at("F_moving");
    CHECK(moving.at("t").get<double>() ==
          Approx(0.5 * json.at("T").get<double>()).margin(robomech::kTrajectoryExactTol));
    double largest_velocity_part = 0.0, scale = 1.0;
    for (std::size_t i = 0; i < 6; ++i) {
        CAPTURE(i);
        const double weight = moving.at("weight").at(i).get<double>();
        const double velocity = moving.at("velocity_products").at(i).get<double>();
        const double external = moving.at("external").at(i).get<double>();
        CHECK(external == 0.0);  // nothing pushes on the tool in lesson 7
        CHECK(moving.at("F").at(i).get<double>() ==
              Approx(weight + velocity + external).margin(robomech::kRoundingTol));
        largest_velocity_part = std::max(largest_velocity_part, std::abs(velocity));
        scale = std::max(scale, std::abs(moving.at("F").at(i).get<double>()));
    }
    // The robot moves at T/2, so the velocity products are there to see.
    CHECK(largest_velocity_part > 1e-3);
    CHECK(moving.at("simbody_weight_max_abs_diff").get<double>() <= robomech::kDynamicsTol * scale);
    CHECK(moving.at("simbody_velocity_products_max_abs_diff").get<double>() <=
          robomech::kDynamicsTol * scale);
    CHECK(json.at("all_passed").get<bool>());
}

TEST_CASE("Lesson 7 gives q̈ at Qin by M⁻¹(F + φ) and by the articulated-body recursion",
          "[lesson07]") {
    const nlohmann::json json = run_and_read({"--frames", "201"});
    const nlohmann::json& start = json.at("qdd_start");
    REQUIRE(start.at("mass_matrix").size() == 6);
    REQUIRE(start.at("articulated_body").size() == 6);
    double largest_qdd = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < 6; ++i) {
        const double by_m = start.at("mass_matrix").at(i).get<double>();
        const double by_recursion = start.at("articulated_body").at(i).get<double>();
        CHECK(start.at("phi").at(i).get<double>() == 0.0);  // the motors let go
        largest_qdd = std::max(largest_qdd, std::abs(by_m));
        largest = std::max(largest, std::abs(by_recursion - by_m));
    }
    // The robot falls: the routes agree on a q̈ that is not zero.
    CHECK(largest_qdd > 1e-3);
    const double scale = std::max(1.0, largest_qdd);
    CHECK(largest <= robomech::kDynamicsTol * scale);
    CHECK(start.at("routes_max_abs_diff").get<double>() ==
          Approx(largest).margin(robomech::kRoundingTol * scale));
    CHECK(start.at("simbody_max_abs_diff").get<double>() <= robomech::kDynamicsTol * scale);
    CHECK(json.at("all_passed").get<bool>());
}

TEST_CASE("Lesson 7 integrates a motion of another robot from --q to --q-final", "[lesson07]") {
    const std::string planar = std::string(ROBOMECH_SOURCE_DIR) + "/robots/planar_3r_standard.yaml";
    const nlohmann::json json =
        run_and_read({"--robot", planar, "--q", "0", "10", "-20", "--q-final", "40", "-30", "25",
                      "--frames", "400", "--feedback"});
    REQUIRE(json.at("tracking_error_max").size() == 3);
    for (const auto& error : json.at("tracking_error_max")) CHECK(error.get<double>() <= 1e-5);
    for (const auto& error : json.at("feedback_tracking_error_max"))
        CHECK(error.get<double>() <= 1e-6);
    CHECK(json.at("simbody_motion_max_abs_diff").get<double>() <= 1e-6);
    CHECK(json.at("all_passed").get<bool>());
    // The same configuration twice is a motion of zero length: bad input, named.
    const auto result = robomech::test::run_program(
        kLesson07, {"--robot", planar, "--q", "0", "10", "-20", "--q-final", "0", "10", "-20"});
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("--q-final"));
}

TEST_CASE("Lesson 7 --profile and --pose plan the motion as lesson 5 does", "[lesson07]") {
    using namespace robomech;
    const Robot robot = load_default_robot();
    // The goal pose: x y z (m), then XYZ Euler angles (degrees), as --help says.
    const std::vector<std::string> pose = {"--pose", "0.5", "0.5", "1", "180", "0", "0"};
    const Eigen::Vector3d angles(kPi, 0.0, 0.0);
    Eigen::Matrix4d M_0_t_goal = Eigen::Matrix4d::Identity();
    M_0_t_goal.topLeftCorner<3, 3>() = make_rotation_from_euler(EulerConvention::XYZ, angles);
    M_0_t_goal.topRightCorner<3, 1>() = Eigen::Vector3d(0.5, 0.5, 1.0);
    double T_trapezoid = 0.0, T_quintic = 0.0;
    for (const std::string profile : {"quintic", "trapezoidal"}) {
        CAPTURE(profile);
        std::vector<std::string> arguments = pose;
        arguments.insert(arguments.end(), {"--profile", profile, "--frames", "400"});
        const nlohmann::json json = run_and_read(arguments);
        CHECK(json.at("profile") == profile);
        CHECK(json.at("all_passed").get<bool>());
        CHECK_THAT(json.at("q_final_origin").get<std::string>(), Contains("of Paul's method"));
        CHECK((to_matrix(json.at("goal_pose")) - M_0_t_goal).cwiseAbs().maxCoeff() <= kPoseTol);
        // The motion ends on the goal pose: forward kinematics of its last configuration.
        const Eigen::VectorXd q_final = to_vector(json.at("q_final"));
        const Eigen::Matrix4d reached =
            compute_forward_kinematics(robot, q_final).M_0_t.to_matrix();
        CHECK((reached - M_0_t_goal).cwiseAbs().maxCoeff() <= kPoseTol);
        // Lesson 5 plans the same motion from the same options.
        const nlohmann::json lesson5 = run_and_read(arguments, 0, LESSON05_TRAJECTORY_EXE);
        CHECK((to_vector(lesson5.at("q_final")) - q_final).cwiseAbs().maxCoeff() <= kRoundingTol);
        CHECK(json.at("T").get<double>() ==
              Approx(lesson5.at("T").get<double>()).margin(kTrajectoryExactTol));
        (profile == "quintic" ? T_quintic : T_trapezoid) = json.at("T").get<double>();
    }
    // The trapezoid holds each limit as long as it can: it is the faster law.
    CHECK(T_trapezoid < T_quintic);
    // Without --pose the goal is the worked example's and no goal pose is reported.
    const nlohmann::json worked = run_and_read({"--frames", "400"});
    CHECK(worked.at("profile") == "quintic");
    CHECK(worked.at("goal_pose").is_null());
    // --pose and --q-final together are refused, naming both.
    std::vector<std::string> twice = pose;
    twice.insert(twice.end(), {"--q-final", "-90", "0.1", "0.4", "60", "50", "20"});
    const auto refused = robomech::test::run_program(kLesson07, twice);
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Contains("--pose and --q-final: give the goal one way, not both"));
}

TEST_CASE("Lesson 7 runs with every solver, Euler the least accurate", "[lesson07]") {
    double euler_error = 0.0, rk4_error = 0.0;
    for (const std::string solver : {"rkck54", "rkf78", "abm", "rk4", "euler"}) {
        const nlohmann::json json = run_and_read({"--solver", solver, "--frames", "400"});
        CAPTURE(solver);
        double worst = 0.0;
        for (const auto& error : json.at("tracking_error_max"))
            worst = std::max(worst, error.get<double>());
        if (solver == "euler") euler_error = worst;
        if (solver == "rk4") rk4_error = worst;
    }
    CHECK(euler_error > 1000 * rk4_error);
}

TEST_CASE("Lesson 7 refuses bad arguments with exit code 2", "[lesson07][errors]") {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--solver", "ode15s"}, "unknown ODE solver 'ode15s'"},
        {{"--step-ratio", "0"}, "--step-ratio"},
        {{"--step-ratio", "2"}, "--step-ratio"},
        {{"--frames", "0"}, "--frames"},
        {{"--payload", "3"}, "--payload"},
    };
    for (const auto& [arguments, says] : cases) {
        const auto result = robomech::test::run_program(kLesson07, arguments);
        CAPTURE(arguments, result.err);
        CHECK(result.exit_code == 2);
        CHECK_THAT(result.err, Contains(says));
    }
}

TEST_CASE("Lesson 7 renders the animation at --fps and --frame-size, and joins it with ffmpeg",
          "[lesson07][animation]") {
    const std::string folder = robomech::test::make_temporary_folder("lesson07-animation");
    const auto result = robomech::test::run_program(
        kLesson07, {"--fps", "4", "--frame-size", "120x90", "--frames", "400", "--output",
                    folder + "/figures", "--json", folder + "/out.json"});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    std::ifstream in(folder + "/out.json");
    const nlohmann::json json = nlohmann::json::parse(in);
    const nlohmann::json& animation = json.at("animation");
    // Frames at 4 per second over the motion's duration T, not one per integration sample.
    const std::size_t expected = robomech::make_frame_times(json.at("T").get<double>(), 4.0).size();
    CHECK(animation.at("frames").get<std::size_t>() == expected);
    CHECK(expected < 400);
    CHECK(animation.at("fps").get<double>() == 4.0);
    CHECK(animation.at("render_fps").get<double>() > 0.0);
    CHECK_THAT(result.out, Contains("frames per second"));
    const std::string frames = animation.at("frames_folder").get<std::string>();
    CHECK(frames == folder + "/figures/frames");
    for (std::size_t k = 0; k < expected; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05zu.png", k);
        CAPTURE(k);
        robomech::test::check_picture(frames + name, 120, 90);
    }
    char after_last[32];
    std::snprintf(after_last, sizeof after_last, "/frame_%05zu.png", expected);
    CHECK_FALSE(std::filesystem::exists(frames + after_last));
    if (animation.at("mp4").is_null()) {
        WARN("no video was made (is ffmpeg installed?): " << animation.at("message"));
        CHECK_THAT(animation.at("message").get<std::string>(), Contains("ffmpeg"));
    } else {
        for (const char* video : {"mp4", "gif"}) {
            const std::string path = animation.at(video).get<std::string>();
            CAPTURE(path);
            CHECK(path == folder + "/figures/animation." + video);
            CHECK(std::filesystem::file_size(path) > 0);
        }
    }
    std::filesystem::remove_all(folder);
}

TEST_CASE("Lesson 7 refuses a bad --fps or --frame-size with exit code 2, naming the range",
          "[lesson07][errors][animation]") {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--fps", "0"}, "--fps: expected a frame rate in [1, 120] frames per second, got '0'"},
        {{"--fps", "-5"}, "--fps: expected a frame rate in [1, 120]"},
        {{"--fps", "abc"}, "--fps: expected a frame rate in [1, 120]"},
        {{"--fps", "nan"}, "--fps: expected a frame rate in [1, 120]"},
        {{"--fps", "500"}, "got '500'"},
        {{"--frame-size", "640"},
         "--frame-size: expected WIDTHxHEIGHT in pixels, each a whole "
         "number from 16 to 3840"},
        {{"--frame-size", "8x8"}, "got '8x8'"},
        {{"--frame-size", "640x-480"}, "--frame-size"},
        {{"--frame-size", "99999x480"}, "--frame-size"},
    };
    for (const auto& [arguments, says] : cases) {
        const auto result = robomech::test::run_program(kLesson07, arguments);
        CAPTURE(arguments, result.err);
        CHECK(result.exit_code == 2);
        CHECK_THAT(result.err, Contains(says));
        CHECK(result.out.find("Step 1") == std::string::npos);
    }
}

TEST_CASE("Lesson 7 --mass-from-meshes takes the links' mass properties from their meshes",
          "[lesson07][mass_from_meshes]") {
    const nlohmann::json json = run_and_read({"--mass-from-meshes", "2700", "--frames", "400"});
    const robomech::Robot expected =
        robomech::with_mass_from_meshes(robomech::load_default_robot(), 2700.0);
    const nlohmann::json& masses = json.at("mass_from_meshes").at("link_masses");
    REQUIRE(masses.size() == 6);
    for (int i = 0; i < 6; ++i)  // the links' own (the payload keeps the robot file's numbers)
        CHECK(masses.at(i).get<double>() == Approx(expected.links[i].inertia.mass).epsilon(1e-12));
    CHECK(json.at("all_passed").get<bool>());
    const auto refused = robomech::test::run_program(kLesson07, {"--mass-from-meshes", "-1"});
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Contains("--mass-from-meshes"));
}
