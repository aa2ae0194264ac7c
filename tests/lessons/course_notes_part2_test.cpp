// SPDX-License-Identifier: MIT
// The course notes' Part 2 slips, one test each: the derivation's formulas judged symbolically
// (course_notes_part2.hpp), each correct reading held to the numeric library at random
// configurations (an independent route), and the hand table's slips held to the wrist table read
// off the symbolic R36 (symbolic/symbolic_wrist.hpp) and to the library's solutions.
#include "lesson/course_notes_part2.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <sstream>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "math/euler_angles.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/symbolic_jacobian.hpp"
#include "symbolic/symbolic_wrist.hpp"

using namespace robomech;

namespace {

constexpr int kConfigurations = 200;

const CourseNotesFormula<PaulIkResult>& find_formula(
    const std::vector<CourseNotesFormula<PaulIkResult>>& formulas, const std::string& name) {
    for (const auto& f : formulas)
        if (f.name == name) return f;
    FAIL("no Part 2 formula named " << name);
    return formulas.front();
}

bool has(const std::vector<std::string>& differences, const std::string& text) {
    for (const std::string& d : differences)
        if (d == text) return true;
    return false;
}

double angle_gap(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

struct Part2Fixture {
    Robot robot = load_default_robot();
    std::vector<CourseNotesFormula<PaulIkResult>> formulas = course_notes_part2_derivation(robot);
    test::RandomStates random{1729};
};

}  // namespace

TEST_CASE("Part 2 slip: the printed M36 drops the DH offsets", "[course_notes]") {
    Part2Fixture fx;
    const SymbolicReadings r = find_formula(fx.formulas, "M36").symbolic();
    CHECK(compare_symbolically(r).size() == 9);
    // The correct reading is the library's R36 (compute_relative_pose) at random configurations.
    for (int k = 0; k < kConfigurations; ++k) {
        const Eigen::VectorXd q = fx.random.configuration(fx.robot);
        const Eigen::Matrix3d R_3_6 =
            compute_relative_pose(compute_forward_kinematics(fx.robot, q), 3, 6).R;
        REQUIRE((symbolic::evaluate(r.correct, r.symbols, q) - R_3_6).cwiseAbs().maxCoeff() <=
                kKinematicsTol);
    }
}

TEST_CASE("Part 2 slip: three more entries of the printed M36 are wrong", "[course_notes]") {
    Part2Fixture fx;
    const std::vector<std::string> d =
        compare_symbolically(find_formula(fx.formulas, "M36 without the offsets").symbolic());
    CAPTURE(d);
    REQUIRE(d.size() == 3);
    CHECK(has(d, "(1,2): C4*C6 - S4*C6"));
    CHECK(has(d, "(2,2): C4*C6 - C4*S6"));
    CHECK(has(d, "(2,3): -2*S4*S5"));
}

TEST_CASE("Part 2 slip: R_e(2,2) and R_e(3,2) of the Euler matrix", "[course_notes]") {
    Part2Fixture fx;
    const SymbolicReadings r = find_formula(fx.formulas, "R_e(2,2) and R_e(3,2)").symbolic();
    const std::vector<std::string> d = compare_symbolically(r);
    CAPTURE(d);
    REQUIRE(d.size() == 2);
    CHECK(has(d, "(2,2): 2*S1*S2*S3"));
    // The correct reading is Rx Ry Rz, the library's XYZ Euler rotation.
    for (int k = 0; k < kConfigurations; ++k) {
        const Eigen::Vector3d angles = Eigen::Vector3d::Random() * kPi;
        REQUIRE((symbolic::evaluate(r.correct, r.symbols, angles) -
                 make_rotation_from_euler(EulerConvention::XYZ, angles))
                    .cwiseAbs()
                    .maxCoeff() <= kKinematicsTol);
    }
}

TEST_CASE("Part 2 slip: x_p = C1(Q2 + w) should read d3 = w alone", "[course_notes]") {
    Part2Fixture fx;
    const SymbolicReadings r = find_formula(fx.formulas, "x_p").symbolic();
    CHECK(compare_symbolically(r).size() == 2);
    // The correct (x_p, y_p) is the wrist centre, frame 5's origin, of the forward kinematics.
    for (int k = 0; k < kConfigurations; ++k) {
        const Eigen::VectorXd q = fx.random.configuration(fx.robot);
        const Eigen::Vector3d P_w = compute_forward_kinematics(fx.robot, q).M_0[5].p;
        const Eigen::MatrixXd xy = symbolic::evaluate(r.correct, r.symbols, q);
        REQUIRE(std::abs(xy(0, 0) - P_w.x()) <= kKinematicsTol);
        REQUIRE(std::abs(xy(0, 1) - P_w.y()) <= kKinematicsTol);
    }
}

TEST_CASE("Part 2 slip: θ1 = tan⁻¹(x_p/y_p) has its arguments swapped", "[course_notes]") {
    Part2Fixture fx;
    const SymbolicReadings r = find_formula(fx.formulas, "θ1 = tan⁻¹(x_p/y_p)").symbolic();
    CHECK(compare_symbolically(r).size() == 2);
    // atan2 of the correct arguments gives q1 back wherever the arm length w is positive.
    for (int k = 0; k < kConfigurations; ++k) {
        const Eigen::VectorXd q = fx.random.configuration(fx.robot);
        if (q[2] + fx.robot.joints[2].dh.d <= 0.0) continue;
        const Eigen::MatrixXd yx = symbolic::evaluate(r.correct, r.symbols, q);
        REQUIRE(angle_gap(std::atan2(yx(0, 0), yx(0, 1)), q[0]) <= kInverseRoundTripTol);
    }
}

TEST_CASE("Part 2 slip: atan2(S1(Q2+w), S1(Q2+w)) should hold C1 in its second argument",
          "[course_notes]") {
    Part2Fixture fx;
    const std::vector<std::string> d = compare_symbolically(
        find_formula(fx.formulas, "θ1 = atan2(S1(Q2+w), S1(Q2+w))").symbolic());
    CAPTURE(d);
    REQUIRE(d.size() == 1);
    CHECK(d[0].rfind("(1,2): ", 0) == 0);  // the first argument is right
}

TEST_CASE("Part 2 slip: the table's h and w are not the notes' h and w", "[course_notes]") {
    Part2Fixture fx;
    const std::vector<std::string> d = compare_symbolically(
        find_formula(fx.formulas, "q2, q3 with the notes' h and w").symbolic());
    CAPTURE(d);
    REQUIRE(d.size() == 2);
    CHECK(has(d, "(1,1): -h + 0.8"));
    CHECK(has(d, "(1,2): -w + 0.5"));
}

TEST_CASE("Part 2 slip: q5's root lacks its square", "[course_notes]") {
    Part2Fixture fx;
    const SymbolicReadings r = find_formula(fx.formulas, "q5's root").symbolic();
    CHECK(compare_symbolically(r).size() == 1);
    // The correct root is |C5|; the printed one differs wherever R36(3,3) = S5 is not 0 or 1.
    for (int k = 0; k < kConfigurations; ++k) {
        const Eigen::VectorXd q = fx.random.configuration(fx.robot);
        CHECK(std::abs(symbolic::evaluate(r.correct, r.symbols, q)(0, 0) -
                       std::abs(std::cos(q[4]))) <= kKinematicsTol);
    }
}

namespace {

// The wrist table read off the symbolic R36 and the printed columns at a configuration.
struct TableAt {
    symbolic::SymbolicWristSolution wrist;
    std::vector<Eigen::VectorXd> printed;
};

symbolic::SymbolicWristSolution read_course_wrist(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses = symbolic::compute_symbolic_forward_kinematics(robot);
    const auto wrist = symbolic::find_symbolic_wrist_solution(
        symbolic::rotation_of(symbolic::compute_symbolic_relative_pose(robot, poses, 3, 6)),
        {poses.symbols.q[3], poses.symbols.q[4], poses.symbols.q[5]});
    REQUIRE(wrist);
    return *wrist;
}

}  // namespace

TEST_CASE("Part 2 slip: NS1's -sqrt is paired with branch 1's q4 and q6", "[course_notes]") {
    Part2Fixture fx;
    const symbolic::SymbolicWristSolution wrist = read_course_wrist(fx.robot);
    for (int k = 0; k < kConfigurations; ++k) {
        const Eigen::VectorXd q = fx.random.configuration(fx.robot);
        const ChainPoses poses = compute_forward_kinematics(fx.robot, q);
        const Eigen::VectorXd ns1 =
            course_notes_part2_solutions(fx.robot, poses.M_0[6].to_matrix())[0];
        const Eigen::Vector3d branch_1 =
            evaluate_wrist_solution(wrist, compute_relative_pose(poses, 3, 6).R, 0);  // C5 > 0
        CAPTURE(q);
        // The printed q4 and q6 are branch 1's, while its q5's root takes C5 < 0.
        CHECK(angle_gap(ns1[3], branch_1[0]) <= kInverseRoundTripTol);
        CHECK(angle_gap(ns1[5], branch_1[2]) <= kInverseRoundTripTol);
        CHECK(std::cos(ns1[4]) <= 0.0);
    }
}

TEST_CASE("Part 2 slip: branch 2 needs q4 + 180° and q6 = atan2(R32, -R31)", "[course_notes]") {
    Part2Fixture fx;
    const symbolic::SymbolicWristSolution wrist = read_course_wrist(fx.robot);
    CHECK(wrist.formulas[1][0] == "q4 = atan2(-R36(1,3), R36(2,3))");
    CHECK(wrist.formulas[1][2] == "q6 = atan2(R36(3,2), -R36(3,1))");
    int checked = 0;
    for (int k = 0; k < kConfigurations; ++k) {
        const Eigen::VectorXd q = fx.random.configuration(fx.robot);
        if (std::abs(std::sin(q[5])) < 0.1 || std::abs(std::cos(q[5])) < 0.1) continue;
        const ChainPoses poses = compute_forward_kinematics(fx.robot, q);
        const Eigen::VectorXd ns2 =
            course_notes_part2_solutions(fx.robot, poses.M_0[6].to_matrix())[1];
        const Eigen::Matrix3d R_3_6 = compute_relative_pose(poses, 3, 6).R;
        // The printed q6 = atan2(-R32, -R31) is neither branch's q6 (R36 of the right arm).
        for (int branch = 0; branch < 2; ++branch)
            CHECK(angle_gap(std::atan2(-R_3_6(2, 1), -R_3_6(2, 0)),
                            evaluate_wrist_solution(wrist, R_3_6, branch)[2]) > 1e-3);
        CHECK(std::isfinite(ns2[5]));
        ++checked;
    }
    CHECK(checked > kConfigurations / 2);
}

TEST_CASE("Part 2 slip: q1 is not turned by 180° for a negative radius", "[course_notes]") {
    Part2Fixture fx;
    for (int k = 0; k < kConfigurations; ++k) {
        const Eigen::VectorXd q = fx.random.configuration(fx.robot);
        const Eigen::Matrix4d goal = compute_forward_kinematics(fx.robot, q).M_0_t.to_matrix();
        const PaulIkResult paul = solve_paul_inverse_kinematics(fx.robot, goal, q);
        if (paul.on_base_axis) continue;
        const Eigen::VectorXd ns2 = course_notes_part2_solutions(fx.robot, paul.steps.M_0_n)[1];
        CAPTURE(q);
        // The library's negative-radius arm turns the base by 180°; the printed column does not.
        CHECK(angle_gap(paul.steps.arm[1].q_arm[0], ns2[0] + kPi) <= kInverseRoundTripTol);
        CHECK(ns2[2] < -fx.robot.joints[2].dh.d);
    }
}

TEST_CASE("Part 2: no line says the wrist formulas drop the DH offsets", "[course_notes]") {
    const Robot robot = load_default_robot();
    for (const auto& column : course_notes_part2_hand_table(robot)) {
        CAPTURE(column.name, column.slip);
        CHECK(column.slip.find("drop the DH offsets") == std::string::npos);
        CHECK(column.slip.find("lacks its square") != std::string::npos);
    }
}

TEST_CASE("Part 2: every derivation slip is printed with its symbolic difference",
          "[course_notes]") {
    const Robot robot = load_default_robot();
    const Eigen::Matrix4d goal = worked_example_goal_pose();
    const PaulIkResult paul =
        solve_paul_inverse_kinematics(robot, goal, worked_example_q_initial());
    std::ostringstream out;
    std::streambuf* old = std::cout.rdbuf(out.rdbuf());
    const nlohmann::json json = print_course_notes_part2_derivation(robot, paul);
    std::cout.rdbuf(old);
    const std::vector<CourseNotesFormula<PaulIkResult>> formulas =
        course_notes_part2_derivation(robot);
    REQUIRE(json.size() == formulas.size());
    for (std::size_t k = 0; k < formulas.size(); ++k) {
        CAPTURE(formulas[k].name, out.str());
        CHECK(out.str().find("Course notes, Part 2, " + formulas[k].name + ": ") !=
              std::string::npos);
        CHECK_FALSE(json[k]["symbolic_difference"].empty());
    }
    CHECK(out.str().find("printed - correct") != std::string::npos);
}
