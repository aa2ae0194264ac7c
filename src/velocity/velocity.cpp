// SPDX-License-Identifier: MIT
#include "velocity/velocity.hpp"

#include <stdexcept>
#include <string>

namespace robomech {

void compute_velocities(const ChainScrews& screws, const VectorX& qd, ChainVelocities& velocities) {
    const int n = static_cast<int>(screws.L_0.size()) - 1;
    check_joint_vector_size("compute_velocities", "qd", qd, n);
    velocities.W_im1_i_in_0.resize(n + 1);
    velocities.W_0.resize(n + 1);
    velocities.W_im1_i_in_0[0] = MotionMatrix();
    velocities.W_0[0] = MotionMatrix();
    for (int i = 1; i <= n; ++i) {
        velocities.W_im1_i_in_0[i] = screws.L_0[i] * qd[i - 1];
        velocities.W_0[i] = velocities.W_0[i - 1] + velocities.W_im1_i_in_0[i];
    }
}

ChainVelocities compute_velocities(const ChainScrews& screws, const VectorX& qd) {
    ChainVelocities velocities;
    compute_velocities(screws, qd, velocities);
    return velocities;
}

MotionMatrix make_velocity_matrix(const Vector3& omega, const Vector3& v_P, const Vector3& P) {
    return {omega, v_P - omega.cross(P)};
}

}  // namespace robomech
