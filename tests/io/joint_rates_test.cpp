// SPDX-License-Identifier: MIT
// io/joint_rates: --qd and --qdd as a person types them. (It tests src/io; it lives with the
// velocity tests that need it.)
#include "io/joint_rates.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {

std::string message_of(const Robot& robot, const std::vector<std::string>& values, JointRate rate) {
    try {
        parse_joint_rates(robot, values, "--qd", rate);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("Joint rates in °/s and m/s become rad/s and m/s", "[joint_rates]") {
    const Robot robot = load_default_robot();
    const Eigen::VectorXd qd = parse_joint_rates(robot, {"30", "0.2", "-0.1", "45", "-60", "90"},
                                                 "--qd", JointRate::Velocity);
    REQUIRE(qd.size() == 6);
    CHECK(qd[0] == Approx(kPi / 6).epsilon(1e-15));
    CHECK(qd[1] == 0.2);
    CHECK(qd[2] == -0.1);
    CHECK(qd[5] == Approx(kPi / 2).epsilon(1e-15));
    CHECK(format_joint_rates(robot, qd, JointRate::Velocity, 1) ==
          "q̇1 = 30.0°/s, q̇2 = 0.2 m/s, q̇3 = -0.1 m/s, q̇4 = 45.0°/s, q̇5 = -60.0°/s, q̇6 = 90.0°/s");
    const Eigen::VectorXd qdd = parse_joint_rates(robot, {"180", "1", "-1", "360", "-360", "480"},
                                                  "--qdd", JointRate::Acceleration);
    CHECK(qdd[0] == Approx(kPi).epsilon(1e-15));
    CHECK_THAT(format_joint_rates(robot, qdd, JointRate::Acceleration, 0),
               Contains("q̈6 = 480°/s²"));
}

TEST_CASE("Bad joint rates are refused with the joint, the value and the limit", "[joint_rates]") {
    const Robot robot = load_default_robot();
    CHECK_THAT(message_of(robot, {"1", "2"}, JointRate::Velocity), Contains("expected 6 values"));
    CHECK_THAT(message_of(robot, {"0", "x", "0", "0", "0", "0"}, JointRate::Velocity),
               Contains("'x' is not a finite number"));
    CHECK_THAT(message_of(robot, {"0", "inf", "0", "0", "0", "0"}, JointRate::Velocity),
               Contains("not a finite number"));
    CHECK_THAT(message_of(robot, {"91", "0", "0", "0", "0", "0"}, JointRate::Velocity),
               Contains("joint 1 (revolute) value 91°/s is outside its limit ±90°/s"));
    CHECK_THAT(message_of(robot, {"0", "0", "-0.6", "0", "0", "0"}, JointRate::Velocity),
               Contains("joint 3 (prismatic) value -0.6 m/s is outside its limit ±0.5 m/s"));
    CHECK_THAT(message_of(robot, {"0", "0", "0", "0", "0", "481"}, JointRate::Acceleration),
               Contains("joint 6 (revolute) value 481°/s² is outside its limit ±480°/s²"));
    CHECK(message_of(robot, {"90", "-0.5", "0.5", "180", "-180", "240"}, JointRate::Velocity)
              .empty());
}
