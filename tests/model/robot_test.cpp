// SPDX-License-Identifier: MIT
#include "model/robot.hpp"

#include <catch2/catch.hpp>

#include "dynamics/pseudo_inertia.hpp"
#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("The payload adds to the last link as pseudo-inertias add", "[robot][payload]") {
    // Pseudo-inertia matrices are integrals over the mass, so two bodies fixed in one frame
    // have J = J_link + p·J_payload: an identity independent of the parallel-axis code.
    test::RandomStates random(51);
    for (int k = 0; k < 100; ++k) {
        Robot robot = random.chain(3);
        const double ratio = random.uniform(0, 1);
        robot = with_payload_ratio(robot, ratio);
        const Eigen::Matrix4d expected =
            to_pseudo_inertia(robot.links.back().inertia).to_matrix() +
            ratio * to_pseudo_inertia(robot.payload.full_load).to_matrix();
        const Eigen::Matrix4d combined =
            to_pseudo_inertia(make_last_link_with_payload(robot)).to_matrix();
        CAPTURE(k, ratio);
        CHECK((combined - expected).cwiseAbs().maxCoeff() <
              robomech::kInertiaRoundTripTol * 10 * expected.cwiseAbs().maxCoeff());
    }
}

TEST_CASE("Without payload the last link is unchanged, and other links never carry it",
          "[robot][payload]") {
    test::RandomStates random(52);
    const Robot robot = with_payload_ratio(random.chain(4), 0.0);
    const LinkInertia last = make_link_inertia(robot, 4);
    CHECK(last.mass == robot.links[3].inertia.mass);
    CHECK((last.com_in_link - robot.links[3].inertia.com_in_link).norm() < 1e-15);
    CHECK((last.inertia_about_com - robot.links[3].inertia.inertia_about_com).norm() < 1e-15);
    CHECK(make_link_inertia(with_payload_ratio(robot, 1.0), 2).mass == robot.links[1].inertia.mass);
}

TEST_CASE("A payload ratio outside [0, 1] and a link index outside 1..n are refused",
          "[robot][payload]") {
    test::RandomStates random(53);
    const Robot robot = random.chain(2);
    CHECK_THROWS_WITH(with_payload_ratio(robot, 1.5), Catch::Matchers::Contains("[0, 1]"));
    CHECK_THROWS(with_payload_ratio(robot, -0.1));
    CHECK_THROWS(with_payload_ratio(robot, std::nan("")));
    CHECK_THROWS_AS(make_link_inertia(robot, 0), std::out_of_range);
    CHECK_THROWS_AS(make_link_inertia(robot, 3), std::out_of_range);
}
