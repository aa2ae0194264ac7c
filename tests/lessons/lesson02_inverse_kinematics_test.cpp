// SPDX-License-Identifier: MIT
// Lesson 2 run as a student runs it: the worked example, a goal of one's own, and the errors.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/euler_angles.hpp"
#include "support/random_states.hpp"
#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {
const std::string kLesson = LESSON02_INVERSE_KINEMATICS_EXE;
constexpr double kPi = 3.14159265358979323846;

std::string fmt_double(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

nlohmann::json run_and_read(const std::vector<std::string>& arguments, int expected_exit) {
    const std::string folder = test::make_temporary_folder("lesson02");
    std::vector<std::string> all = arguments;
    all.push_back("--json");
    all.push_back(folder + "/out.json");
    const auto result = test::run_program(kLesson, all);
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == expected_exit);
    std::ifstream in(folder + "/out.json");
    nlohmann::json json = nlohmann::json::parse(in);
    std::filesystem::remove_all(folder);
    return json;
}
}  // namespace

TEST_CASE("Lesson 2 on the worked example: four solutions, checked on Simbody", "[lesson02]") {
    const auto result = test::run_program(kLesson, {});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK_THAT(result.out, Contains("Wrist centre Pw = (0.1200, 1.2300, 1.4000) m"));
    CHECK_THAT(result.out, Contains("NS4"));
    CHECK_THAT(result.out, Contains("Course notes, Part 2, NS2"));
    CHECK_THAT(result.out, Contains("All cross-checks pass."));

    const nlohmann::json json = run_and_read({}, 0);
    REQUIRE(json.at("solutions").size() == 4);
    int admissible = 0;
    for (const auto& solution : json.at("solutions")) {
        CHECK(solution.at("q").size() == 6);
        CHECK(solution.at("pose_error").get<double>() <= 1e-10);
        CHECK(solution.at("simbody_pose_error").get<double>() <= 1e-10);
        admissible += solution.at("admissible").get<bool>();
    }
    CHECK(admissible == 2);  // the negative-radius arm needs q3 < 0
    const int nearest = json.at("nearest").get<int>();
    REQUIRE(nearest >= 0);
    CHECK(json.at("solutions").at(nearest).at("admissible").get<bool>());
    CHECK(json.at("goal").at(0).at(3).get<double>() == Approx(0.12));
}

TEST_CASE("Lesson 2 finds the configuration a random goal came from", "[lesson02]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(111);
    for (int k = 0; k < 3; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t;
        const EulerAngles zyz = to_euler_angles(EulerConvention::ZYZ, goal.topLeftCorner<3, 3>());
        std::vector<std::string> arguments = {"--euler", "ZYZ", "--pose"};
        for (int i = 0; i < 3; ++i) arguments.push_back(fmt_double(goal(i, 3)));
        for (int i = 0; i < 3; ++i) arguments.push_back(fmt_double(zyz.branch_1[i] * 180 / kPi));
        const nlohmann::json json = run_and_read(arguments, 0);
        double best = 1e9;
        for (const auto& solution : json.at("solutions")) {
            double gap = 0.0;
            for (int i = 0; i < 6; ++i) {
                double d = solution.at("q").at(i).get<double>() - q[i];
                if (robot.joints[i].dh.type == JointType::Revolute) d = std::remainder(d, 2 * kPi);
                gap = std::max(gap, std::abs(d));
            }
            best = std::min(best, gap);
        }
        CAPTURE(q);
        CHECK(best < 1e-9);
    }
}

TEST_CASE("Lesson 2: an unreachable goal names the joint and the shortfall", "[lesson02][errors]") {
    const auto result = test::run_program(kLesson, {"--pose", "0.5", "0.5", "2.5", "180", "0", "0"});
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("cannot be reached"));
    CHECK_THAT(result.err, Contains("joint 2 (prismatic) would need q2 = 1.8000 m, 0.8000 m beyond"));
}

TEST_CASE("Lesson 2 refuses bad goals with exit code 2", "[lesson02][errors]") {
    struct Case {
        std::vector<std::string> arguments;
        std::string says;
    };
    const std::vector<Case> cases = {
        {{"--pose", "0.1", "0.2", "1.0"}, "--pose: expected 6 values"},
        {{"--pose", "0.1", "0.2", "1.0", "0", "0", "abc"}, "'abc' is not a finite number"},
        {{"--pose", "0.1", "0.2", "1.0", "0", "0", "0", "--euler", "XYX"}, "unknown Euler convention 'XYX'"},
        {{"--matrix", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "2", "1", "0", "0", "0", "1"},
         "not orthonormal"},
        {{"--matrix", "1", "0", "0"}, "--matrix: expected 16 values"},
        {{"--pose", "0.1", "0.2", "1.0", "0", "0", "0", "--matrix", "1", "0", "0", "0", "0", "1", "0",
          "0", "0", "0", "1", "1", "0", "0", "0", "1"},
         "not both"},
        {{"--robot", ROBOMECH_SOURCE_DIR "/robots/planar_3r_standard.yaml"}, "give a goal pose"},
    };
    for (const Case& c : cases) {
        const auto result = test::run_program(kLesson, c.arguments);
        CAPTURE(c.arguments, result.err);
        CHECK(result.exit_code == 2);
        CHECK_THAT(result.err, Contains(c.says));
    }
}

TEST_CASE("Lesson 2 falls back to numerical IK for a robot outside the family", "[lesson02]") {
    // A reachable goal of the planar arm: its tool at q = (30°, -45°, 60°).
    const Robot robot = load_robot(ROBOMECH_SOURCE_DIR "/robots/planar_3r_standard.yaml");
    Eigen::VectorXd q(3);
    q << 30 * kPi / 180, -45 * kPi / 180, 60 * kPi / 180;
    const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t;
    std::vector<std::string> arguments = {"--robot", ROBOMECH_SOURCE_DIR "/robots/planar_3r_standard.yaml",
                                          "--matrix"};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) arguments.push_back(fmt_double(goal(r, c)));
    const auto result = test::run_program(kLesson, arguments);
    INFO(result.out << result.err);
    CHECK(result.exit_code == 0);
    CHECK_THAT(result.out, Contains("Paul's closed form does not apply"));
    CHECK_THAT(result.out, Contains("Converged"));
    const nlohmann::json json = run_and_read(arguments, 0);
    CHECK(json.at("solutions").at(0).at("pose_error").get<double>() <= 1e-10);
    CHECK(json.at("solutions").at(0).at("simbody_pose_error").get<double>() <= 1e-10);
}
