// SPDX-License-Identifier: MIT
// The tool wrench's share of φ: φ with the wrench - φ without (action matrices) against
// -J_tᵀ [C; F] (virtual work), against the same difference on the Simbody twin, and the wrench's
// power [C; F]ᵀ J_t q̇ against the power the joints no longer give.
#include "dynamics/tool_wrench.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

ToolWrench random_wrench(test::RandomStates& random) {
    ToolWrench wrench;
    wrench.force = random.uniform_vector(3, -50, 50);
    wrench.moment = random.uniform_vector(3, -10, 10);
    return wrench;
}

}  // namespace

TEST_CASE("The tool wrench's share of φ is -J_t transpose [C; F], here and on Simbody",
          "[dynamics][wrench][simbody]") {
    test::RandomStates random(6063);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const SimbodyTwin twin(robot);
        for (int k = 0; k < 5; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Eigen::VectorXd qd = random.velocities(robot);
            const Eigen::VectorXd qdd = random.accelerations(robot);
            const ToolWrench wrench = random_wrench(random);
            REQUIRE(wrench.given());
            const ToolWrenchShare share = compute_tool_wrench_share(robot, q, qd, qdd, wrench);
            const Eigen::VectorXd on_simbody =
                twin.calc_inverse_dynamics(q, qd, qdd, wrench.force, wrench.moment) -
                twin.calc_inverse_dynamics(q, qd, qdd, Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::Zero());
            CAPTURE(robot.name, q, share.through_inverse_dynamics, share.by_virtual_work,
                    on_simbody);
            REQUIRE(share.by_virtual_work.cwiseAbs().maxCoeff() > 0.0);
            CHECK(share.max_abs_difference() <= kDynamicsTol * share.scale());
            CHECK((on_simbody - share.by_virtual_work).cwiseAbs().maxCoeff() <=
                  kDynamicsTol * share.scale());
        }
    }
}

TEST_CASE("The tool wrench's power is what the joints no longer give", "[dynamics][wrench]") {
    test::RandomStates random(6064);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        for (int k = 0; k < 5; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Eigen::VectorXd qd = random.velocities(robot);
            const ToolWrench wrench = random_wrench(random);
            const double power = compute_tool_wrench_power(robot, q, qd, wrench);
            const double joints_spared =
                -compute_tool_wrench_joint_actions(robot, q, wrench).dot(qd);
            CAPTURE(robot.name, q, qd, power, joints_spared);
            CHECK(power ==
                  Approx(joints_spared).margin(kDynamicsTol * std::max(1.0, std::abs(power))));
        }
    }
    // No wrench, no share and no power.
    const Robot robot = load_default_robot();
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.dof());
    CHECK_FALSE(ToolWrench{}.given());
    CHECK(compute_tool_wrench_joint_actions(robot, q, ToolWrench{}).isZero(0.0));
}
