// SPDX-License-Identifier: MIT
#include "dynamics/articulated_body.hpp"

#include <stdexcept>
#include <string>

#include "dynamics/pseudo_inertia.hpp"

namespace robomech {
namespace {

// Out of the loop, so that building the message costs the loop nothing.
[[noreturn]] void refuse_joint_without_inertia(int i) {
    throw std::runtime_error("compute_forward_dynamics_articulated: joint " + std::to_string(i) +
                             " moves no inertia (D is not positive)");
}

// From link n down: I^A_i, Φ^A_i and joint i's U_i, D_i, u_i. What links i..n pass across joint
// i to link i-1 is I^A_i and Φ^A_i with joint i set free: the rank-one updates.
void compute_articulated_inertias(const Robot& robot, const VectorX& phi,
                                  const InverseDynamicsOptions& options,
                                  ArticulatedBodyData& data) {
    const int n = robot.dof();
    const AccelerationMatrix H_g =
        make_gravity_acceleration_matrix(options.gravity ? robot.gravity_in_0 : Vector3::Zero());
    // One carried inertia: I^A_i once link i is added, links i..n with joint i free after the
    // rank-one update (what link i-1 is then given).
    ArticulatedInertia I_A;
    ActionMatrix Phi_A_beyond = options.external_on_last_link;  // Φ̃n beyond link n
    for (int i = n; i >= 1; --i) {
        const MotionMatrix& L_0_i = data.screws.L_0[i];
        I_A.add_rigid_body(data.J_0[i]);
        data.Phi_A[i] =
            Phi_A_beyond + compute_link_action(data.accelerations.H_0[i], H_g, data.J_0[i]);
        data.U[i] = I_A.apply(L_0_i);
        data.D[i] = pseudo_scalar_product(data.U[i], L_0_i);
        if (options.armature) data.D[i] += robot.joints[i - 1].armature;
        if (!(data.D[i] > 0.0)) refuse_joint_without_inertia(i);
        data.D_inverse[i] = 1.0 / data.D[i];
        data.u[i] = phi[i - 1] + pseudo_scalar_product(data.Phi_A[i], L_0_i);
        if (i == 1) break;  // the base takes what is left: nothing to pass on
        I_A.subtract_rank_one(data.U[i], data.D[i]);
        Phi_A_beyond = data.Phi_A[i] - data.U[i] * (data.u[i] * data.D_inverse[i]);
    }
}

}  // namespace

const VectorX& compute_forward_dynamics_articulated(const Robot& robot, const VectorX& q,
                                                    const VectorX& qd, const VectorX& phi,
                                                    const InverseDynamicsOptions& options,
                                                    ArticulatedBodyData& data) {
    const int n = robot.dof();
    check_joint_vector_size("compute_forward_dynamics_articulated", "qd", qd, n);
    check_joint_vector_size("compute_forward_dynamics_articulated", "phi", phi, n);
    compute_forward_kinematics(robot, q, data.poses);
    compute_screws(robot, data.poses, data.screws);
    compute_pseudo_inertias_in_0(robot, data.poses, data.J_0);
    compute_velocities(data.screws, qd, data.velocities);
    data.zero.setZero(n);
    compute_accelerations(data.screws, data.velocities, data.zero, data.accelerations);
    data.Phi_A.resize(n + 1);
    data.U.resize(n + 1);
    data.D.resize(n + 1);
    data.D_inverse.resize(n + 1);
    data.u.resize(n + 1);
    data.A.resize(n + 1);
    compute_articulated_inertias(robot, phi, options, data);
    // From link 1 up: joint i's acceleration from the motion of the link it is carried by.
    data.qdd.resize(n);
    data.A[0] = MotionMatrix();
    for (int i = 1; i <= n; ++i) {
        const Real qdd_i =
            (data.u[i] - pseudo_scalar_product(data.U[i], data.A[i - 1])) * data.D_inverse[i];
        data.qdd[i - 1] = qdd_i;
        data.A[i] = data.A[i - 1] + data.screws.L_0[i] * qdd_i;
    }
    return data.qdd;
}

VectorX compute_forward_dynamics_articulated(const Robot& robot, const VectorX& q,
                                             const VectorX& qd, const VectorX& phi,
                                             const InverseDynamicsOptions& options) {
    ArticulatedBodyData data;
    return compute_forward_dynamics_articulated(robot, q, qd, phi, options, data);
}

}  // namespace robomech
