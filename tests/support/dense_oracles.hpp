// SPDX-License-Identifier: MIT
// The course's formulas on full 4x4 matrices, as the notes write them: the oracles the library's
// structured types (math/rigid_transform.hpp, math/motion_matrix.hpp, ...) are tested against.
// They live in tests/ only: the library has one implementation of each, on the structured types.
// A test file brings them in with `using namespace robomech::test::dense;`.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace robomech::test::dense {

// X given in frame b, expressed in frame a: M_a_b X M_a_b⁻¹ (the general inverse, on purpose).
inline Eigen::Matrix4d to_frame(const Eigen::Matrix4d& M_a_b, const Eigen::Matrix4d& X_in_b) {
    return M_a_b * X_in_b * M_a_b.inverse();
}

// ω of a velocity matrix W = [[ω]× v; 0 0].
inline Eigen::Vector3d make_angular_velocity(const Eigen::Matrix4d& W) {
    return Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
}

// Ṗ = W P, with P as the homogeneous point [P; 1].
inline Eigen::Vector3d make_point_velocity(const Eigen::Matrix4d& W, const Eigen::Vector3d& P) {
    return W.topLeftCorner<3, 3>() * P + W.topRightCorner<3, 1>();
}
inline Eigen::Vector3d make_origin_velocity(const Eigen::Matrix4d& W, const Eigen::Matrix4d& M) {
    return make_point_velocity(W, M.topRightCorner<3, 1>());
}

// P̈ = H P; α = the [α]× of H - W².
inline Eigen::Vector3d make_point_acceleration(const Eigen::Matrix4d& H, const Eigen::Vector3d& P) {
    return H.topLeftCorner<3, 3>() * P + H.topRightCorner<3, 1>();
}
inline Eigen::Vector3d make_origin_acceleration(const Eigen::Matrix4d& H,
                                                const Eigen::Matrix4d& M) {
    return make_point_acceleration(H, M.topRightCorner<3, 1>());
}
inline Eigen::Vector3d make_angular_acceleration(const Eigen::Matrix4d& H,
                                                 const Eigen::Matrix4d& W) {
    const Eigen::Matrix4d D = H - W * W;
    return Eigen::Vector3d(D(2, 1), D(0, 2), D(1, 0));
}

}  // namespace robomech::test::dense
