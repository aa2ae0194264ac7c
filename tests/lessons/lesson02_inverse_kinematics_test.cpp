// SPDX-License-Identifier: MIT
// Lesson 2 run as a student runs it: the worked example, a goal of one's own, and the errors.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/robot_file.hpp"
#include "kinematics/arm_configuration.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/symbolic_forms.hpp"
#include "lessons/lesson_test_support.hpp"
#include "math/euler_angles.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "render/picture_checks.hpp"
#include "support/random_states.hpp"
#include "support/run_program.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/notes_text.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

using namespace robomech::test;
namespace {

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
    all.push_back("--no-figures");
    const auto result = test::run_program(kLesson02, all);
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == expected_exit);
    std::ifstream in(folder + "/out.json");
    nlohmann::json json = nlohmann::json::parse(in);
    std::filesystem::remove_all(folder);
    return json;
}
// The planar arm at q = (30°, -45°, 60°), outside every closed-form family, and lesson 2's
// arguments for the tool pose it reaches there.
struct PlanarGoal {
    Eigen::VectorXd q;
    std::vector<std::string> arguments;
};
PlanarGoal make_planar_goal() {
    const std::string planar = ROBOMECH_SOURCE_DIR "/robots/planar_3r_standard.yaml";
    PlanarGoal goal{Eigen::Vector3d(30 * kPi / 180, -45 * kPi / 180, 60 * kPi / 180),
                    {"--no-figures", "--robot", planar, "--matrix"}};
    const Eigen::Matrix4d M_0_t =
        compute_forward_kinematics(load_robot(planar), goal.q).M_0_t.to_matrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) goal.arguments.push_back(fmt_double(M_0_t(r, c)));
    return goal;
}

}  // namespace

TEST_CASE("Lesson 2 on the worked example: four solutions, checked on Simbody", "[lesson02]") {
    const auto result = test::run_program(kLesson02, {"--no-figures"});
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
    CHECK(json.at("goal").at(0).at(3).get<double>() == Approx(0.12).epsilon(kRoundingTol));
}

TEST_CASE("Lesson 2 draws the four solutions side by side, each its own, inadmissible ones grey",
          "[lesson02][figures]") {
    const std::string folder = test::make_temporary_folder("lesson02-picture");
    const auto result = test::run_program(
        kLesson02, {"--output", folder + "/figures", "--json", folder + "/out.json"});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    std::ifstream in(folder + "/out.json");
    const nlohmann::json json = nlohmann::json::parse(in);
    const std::string path = folder + "/figures/ik_solutions.png";
    REQUIRE(json.at("figures").size() == 1);
    CHECK(json.at("figures").at(0) == path);
    // Four 640 x 480 tiles, two by two, 3 px apart (6 px on a 960-row picture) and around.
    constexpr int kTileWidth = 640, kTileHeight = 480, kGap = 3;
    const Image picture =
        test::check_picture(path, 2 * kTileWidth + 3 * kGap, 2 * kTileHeight + 3 * kGap);
    std::vector<Image> tiles;
    for (int k = 0; k < 4; ++k)
        tiles.push_back(test::crop_image(picture, kGap + (k % 2) * (kTileWidth + kGap),
                                         kGap + (k / 2) * (kTileHeight + kGap), kTileWidth,
                                         kTileHeight));
    // Each solution is posed differently: every pair of tiles differs in many pixels (the
    // wrist branches at least in the enlarged wrist, the arm branches everywhere).
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) {
            const int differing = test::count_differing_pixels(tiles[a], tiles[b]);
            CAPTURE(a, b, differing);
            CHECK(differing > kTileWidth * kTileHeight / 200);  // the same pose: none
        }
    // The admissible ones in the robot's colours (its orange column), the others grey.
    for (int k = 0; k < 4; ++k) {
        const int orange = test::count_pixels_of_hue(tiles[k], {0.85, 0.45, 0.10});
        CAPTURE(k, orange);
        if (json.at("solutions").at(k).at("admissible").get<bool>())
            CHECK(orange > 1000);
        else
            CHECK(orange < 50);
    }
    std::filesystem::remove_all(folder);
}

TEST_CASE("Lesson 2 finds the configuration a random goal came from", "[lesson02]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(111);
    for (int k = 0; k < 3; ++k) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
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
    const auto result =
        test::run_program(kLesson02, {"--pose", "0.5", "0.5", "2.5", "180", "0", "0"});
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("cannot be reached"));
    CHECK_THAT(result.err,
               Contains("joint 2 (prismatic) would need q2 = 1.8000 m, 0.8000 m beyond"));
    // Said before any narration: no step is printed, so no cross-check can FAIL.
    CHECK_FALSE(Catch::Matchers::Contains("Step 1").match(result.out));
    CHECK_FALSE(Catch::Matchers::Contains("FAIL").match(result.out));
}

TEST_CASE("Lesson 2 refuses bad goals with exit code 2", "[lesson02][errors]") {
    struct Case {
        std::vector<std::string> arguments;
        std::string says;
    };
    const std::vector<Case> cases = {
        {{"--pose", "0.1", "0.2", "1.0"}, "--pose: expected 6 values"},
        {{"--pose", "0.1", "0.2", "1.0", "0", "0", "abc"}, "'abc' is not a finite number"},
        {{"--pose", "0.1", "0.2", "1.0", "0", "0", "0", "--euler", "XYX"},
         "unknown Euler convention 'XYX'"},
        {{"--matrix", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "2", "1", "0", "0", "0",
          "1"},
         "not orthonormal"},
        {{"--matrix", "1", "0", "0"}, "--matrix: expected 16 values"},
        {{"--pose", "0.1", "0.2", "1.0", "0", "0", "0", "--matrix", "1", "0", "0", "0",
          "0",      "1",   "0",   "0",   "0", "0", "1", "1",        "0", "0", "0", "1"},
         "not both"},
        {{"--robot", ROBOMECH_SOURCE_DIR "/robots/planar_3r_standard.yaml"}, "give a goal pose"},
    };
    for (const Case& c : cases) {
        const auto result = test::run_program(kLesson02, c.arguments);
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
    const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
    std::vector<std::string> arguments = {
        "--robot", ROBOMECH_SOURCE_DIR "/robots/planar_3r_standard.yaml", "--matrix"};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) arguments.push_back(fmt_double(goal(r, c)));
    const auto result = test::run_program(kLesson02, arguments);
    INFO(result.out << result.err);
    CHECK(result.exit_code == 0);
    CHECK_THAT(result.out, Contains("Paul's closed form does not apply"));
    CHECK_THAT(result.out, Contains("Converged"));
    const nlohmann::json json = run_and_read(arguments, 0);
    CHECK(json.at("solutions").at(0).at("pose_error").get<double>() <= 1e-10);
    CHECK(json.at("solutions").at(0).at("simbody_pose_error").get<double>() <= 1e-10);
    // The equations it solved, in symbols: the JSON's M0t(q), read back and evaluated at the
    // solution, is the goal.
    CHECK_THAT(result.out, Contains("The equations it solved, in symbols"));
    const symbolic::SymbolicChainPoses chain =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const auto& solution = json.at("solutions").at(0).at("q");
    Eigen::VectorXd q_found(3);
    for (int i = 0; i < 3; ++i) q_found[i] = solution.at(i).get<double>();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const std::string plain = json.at("symbolic").at("M0t").at(r).at(c);
            CAPTURE(r, c, plain);
            CHECK(std::abs(symbolic::evaluate(symbolic::parse_plain(plain, chain.symbols),
                                              chain.symbols, q_found) -
                           goal(r, c)) <= kPoseTol);
        }
}

TEST_CASE("Lesson 2 draws the numerical search's start and result for a robot outside the family",
          "[lesson02][figures]") {
    const Robot robot = load_robot(ROBOMECH_SOURCE_DIR "/robots/planar_3r_standard.yaml");
    Eigen::VectorXd q(3);
    q << 30 * kPi / 180, -45 * kPi / 180, 60 * kPi / 180;
    const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
    const std::string folder = test::make_temporary_folder("lesson02-numerical-picture");
    std::vector<std::string> arguments = {
        "--robot",  ROBOMECH_SOURCE_DIR "/robots/planar_3r_standard.yaml",
        "--output", folder + "/figures",
        "--json",   folder + "/out.json",
        "--matrix"};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) arguments.push_back(fmt_double(goal(r, c)));
    const auto result = test::run_program(kLesson02, arguments);
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    std::ifstream in(folder + "/out.json");
    const nlohmann::json json = nlohmann::json::parse(in);
    const std::string path = folder + "/figures/ik_solutions.png";
    // The search's start and result, then the several starts' distinct solutions tiled.
    REQUIRE(json.at("figures").size() == 2);
    CHECK(json.at("figures").at(0) == path);
    CHECK(json.at("figures").at(1) == folder + "/figures/ik_search_solutions.png");
    // Two 640 x 480 tiles side by side, 3 px apart and around.
    constexpr int kTileWidth = 640, kTileHeight = 480, kGap = 3;
    const Image picture =
        test::check_picture(path, 2 * kTileWidth + 3 * kGap, kTileHeight + 2 * kGap);
    std::vector<Image> tiles;
    for (int k = 0; k < 2; ++k)
        tiles.push_back(test::crop_image(picture, kGap + k * (kTileWidth + kGap), kGap, kTileWidth,
                                         kTileHeight));
    // Another pose, not the same picture.
    CHECK(test::count_differing_pixels(tiles[0], tiles[1]) > kTileWidth * kTileHeight / 200);
    // The goal frame's z arrow (blue) is drawn in both tiles, at the same place.
    for (const Image& tile : tiles) CHECK(test::count_pixels_of_hue(tile, {0.1, 0.2, 0.85}) > 50);
    // The planar arm's two elbows, one tile each, posed differently.
    REQUIRE(json.at("search").at("count") == 2);
    const Image search_picture = test::check_picture(
        json.at("figures").at(1), 2 * kTileWidth + 3 * kGap, kTileHeight + 2 * kGap);
    CHECK(test::count_differing_pixels(
              test::crop_image(search_picture, kGap, kGap, kTileWidth, kTileHeight),
              test::crop_image(search_picture, 2 * kGap + kTileWidth, kGap, kTileWidth,
                               kTileHeight)) > kTileWidth * kTileHeight / 200);
    std::filesystem::remove_all(folder);
}

TEST_CASE("Lesson 2 on a robot outside every family prints how many solutions the starts found",
          "[lesson02]") {
    // A full goal pose leaves the planar arm's elbow up or down.
    const PlanarGoal planar = make_planar_goal();
    const Eigen::VectorXd& q = planar.q;
    const std::vector<std::string>& arguments = planar.arguments;
    const auto result = test::run_program(kLesson02, arguments);
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK_THAT(result.out, Contains("Found 2 distinct solutions."));
    CHECK_THAT(result.out, Contains("NS2"));
    const nlohmann::json json = run_and_read(arguments, 0);
    const nlohmann::json& search = json.at("search");
    REQUIRE(search.at("count") == 2);
    REQUIRE(search.at("solutions").size() == 2);
    CHECK(search.at("starts").get<int>() >= search.at("converged_descents").get<int>());
    // The goal's own configuration is one of the two, each reproduces the goal on both sides.
    double nearest = 1e9;
    for (const auto& solution : search.at("solutions")) {
        Eigen::VectorXd q_found(3);
        for (int i = 0; i < 3; ++i) q_found[i] = solution.at("q").at(i).get<double>();
        CHECK(solution.at("pose_error").get<double>() <= kPoseTol);
        CHECK(solution.at("simbody_pose_error").get<double>() <= kPoseTol);
        Eigen::VectorXd gap = q_found - q;
        for (int i = 0; i < 3; ++i) gap[i] = std::remainder(gap[i], 2 * kPi);
        nearest = std::min(nearest, gap.cwiseAbs().maxCoeff());
    }
    CHECK(nearest <= kIkJointMatchTol);
}

TEST_CASE(
    "Lesson 2's steps follow the chapter's outline, for the closed form and for the "
    "numerical fallback",
    "[lesson02]") {
    const auto course_run = test::run_program(kLesson02, {"--no-figures"});
    INFO(course_run.out << course_run.err);
    REQUIRE(course_run.exit_code == 0);
    CHECK(step_titles(course_run.out) ==
          std::vector<std::string>{
              "The goal pose of the tool, M0t",
              "Remove the tool: M06 = M0t · M6t⁻¹ and the wrist centre",
              "q1, q2, q3 from the wrist centre", "q4, q5, q6 from R36 = R03⁻¹ R06",
              "The derivation in symbols: Pw, R03⁻¹, R36 and the atan2 table", "The four solutions",
              "The course notes' hand table", "Cross-check: each solution on the Simbody twin"});

    const PlanarGoal planar = make_planar_goal();  // outside Paul's family
    const std::vector<std::string>& arguments = planar.arguments;
    const auto planar_run = test::run_program(kLesson02, arguments);
    INFO(planar_run.out << planar_run.err);
    REQUIRE(planar_run.exit_code == 0);
    CHECK(
        step_titles(planar_run.out) ==
        std::vector<std::string>{"Paul's closed form does not apply: numerical inverse kinematics",
                                 "Several starts: the distinct solutions the search finds",
                                 "The equations it solved, in symbols: M0t(q) = M0t goal",
                                 "Cross-check on the Simbody twin"});
}

TEST_CASE(
    "Lesson 2 at the wrist singularity: the numerical solver lands on the closed form's "
    "family and every cross-check passes",
    "[lesson02]") {
    // Goals whose wrist is singular (q5 = ±90°: joints 4 and 6 aligned), seen from another
    // current configuration, so that the solver's q4 is its own and not the closed form's.
    const Robot robot = load_default_robot();
    test::RandomStates random(1221);
    for (int k = 0; k < 3; ++k) {
        Eigen::VectorXd q = random.configuration(robot);
        q[4] = (k % 2 ? -1 : 1) * kPi / 2;
        const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
        const Eigen::VectorXd q_current = random.configuration(robot);
        std::vector<std::string> arguments = {"--matrix"};
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) arguments.push_back(fmt_double(goal(r, c)));
        arguments.push_back("--q");
        for (int i = 0; i < 6; ++i)
            arguments.push_back(fmt_double(robot.joints[i].dh.type == JointType::Revolute
                                               ? q_current[i] * kDegreesPerRadian
                                               : q_current[i]));
        CAPTURE(q, q_current);
        const nlohmann::json json = run_and_read(arguments, 0);
        CHECK(json.at("wrist_singular").get<bool>());
        CHECK(json.at("all_passed").get<bool>());
        const nlohmann::json& numerical_row = json.at("cross_checks").back();
        CHECK(numerical_row.at("quantity") == "numerical IK from the current q");
        CHECK(numerical_row.at("difference").get<double>() <= kInverseRoundTripTol);
    }
}

namespace {

// Columns of a line of UTF-8 text: its code points (√, ², ⁻¹ take one column each).
std::size_t count_columns(const std::string& line) {
    std::size_t columns = 0;
    for (const unsigned char c : line) columns += (c & 0xC0) != 0x80;
    return columns;
}

// The text of one step, from its banner to the next.
std::string step_text(const std::string& out, const std::string& title) {
    const std::size_t begin = out.find(title);
    if (begin == std::string::npos) return "";
    const std::size_t end = out.find("\nStep ", begin);
    return out.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

const char* const kDerivationTitle =
    "The derivation in symbols: Pw, R03⁻¹, R36 and the atan2 table";

}  // namespace

TEST_CASE("Lesson 2's JSON carries R36 and Pw in symbols, equal to the numbers of each solution",
          "[lesson02]") {
    const Robot robot = load_default_robot();
    const symbolic::SymbolicChainPoses chain =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    test::RandomStates random(2202);
    for (int trial = 0; trial < 3; ++trial) {
        // The worked example first, then goals of random configurations.
        std::vector<std::string> arguments;
        if (trial > 0) {
            const Eigen::Matrix4d goal =
                compute_forward_kinematics(robot, random.configuration(robot)).M_0_t.to_matrix();
            arguments.push_back("--matrix");
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) arguments.push_back(fmt_double(goal(r, c)));
        }
        const nlohmann::json json = run_and_read(arguments, 0);
        const nlohmann::json& R36 = json.at("symbolic").at("R36");
        const nlohmann::json& Pw = json.at("symbolic").at("Pw");
        REQUIRE(json.at("symbolic_ik_table").size() == 4);
        for (const auto& solution : json.at("solutions")) {
            Eigen::VectorXd q(6);
            for (int i = 0; i < 6; ++i) q[i] = solution.at("q").at(i).get<double>();
            const ChainPoses poses = compute_forward_kinematics(robot, q);
            const Eigen::Matrix3d R_3_6 = compute_relative_pose(poses, 3, 6).R;
            CAPTURE(trial, q);
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) {
                    const GiNaC::ex entry =
                        symbolic::parse_plain(R36.at(r).at(c).get<std::string>(), chain.symbols);
                    CHECK(std::abs(symbolic::evaluate(entry, chain.symbols, q) - R_3_6(r, c)) <=
                          kKinematicsTol);
                }
                const GiNaC::ex centre =
                    symbolic::parse_plain(Pw.at(r).at(0).get<std::string>(), chain.symbols);
                CHECK(std::abs(symbolic::evaluate(centre, chain.symbols, q) -
                               json.at("wrist_centre").at(r).get<double>()) <= kPoseTol);
            }
        }
    }
}

TEST_CASE("Lesson 2 prints the corrected atan2 table and no longer says the notes drop the offsets",
          "[lesson02]") {
    const auto result = test::run_program(kLesson02, {"--no-figures"});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK(result.out.find("drop the DH offsets") == std::string::npos);
    for (const char* formula :
         {"q4 = atan2(R36(1,3), -R36(2,3))", "q5 = atan2(R36(3,3), √(1 - R36(3,3)²))",
          "q6 = atan2(-R36(3,2), R36(3,1))", "q4 = atan2(-R36(1,3), R36(2,3))",
          "q5 = atan2(R36(3,3), -√(1 - R36(3,3)²))", "q6 = atan2(R36(3,2), -R36(3,1))",
          "q1 = atan2(yw, xw) + 180°, q3 = -√(xw² + yw²) - 0.50 m",
          "The notes' columns in the lesson's order"})
        CHECK_THAT(result.out, Contains(formula));
    // The wrist centre in the notes' h and w, and R36's third column and row.
    const std::string derivation = step_text(result.out, kDerivationTitle);
    REQUIRE_FALSE(derivation.empty());
    CHECK_THAT(derivation, Contains("C1*w"));
    CHECK_THAT(derivation, Contains("S4*C5"));
    CHECK_THAT(derivation, Contains("-C5*S6"));
    std::istringstream lines(derivation);
    for (std::string line; std::getline(lines, line);) {
        CAPTURE(line);
        CHECK(count_columns(line) <= 96);
    }
}

TEST_CASE("Lesson 2 on the PUMA 560 at the pose of qn: the spherical-wrist closed form, eight",
          "[lesson02][closed_form]") {
    // The gallery's PUMA 560 (the Robotics Toolbox's), at the pose its nominal configuration
    // qn = (0, 45°, 180°, 0, 45°, 0) reaches: p = (0.596303, -0.15005, 0.657476) m, R0t = Ry(90°)
    // (ZYZ 0, 90°, 0); starting from qn.
    const std::vector<std::string> arguments = {
        "--robot",     ROBOMECH_SOURCE_DIR "/robots/puma560.yaml",
        "--pose",      "0.596303",
        "-0.15005",    "0.657476",
        "0",           "90",
        "0",           "--euler",
        "ZYZ",         "--q",
        "0",           "45",
        "-180",        "0",
        "45",          "0",
        "--no-figures"};
    const auto result = test::run_program(kLesson02, arguments);
    INFO(result.out << result.err);
    CHECK(result.exit_code == 0);
    CHECK_THAT(result.out, Contains("joints 4-6 intersect at one point: spherical wrist"));
    CHECK_THAT(result.out, Contains("Real roots:"));
    CHECK_THAT(result.out, Contains("R36"));
    const nlohmann::json json = run_and_read(arguments, 0);
    CHECK(json.at("method") == "closed form: spherical wrist");
    REQUIRE(json.at("solutions").size() == 8);
    for (const auto& solution : json.at("solutions")) {
        CHECK(solution.at("pose_error").get<double>() <= kPoseTol);
        CHECK(solution.at("simbody_pose_error").get<double>() <= kPoseTol);
    }
    CHECK(json.at("all_passed").get<bool>());
    CHECK(json.at("nearest").get<int>() >= 0);
    // The toolbox's letters for each solution, the library's, eight different ones; the table
    // of eight rows fits the terminal.
    const Robot puma = load_robot(ROBOMECH_SOURCE_DIR "/robots/puma560.yaml");
    std::set<std::string> letters;
    for (const auto& solution : json.at("solutions")) {
        const std::string label = solution.at("toolbox_configuration");
        CHECK(label == to_arm_configuration(puma, to_vector(solution.at("q"))).to_string());
        CHECK_THAT(result.out, Contains(" " + label));
        letters.insert(label);
    }
    CHECK(letters.size() == 8);
    std::istringstream lines(result.out);
    for (std::string line; std::getline(lines, line);) {
        CAPTURE(line);
        CHECK(count_columns(line) <= 96);
    }
}
