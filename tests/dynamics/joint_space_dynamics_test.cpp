// SPDX-License-Identifier: MIT
#include "dynamics/joint_space_dynamics.hpp"

#include <catch2/catch.hpp>

#include "dynamics/energy.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "support/random_states.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

using namespace robomech;
using robomech::kDynamicsTol;

namespace {
double kinetic_energy(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const ChainVelocities velocities = compute_velocities(compute_screws(robot, poses), qd);
    return compute_energy(robot, velocities, compute_pseudo_inertias_in_0(robot, poses))
        .kinetic_total;
}
}  // namespace

TEST_CASE("Inverse dynamics by action matrices against Simbody on 500+ states",
          "[dynamics][inverse][simbody]") {
    test::RandomStates random(141);
    int states = 0;
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const SimbodyTwin twin(robot);
        for (int k = 0; k < 25; ++k, ++states) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot),
                                  qdd = random.accelerations(robot);
            const Eigen::VectorXd phi = compute_joint_actions(robot, q, qd, qdd);
            const Eigen::VectorXd phi_simbody = twin.calc_inverse_dynamics(q, qd, qdd);
            CAPTURE(robot.name, q, qd, qdd, phi, phi_simbody);
            CHECK((phi - phi_simbody).cwiseAbs().maxCoeff() <=
                  kDynamicsTol * phi_simbody.cwiseAbs().maxCoeff());
        }
    }
    CHECK(states >= 500);
}

TEST_CASE("M q̈ + (-F) = φ, forward of inverse returns q̈, armature adds on the diagonal",
          "[dynamics][forward]") {
    test::RandomStates random(142);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        for (int k = 0; k < 10; ++k) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot),
                                  qdd = random.accelerations(robot);
            for (const bool armature : {false, true}) {
                InverseDynamicsOptions options;
                options.armature = armature;
                const Eigen::VectorXd phi = compute_joint_actions(robot, q, qd, qdd, options);
                const JointSpaceDynamics dynamics =
                    compute_joint_space_dynamics(robot, q, qd, options);
                const double scale = std::max(1.0, phi.cwiseAbs().maxCoeff());
                CAPTURE(robot.name, armature, q, qd, qdd);
                CHECK((dynamics.M * qdd - dynamics.F - phi).cwiseAbs().maxCoeff() <=
                      kDynamicsTol * scale);
                const Eigen::VectorXd back = compute_forward_dynamics(robot, q, qd, phi, options);
                CHECK((back - qdd).cwiseAbs().maxCoeff() <=
                      kDynamicsTol * std::max(1.0, qdd.cwiseAbs().maxCoeff()));
            }
        }
    }
}

TEST_CASE("Forward dynamics against Simbody's", "[dynamics][forward][simbody]") {
    test::RandomStates random(143);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const SimbodyTwin twin(robot);
        for (int k = 0; k < 10; ++k) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
            const Eigen::VectorXd phi = random.uniform_vector(robot.dof(), -20, 20);
            const Eigen::VectorXd qdd = compute_forward_dynamics(robot, q, qd, phi);
            const Eigen::VectorXd qdd_simbody = twin.calc_forward_dynamics(q, qd, phi);
            CAPTURE(robot.name, q, qd, phi);
            CHECK((qdd - qdd_simbody).cwiseAbs().maxCoeff() <=
                  kDynamicsTol * std::max(1.0, qdd_simbody.cwiseAbs().maxCoeff()));
        }
    }
}

TEST_CASE("F split by its causes: the parts add to F, each against Simbody",
          "[dynamics][forward][simbody]") {
    test::RandomStates random(149);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const SimbodyTwin twin(robot);
        const Eigen::VectorXd rest = Eigen::VectorXd::Zero(robot.dof());
        for (int k = 0; k < 10; ++k) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
            const Eigen::Vector3d force = random.uniform_vector(3, -30, 30);
            const Eigen::Vector3d moment = random.uniform_vector(3, -5, 5);
            InverseDynamicsOptions options;
            options.external_on_last_link =
                make_tcp_action_matrix(compute_forward_kinematics(robot, q), force, moment);
            const ForceParts parts = compute_force_parts(robot, q, qd, options);
            const Eigen::VectorXd F = compute_joint_space_dynamics(robot, q, qd, options).F;
            const Eigen::VectorXd g_simbody = twin.calc_inverse_dynamics(q, rest, rest);
            const Eigen::VectorXd c_simbody = twin.calc_inverse_dynamics(q, qd, rest) - g_simbody;
            const Eigen::VectorXd pushed_simbody =
                twin.calc_inverse_dynamics(q, rest, rest, force, moment) - g_simbody;
            const double scale = std::max(1.0, F.cwiseAbs().maxCoeff());
            CAPTURE(robot.name, q, qd, parts.weight, parts.velocity_products, parts.external);
            CHECK((parts.total() - F).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            CHECK((parts.weight + g_simbody).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            CHECK((parts.velocity_products + c_simbody).cwiseAbs().maxCoeff() <=
                  kDynamicsTol * scale);
            CHECK((parts.external + pushed_simbody).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            // The velocity products are quadratic in q̇; without gravity the weight is gone.
            const Eigen::VectorXd doubled =
                compute_force_parts(robot, q, 2.0 * qd).velocity_products;
            CHECK((doubled - 4.0 * parts.velocity_products).cwiseAbs().maxCoeff() <=
                  kDynamicsTol * scale);
            InverseDynamicsOptions weightless;
            weightless.gravity = false;
            CHECK(compute_force_parts(robot, q, qd, weightless).weight.isZero(0.0));
        }
    }
}

TEST_CASE("Kinetic energy ½ trace{W J Wᵀ} against Simbody and ½ q̇ᵀ M q̇",
          "[dynamics][energy][simbody]") {
    test::RandomStates random(144);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const SimbodyTwin twin(robot);
        for (int k = 0; k < 20; ++k) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
            const double energy = kinetic_energy(robot, q, qd);
            const double from_M = 0.5 * qd.dot(compute_joint_space_dynamics(robot, q, qd).M * qd);
            CAPTURE(robot.name, q, qd);
            CHECK(std::abs(energy - twin.calc_kinetic_energy(q, qd)) <=
                  kDynamicsTol * std::max(1.0, energy));
            CHECK(std::abs(energy - from_M) <= kDynamicsTol * std::max(1.0, energy));
        }
    }
}

TEST_CASE("Power balance: Σ φ q̇ = d(E + U)/dt along a motion", "[dynamics][energy]") {
    test::RandomStates random(145);
    const double h = 1e-5;
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        for (int k = 0; k < 5; ++k) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot),
                                  qdd = random.accelerations(robot);
            const auto total_energy = [&](double t) {
                const Eigen::VectorXd q_t = q + qd * t + 0.5 * qdd * t * t, qd_t = qd + qdd * t;
                const ChainPoses poses = compute_forward_kinematics(robot, q_t);
                const auto velocities = compute_velocities(compute_screws(robot, poses), qd_t);
                const ChainEnergy e =
                    compute_energy(robot, velocities, compute_pseudo_inertias_in_0(robot, poses));
                return e.kinetic_total + e.potential_total;
            };
            const double power = compute_joint_actions(robot, q, qd, qdd).dot(qd);
            const double dE = (total_energy(h) - total_energy(-h)) / (2 * h);
            CAPTURE(robot.name, q, qd, qdd, power, dE);
            CHECK(std::abs(power - dE) <=
                  robomech::kFiniteDifferenceTol * std::max(1.0, std::abs(power)));
        }
    }
}
