// SPDX-License-Identifier: MIT
// The articulated-body recursion: one joint worked by hand (revolute and prismatic), the same q̈
// as M⁻¹(F + φ) on random states of the course robot and random chains (both DH conventions, R
// and P joints, with and without gravity, armature and an external action), and Simbody's q̈.
#include "dynamics/articulated_body.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "dynamics/joint_space_dynamics.hpp"
#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "simbody/simbody_twin.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

double largest_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a - b).cwiseAbs().maxCoeff();
}

double scale_of(const Eigen::VectorXd& x) { return std::max(1.0, x.cwiseAbs().maxCoeff()); }

}  // namespace

TEST_CASE("Articulated body by hand: one revolute joint under gravity and a motor",
          "[dynamics][articulated]") {
    // Link of mass m with its centre at (r, 0, 0) turning about z, gravity along -y:
    // (0.01 + m r²) q̈ = φ - m g r cos q.
    const double m = 2.0, r = 0.3, g = 9.81;
    Robot robot = test::make_single_joint_robot(JointType::Revolute, m, Eigen::Vector3d(r, 0, 0));
    robot.gravity_in_0 = Eigen::Vector3d(0.0, -g, 0.0);
    for (const double q : {0.0, 0.7, -2.1})
        for (const double phi : {0.0, 1.5}) {
            const Eigen::VectorXd qdd = compute_forward_dynamics_articulated(
                robot, Eigen::VectorXd::Constant(1, q), Eigen::VectorXd::Constant(1, 0.8),
                Eigen::VectorXd::Constant(1, phi));
            const double by_hand = (phi - m * g * r * std::cos(q)) / (0.01 + m * r * r);
            CAPTURE(q, phi, qdd[0], by_hand);
            CHECK(std::abs(qdd[0] - by_hand) <= kDynamicsTol * std::abs(by_hand));
        }
}

TEST_CASE("Articulated body by hand: one prismatic joint with armature and a push",
          "[dynamics][articulated]") {
    // A mass m sliding along z, gravity -g z, armature a, an external force f z on the link:
    // (m + a) q̈ = φ + f - m g.
    const double m = 3.0, a = 0.5, g = 9.81, f = 4.0;
    Robot robot = test::make_single_joint_robot(JointType::Prismatic, m);
    robot.joints[0].armature = a;
    InverseDynamicsOptions options;
    options.armature = true;
    ArticulatedBodyData data;
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.2), qd = q;
    for (const double phi : {0.0, 40.0}) {
        options.external_on_last_link = make_action_matrix(
            Eigen::Vector3d(0, 0, f), Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.2, 0.3));
        const double qdd = compute_forward_dynamics_articulated(
            robot, q, qd, Eigen::VectorXd::Constant(1, phi), options, data)[0];
        const double by_hand = (phi + f - m * g) / (m + a);
        CAPTURE(phi, qdd, by_hand);
        CHECK(std::abs(qdd - by_hand) <= kDynamicsTol * std::abs(by_hand));
        CHECK(std::abs(data.D[1] - (m + a)) <= kDynamicsTol * (m + a));
    }
}

TEST_CASE("Articulated body: I(J) X is skew{X J}, and a free joint passes no action along it",
          "[dynamics][articulated]") {
    test::RandomStates random(171);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        ArticulatedBodyData data;
        const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
        compute_forward_dynamics_articulated(robot, q, qd, Eigen::VectorXd::Zero(robot.dof()), {},
                                             data);
        ArticulatedInertia I_A;  // links i..n, built here as the recursion builds it
        for (int i = robot.dof(); i >= 1; --i) {
            const MotionMatrix X{random.uniform_vector(3, -2, 2), random.uniform_vector(3, -2, 2)};
            const ArticulatedInertia I_link = ArticulatedInertia::from_pseudo_inertia(data.J_0[i]);
            const ActionMatrix by_operator = I_link.apply(X);
            const ActionMatrix by_skew = skew_product(X, data.J_0[i]);
            const Eigen::Matrix<double, 6, 6> I_link_full = I_link.to_matrix();
            const double scale = I_link_full.cwiseAbs().maxCoeff();
            CAPTURE(robot.name, i, q, qd);
            CHECK((by_operator.C - by_skew.C).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            CHECK((by_operator.F - by_skew.F).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            CHECK(I_link_full == I_link_full.transpose());
            // The recursion's U_i and D_i are I^A_i L0i and L0i•U_i; after the rank-one update
            // the links i..n ask nothing of a motion along joint i's own screw: (I - U Uᵀ/D) L = 0.
            I_A.add_rigid_body(data.J_0[i]);
            const MotionMatrix& L = data.screws.L_0[i];
            const ActionMatrix U = I_A.apply(L);
            CHECK((U.C - data.U[i].C).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            CHECK((U.F - data.U[i].F).cwiseAbs().maxCoeff() <= kDynamicsTol * scale);
            CHECK(std::abs(pseudo_scalar_product(U, L) - data.D[i]) <= kDynamicsTol * data.D[i]);
            I_A.subtract_rank_one(U, data.D[i]);
            const ActionMatrix passed = I_A.apply(L);
            const double U_scale = std::max(U.C.cwiseAbs().maxCoeff(), U.F.cwiseAbs().maxCoeff());
            CHECK(passed.C.cwiseAbs().maxCoeff() <= kDynamicsTol * U_scale);
            CHECK(passed.F.cwiseAbs().maxCoeff() <= kDynamicsTol * U_scale);
        }
    }
}

TEST_CASE("Articulated body against M⁻¹(F + φ): gravity, armature and an external action",
          "[dynamics][articulated][forward]") {
    test::RandomStates random(172);
    int states = 0;
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        ArticulatedBodyData articulated;
        ChainDynamicsData composite;
        for (int k = 0; k < 6; ++k) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
            const Eigen::VectorXd phi = random.uniform_vector(robot.dof(), -20, 20);
            InverseDynamicsOptions options;
            options.gravity = k % 2 == 0;
            options.armature = k % 3 != 0;
            if (k >= 3)
                options.external_on_last_link = {random.uniform_vector(3, -5, 5),
                                                 random.uniform_vector(3, -30, 30)};
            const Eigen::VectorXd by_m =
                compute_forward_dynamics(robot, q, qd, phi, options, composite);
            const Eigen::VectorXd& by_recursion =
                compute_forward_dynamics_articulated(robot, q, qd, phi, options, articulated);
            CAPTURE(robot.name, k, q, qd, phi, by_m, by_recursion);
            CHECK(largest_difference(by_recursion, by_m) <= kDynamicsTol * scale_of(by_m));
            ++states;
        }
    }
    CHECK(states >= 100);
}

TEST_CASE("Articulated body against Simbody's forward dynamics",
          "[dynamics][articulated][simbody]") {
    test::RandomStates random(173);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const SimbodyTwin twin(robot);
        ArticulatedBodyData data;
        for (int k = 0; k < 5; ++k) {
            const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
            const Eigen::VectorXd phi = random.uniform_vector(robot.dof(), -20, 20);
            const Eigen::VectorXd& qdd =
                compute_forward_dynamics_articulated(robot, q, qd, phi, {}, data);
            const Eigen::VectorXd qdd_simbody = twin.calc_forward_dynamics(q, qd, phi);
            CAPTURE(robot.name, q, qd, phi, qdd, qdd_simbody);
            CHECK(largest_difference(qdd, qdd_simbody) <= kDynamicsTol * scale_of(qdd_simbody));
        }
    }
}

TEST_CASE("Articulated body: the data is reused, a wrong size is refused",
          "[dynamics][articulated]") {
    test::RandomStates random(174);
    const Robot robot = load_default_robot();
    ArticulatedBodyData data;
    const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
    const Eigen::VectorXd phi = random.uniform_vector(robot.dof(), -20, 20);
    const double* storage =
        compute_forward_dynamics_articulated(robot, q, qd, phi, {}, data).data();
    CHECK(compute_forward_dynamics_articulated(robot, q, qd, phi, {}, data).data() == storage);
    CHECK_THROWS_AS(compute_forward_dynamics_articulated(robot, q, qd, Eigen::VectorXd::Zero(2)),
                    std::invalid_argument);
    CHECK_THROWS_AS(compute_forward_dynamics_articulated(robot, q, Eigen::VectorXd::Zero(2), phi),
                    std::invalid_argument);
}
