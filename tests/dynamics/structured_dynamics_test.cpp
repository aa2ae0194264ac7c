// SPDX-License-Identifier: MIT
// The dynamics from the joint state (one pass on structured matrices) equals the course's
// formulas evaluated here with plain 4x4 products: m_ij = trace{L0i Ĵh L0jᵀ},
// Φ*i = -skew{H0i J0i} + skew{Hg J0i} + Φ*i+1 with φi = -Φ*i•L0i, Ei = ½ trace{W0i J0i W0iᵀ}.
#include <catch2/catch.hpp>

#include "dynamics/energy.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/matrix_operators.hpp"
#include "math/tolerances.hpp"
#include "model/dh.hpp"
#include "support/dense_oracles.hpp"
#include "support/random_states.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

using namespace robomech;
using robomech::kDynamicsTol;
using namespace robomech::test::dense;

namespace {

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(1e-300, b.cwiseAbs().maxCoeff());
}

// The course's formulas with dense 4x4 matrices, from the lessons' 4x4 route.
struct DenseCourse {
    Eigen::MatrixXd M;
    Eigen::VectorXd phi;
    double kinetic = 0.0;
};

DenseCourse evaluate_densely(const Robot& robot, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    const int n = robot.dof();
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    std::vector<Eigen::Matrix4d> L(n + 1), J(n + 1), W(n + 1, Eigen::Matrix4d::Zero()),
        H(n + 1, Eigen::Matrix4d::Zero());
    for (int i = 1; i <= n; ++i) {
        L[i] = to_frame(poses.M_0[joint_axis_frame(robot.convention, i)].to_matrix(),
                        make_screw_matrix_in_own_frame(robot.joints[i - 1].dh.type).to_matrix());
        J[i] = poses.M_0[i].to_matrix() * make_link_pseudo_inertia(robot, i).to_matrix() *
               poses.M_0[i].to_matrix().transpose();
        const Eigen::Matrix4d W_rel = L[i] * qd[i - 1];
        H[i] = H[i - 1] + L[i] * qdd[i - 1] + W_rel * W_rel + 2.0 * W[i - 1] * W_rel;
        W[i] = W[i - 1] + W_rel;
    }
    DenseCourse dense;
    dense.M.resize(n, n);
    for (int i = 1; i <= n; ++i)
        for (int j = 1; j <= n; ++j) {
            Eigen::Matrix4d J_hat = Eigen::Matrix4d::Zero();
            for (int k = std::max(i, j); k <= n; ++k) J_hat += J[k];
            dense.M(i - 1, j - 1) = (L[i] * J_hat * L[j].transpose()).trace();
        }
    const Eigen::Matrix4d Hg = make_gravity_acceleration_matrix(robot.gravity_in_0).to_matrix();
    dense.phi.resize(n);
    Eigen::Matrix4d Phi_star = Eigen::Matrix4d::Zero();
    for (int i = n; i >= 1; --i) {
        Phi_star = -skew(H[i] * J[i]) + skew(Hg * J[i]) + Phi_star;
        dense.phi[i - 1] = -pseudo_scalar_product(Phi_star, L[i]);
    }
    for (int i = 1; i <= n; ++i) dense.kinetic += 0.5 * (W[i] * J[i] * W[i].transpose()).trace();
    return dense;
}

}  // namespace

TEST_CASE("M, φ, q̈ and the kinetic energy from the joint state equal the dense course formulas",
          "[dynamics][structured]") {
    test::RandomStates random(931);
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        const Eigen::VectorXd q = random.configuration(robot);
        const Eigen::VectorXd qd = random.velocities(robot);
        const Eigen::VectorXd qdd = random.accelerations(robot);
        CAPTURE(robot.name, to_string(robot.convention), q.transpose(), qd.transpose(),
                qdd.transpose());
        const DenseCourse dense = evaluate_densely(robot, q, qd, qdd);
        const Eigen::MatrixXd M = compute_mass_matrix(robot, q);
        CHECK(M == M.transpose());
        CHECK(relative(M, dense.M) <= kDynamicsTol);
        // The frame-0 composites lesson 6 prints give the same M through the notes' traces.
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        const ChainScrews screws = compute_screws(robot, poses);
        const CompositePseudoInertias composites =
            compute_composite_pseudo_inertias(compute_pseudo_inertias_in_0(robot, poses));
        Eigen::MatrixXd M_by_traces(robot.dof(), robot.dof());
        for (int i = 1; i <= robot.dof(); ++i)
            for (int j = 1; j <= robot.dof(); ++j)
                M_by_traces(i - 1, j - 1) =
                    (screws.L_0[i].to_matrix() * composites.J_hat[std::max(i, j)].to_matrix() *
                     screws.L_0[j].to_matrix().transpose())
                        .trace();
        CHECK(relative(M_by_traces, dense.M) <= kDynamicsTol);
        const Eigen::VectorXd phi = compute_joint_actions(robot, q, qd, qdd);
        CHECK(relative(phi, dense.phi) <= kDynamicsTol);
        CHECK(relative(compute_forward_dynamics(robot, q, qd, phi), qdd) <= kDynamicsTol);
        CHECK(compute_kinetic_energy(robot, q, qd) == Approx(dense.kinetic).epsilon(kDynamicsTol));
        CHECK(compute_kinetic_energy(robot, q, qd) ==
              Approx(0.5 * qd.dot(M * qd)).epsilon(kDynamicsTol));
        const ChainEnergy energy = compute_energy(robot, compute_velocities(screws, qd),
                                                  compute_pseudo_inertias_in_0(robot, poses));
        CHECK(energy.kinetic_total == Approx(dense.kinetic).epsilon(kDynamicsTol));
    }
}

TEST_CASE("The armature and an external action enter the joint actions as the course adds them",
          "[dynamics][structured]") {
    test::RandomStates random(932);
    const Robot robot = load_default_robot();
    const Eigen::VectorXd q = random.configuration(robot);
    const Eigen::VectorXd qd = random.velocities(robot);
    const Eigen::VectorXd qdd = random.accelerations(robot);
    InverseDynamicsOptions options;
    options.armature = true;
    options.external_on_last_link = make_action_matrix(
        Eigen::Vector3d(3, -2, 5), Eigen::Vector3d(0.5, 1, -1), Eigen::Vector3d(0.2, 1.1, 1.3));
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const ChainScrews screws = compute_screws(robot, poses);
    const ChainAccelerations accelerations =
        compute_accelerations(screws, compute_velocities(screws, qd), qdd);
    const JointActions route = compute_inverse_dynamics(
        robot, screws, compute_pseudo_inertias_in_0(robot, poses), accelerations, qdd, options);
    CHECK(relative(compute_joint_actions(robot, q, qd, qdd, options), route.phi) <= kDynamicsTol);
    // The armature and the external action, added densely to the links-only actions.
    const Eigen::VectorXd links_only = compute_joint_actions(robot, q, qd, qdd);
    const Eigen::Matrix4d Phi_tilde = options.external_on_last_link.to_matrix();
    for (int i = 1; i <= robot.dof(); ++i) {
        const double expected = links_only[i - 1] + robot.joints[i - 1].armature * qdd[i - 1] -
                                pseudo_scalar_product(Phi_tilde, screws.L_0[i].to_matrix());
        CHECK(route.phi[i - 1] == Approx(expected).epsilon(kDynamicsTol).margin(kDynamicsTol));
    }
    const Eigen::VectorXd phi = compute_joint_actions(robot, q, qd, qdd, options);
    CHECK(relative(compute_forward_dynamics(robot, q, qd, phi, options), qdd) <= kDynamicsTol);
    const Eigen::MatrixXd with_armature = compute_mass_matrix(robot, q, true);
    const Eigen::MatrixXd without = compute_mass_matrix(robot, q);
    for (int i = 0; i < robot.dof(); ++i)
        CHECK(with_armature(i, i) - without(i, i) ==
              Approx(robot.joints[i].armature).epsilon(1e-12));
}
