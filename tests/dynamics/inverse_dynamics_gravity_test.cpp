// SPDX-License-Identifier: MIT
// The action-matrix recursion at rest (q̇ = q̈ = 0, so every H0i = 0): only weight acts.
#include <catch2/catch.hpp>

#include "dynamics/energy.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/matrix_operators.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "support/random_states.hpp"
#include "velocity/screw.hpp"

using namespace robomech;
using robomech::kDynamicsTol;

namespace {
Eigen::VectorXd gravity_actions(const Robot& robot, const Eigen::VectorXd& q) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    ChainAccelerations at_rest;
    at_rest.H_0.assign(robot.dof() + 1, AccelerationMatrix());
    at_rest.H_im1_i_in_0 = at_rest.H_0;
    return compute_inverse_dynamics(robot, compute_screws(robot, poses),
                                    compute_pseudo_inertias_in_0(robot, poses), at_rest,
                                    Eigen::VectorXd::Zero(robot.dof()))
        .phi;
}

double potential_energy(const Robot& robot, const Eigen::VectorXd& q) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    ChainVelocities at_rest;
    at_rest.W_0.assign(robot.dof() + 1, MotionMatrix());
    at_rest.W_im1_i_in_0 = at_rest.W_0;
    return compute_energy(robot, at_rest, compute_pseudo_inertias_in_0(robot, poses))
        .potential_total;
}
}  // namespace

TEST_CASE("A slider lifting a mass pushes with m g", "[dynamics][inverse]") {
    const Robot robot = test::make_single_joint_robot(JointType::Prismatic, 3.0);
    CHECK(gravity_actions(robot, Eigen::VectorXd::Constant(1, 0.2))[0] ==
          Approx(3.0 * 9.81).epsilon(1e-14));
}

TEST_CASE("Gravity actions at rest against Simbody, and against dU/dq",
          "[dynamics][inverse][simbody]") {
    test::RandomStates random(131);
    std::vector<Robot> robots = {load_default_robot()};
    for (int n = 2; n <= 12; ++n)
        robots.push_back(random.chain(n, n % 2 ? DhConvention::Standard : DhConvention::Modified));
    const double h = 1e-6;
    for (const Robot& robot : robots) {
        const SimbodyTwin twin(robot);
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.dof());
        for (int k = 0; k < 25; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Eigen::VectorXd phi = gravity_actions(robot, q);
            const Eigen::VectorXd phi_simbody = twin.calc_inverse_dynamics(q, zero, zero);
            CAPTURE(robot.name, q, phi, phi_simbody);
            const double scale = std::max(1.0, phi_simbody.cwiseAbs().maxCoeff());
            CHECK((phi - phi_simbody).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            CHECK(std::abs(potential_energy(robot, q) - twin.calc_potential_energy(q)) <=
                  kDynamicsTol * std::max(1.0, std::abs(twin.calc_potential_energy(q))));
            for (int i = 0; i < robot.dof(); ++i) {
                Eigen::VectorXd up = q, down = q;
                up[i] += h;
                down[i] -= h;
                const double dU =
                    (potential_energy(robot, up) - potential_energy(robot, down)) / (2 * h);
                CHECK(std::abs(dU - phi[i]) <= robomech::kFiniteDifferenceTol * scale);
            }
        }
    }
}

TEST_CASE("Action matrices: weight gives force m g and moment c × m g", "[dynamics][action]") {
    test::RandomStates random(132);
    LinkInertia body;
    body.mass = 2.5;
    body.com_in_link = Eigen::Vector3d(0.3, -0.2, 0.5);
    body.inertia_about_com = random.inertia_about_com(body.mass);
    const Eigen::Vector3d g(0.5, -1.0, -9.7);
    const Eigen::Matrix4d weight =
        skew(make_gravity_acceleration_matrix(g).to_matrix() * to_pseudo_inertia(body).to_matrix());
    const Eigen::Matrix4d expected =
        make_action_matrix(body.mass * g, Eigen::Vector3d::Zero(), body.com_in_link).to_matrix();
    CHECK((weight - expected).cwiseAbs().maxCoeff() < 1e-14);
}
