// SPDX-License-Identifier: MIT
// A wrench the environment applies on the tool at the TCP: the action-matrix recursion carries
// it down the chain as Simbody does (its force on the last body at the tool station, its torque
// on the body), and what it costs in the joints is -J_tᵀ [C; F], the Jacobian's transpose.
#include <catch2/catch.hpp>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "support/random_states.hpp"
#include "velocity/jacobian.hpp"

using namespace robomech;
using robomech::kDynamicsTol;

TEST_CASE("A wrench at the TCP: against Simbody, and as -J_t transpose in the joints",
          "[dynamics][inverse][simbody][wrench]") {
    test::RandomStates random(4711);
    std::vector<Robot> robots = {load_default_robot()};
    for (int n = 1; n <= 8; ++n)
        robots.push_back(random.chain(n, n % 2 ? DhConvention::Modified : DhConvention::Standard));
    for (const Robot& robot : robots) {
        const SimbodyTwin twin(robot);
        for (int k = 0; k < 20; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Eigen::VectorXd qd = random.velocities(robot);
            const Eigen::VectorXd qdd = random.accelerations(robot);
            const Eigen::Vector3d F = random.uniform_vector(3, -50, 50);
            const Eigen::Vector3d C = random.uniform_vector(3, -10, 10);
            InverseDynamicsOptions options;
            options.external_on_last_link =
                make_tcp_action_matrix(compute_forward_kinematics(robot, q), F, C);
            const Eigen::VectorXd phi = compute_joint_actions(robot, q, qd, qdd, options);
            const Eigen::VectorXd phi_simbody = twin.calc_inverse_dynamics(q, qd, qdd, F, C);
            CAPTURE(robot.name, q, F, C, phi, phi_simbody);
            const double scale = std::max(1.0, phi_simbody.cwiseAbs().maxCoeff());
            CHECK((phi - phi_simbody).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);

            Eigen::VectorXd wrench(6);
            wrench << C, F;
            const Eigen::VectorXd cost =
                phi - compute_joint_actions(robot, q, qd, qdd, InverseDynamicsOptions{});
            CHECK((cost + compute_tool_jacobian(robot, q).transpose() * wrench)
                      .cwiseAbs()
                      .maxCoeff() <= kDynamicsTol * scale);
            // Forward dynamics under the same wrench gives the q̈ back.
            CHECK((compute_forward_dynamics(robot, q, qd, phi, options) - qdd)
                      .cwiseAbs()
                      .maxCoeff() <= kDynamicsTol * std::max(1.0, qdd.cwiseAbs().maxCoeff()));
        }
    }
}

TEST_CASE("A wrench through the TCP's own point: a pure push along a prismatic axis",
          "[dynamics][inverse][wrench]") {
    // One slider along z0 with its TCP on the axis: a push F = (0, 0, -f) on the tool needs the
    // slider to add +f to what it gives without it (the weight m g).
    const Robot robot = test::make_single_joint_robot(JointType::Prismatic, 3.0);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.2), zero = Eigen::VectorXd::Zero(1);
    InverseDynamicsOptions options;
    options.external_on_last_link =
        make_tcp_action_matrix(compute_forward_kinematics(robot, q), Eigen::Vector3d(0, 0, -40.0),
                               Eigen::Vector3d::Zero());
    CHECK(compute_joint_actions(robot, q, zero, zero, options)[0] ==
          Approx(3.0 * 9.81 + 40.0).epsilon(1e-14));
}
