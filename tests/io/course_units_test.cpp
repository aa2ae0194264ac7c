// SPDX-License-Identifier: MIT
// What a person types: numbers (whole text, finite), positive numbers, three-component vectors and
// joint values in course units (degrees / metres) into SI, with the range checked.
#include "io/course_units.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {
constexpr double kDeg = kPi / 180.0;
}

TEST_CASE("Typed numbers: the whole text, finite", "[io][course_units]") {
    CHECK(parse_number("-2.5e1", "x") == -25.0);
    for (const char* bad : {"", "1.5x", "nan", "inf", "-inf", "1e400", "one"})
        CHECK_THROWS_WITH(parse_number(bad, "--tiny"),
                          Contains("--tiny") && Contains("not a finite number"));
    CHECK(parse_positive_number("0.25", "x") == 0.25);
    for (const char* bad : {"0", "-1", "-0"})
        CHECK_THROWS_WITH(parse_positive_number(bad, "--damping"),
                          Contains("--damping") && Contains("positive"));
}

TEST_CASE("Typed vectors: exactly three finite components", "[io][course_units]") {
    CHECK(parse_vector3({"1", "-2", "3.5"}, "--tcp-force", physical::kForce) ==
          Eigen::Vector3d(1, -2, 3.5));
    CHECK_THROWS_WITH(
        parse_vector3({"1", "2"}, "--tcp-force", physical::kForce),
        Contains("--tcp-force") && Contains("expected 3 values") && Contains("got 2"));
    CHECK_THROWS_WITH(parse_vector3({"1", "2", "3", "4"}, "--tcp-moment", physical::kForce),
                      Contains("got 4"));
    CHECK_THROWS_WITH(parse_vector3({"1", "nan", "3"}, "--tcp-moment", physical::kForce),
                      Contains("--tcp-moment value 2"));
}

TEST_CASE("Joint values: degrees and metres in, radians and metres out, range checked",
          "[io][course_units]") {
    const Robot robot = load_default_robot();
    const Eigen::VectorXd q =
        parse_joint_values(robot, {"-90", "0.1", "0.4", "60", "50", "20"}, "--q");
    CHECK(q[0] == Approx(-90 * kDeg).epsilon(1e-15));
    CHECK(q[1] == 0.1);
    CHECK(q[2] == 0.4);
    CHECK(q[3] == Approx(60 * kDeg).epsilon(1e-15));
    Eigen::VectorXd typed(6);
    typed << -90, 0.1, 0.4, 60, 50, 20;
    CHECK(to_course_units(robot, q).isApprox(typed, 1e-14));
    CHECK_THROWS_WITH(parse_joint_values(robot, {"0", "0.1"}, "--q"),
                      Contains("expected 6 values") && Contains("got 2"));
    CHECK_THROWS_WITH(parse_joint_values(robot, {"0", "99", "0.4", "0", "0", "0"}, "--q"),
                      Contains("joint 2") && Contains("outside its range"));
    CHECK_NOTHROW(
        parse_joint_values(robot, {"0", "99", "0.4", "0", "0", "0"}, "--q", RangePolicy::Allow));
    CHECK_THROWS_WITH(parse_joint_values(robot, {"0", "0.1", "x", "0", "0", "0"}, "--q"),
                      Contains("--q value 3") && Contains("joint 3 is prismatic"));
}
