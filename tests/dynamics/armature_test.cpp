// SPDX-License-Identifier: MIT
// The motors' armature adds diag(armature) to M(q) and armature_i · q̈i to φ: checked against the
// library's M and φ computed with and without it, against the Simbody twin (which models the links
// alone), and against the rotors' kinetic energy.
#include "dynamics/armature.hpp"

#include <catch2/catch.hpp>

#include "dynamics/energy.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("The armature diagonal: M with motors - M without, and against Simbody's calcM",
          "[dynamics][armature][simbody]") {
    test::RandomStates random(6061);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const Eigen::MatrixXd armature = compute_armature_matrix(robot);
        REQUIRE(armature.diagonal().maxCoeff() > 0.0);  // the test sees the motors
        CHECK((armature - Eigen::MatrixXd(armature.diagonal().asDiagonal())).isZero(0.0));
        const SimbodyTwin twin(robot);
        for (int k = 0; k < 5; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Eigen::MatrixXd with_motors = compute_mass_matrix(robot, q, true);
            const Eigen::MatrixXd links_only = compute_mass_matrix(robot, q, false);
            const double scale = std::max(1.0, with_motors.cwiseAbs().maxCoeff());
            CAPTURE(robot.name, q);
            CHECK((with_motors - links_only - armature).cwiseAbs().maxCoeff() <=
                  kRoundingTol * scale);
            CHECK((with_motors - twin.calc_mass_matrix(q) - armature).cwiseAbs().maxCoeff() <=
                  kMassMatrixTol * scale);
        }
    }
}

TEST_CASE("The armature's actions: φ with motors - φ without, and the rotors' energy",
          "[dynamics][armature]") {
    test::RandomStates random(6062);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        for (int k = 0; k < 10; ++k) {
            const Eigen::VectorXd q = random.configuration(robot);
            const Eigen::VectorXd qd = random.velocities(robot);
            const Eigen::VectorXd qdd = random.accelerations(robot);
            InverseDynamicsOptions with_motors;
            with_motors.armature = true;
            const Eigen::VectorXd added = compute_joint_actions(robot, q, qd, qdd, with_motors) -
                                          compute_joint_actions(robot, q, qd, qdd);
            const Eigen::VectorXd expected = compute_armature_actions(robot, qdd);
            CAPTURE(robot.name, q, qd, qdd, added, expected);
            const double scale =
                std::max(1.0, compute_joint_actions(robot, q, qd, qdd).cwiseAbs().maxCoeff());
            CHECK((added - expected).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            // The same diagonal as a quadratic form is the rotors' kinetic energy.
            const double rotors = 0.5 * qd.dot(compute_armature_matrix(robot) * qd);
            CHECK(rotors == Approx(compute_rotor_kinetic_energy(robot, qd))
                                .margin(kRoundingTol * std::max(1.0, rotors)));
        }
    }
}
