// SPDX-License-Identifier: MIT
// Acceleration matrices (course notes Part 3, "Acceleration Matrix"): M̈0i = H0i M0i, H = Ẇ + W².
// Legnani's recursion from the screw matrices (all in frame 0):
//   H(i-1,i) = L0i q̈i + (L0i q̇i)²,    H0i = H0,i-1 + H(i-1,i) + 2 W0,i-1 W(i-1,i)
// and the course's own route through the derivatives of the DH matrices (dh_derivatives.hpp):
//   H0i = H0,i-1 + M0,i-1 M̈(i-1,i) M(i,0) + 2 W0,i-1 W(i-1,i),   M(i,0) = M0i⁻¹
// H = [[α]× + [ω]×²  a_O; 0 0]: α = axial(H) ([ω]×² is symmetric), and a point P of the link has
// P̈ = H P (AccelerationMatrix::apply).
#pragma once

#include <vector>

#include "kinematics/forward_kinematics.hpp"
#include "math/motion_matrix.hpp"
#include "math/real.hpp"
#include "model/robot.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// Indexed by frame number (0..n, index 0 the fixed base: zero). All in frame 0, rad/s² in the
// rotation block (Ω̇ + Ω²), m/s² in the last column.
struct ChainAccelerations {
    std::vector<AccelerationMatrix> H_im1_i_in_0;  // H(i-1,i): link i relative to link i-1
    std::vector<AccelerationMatrix> H_0;           // H0i: link i relative to the base
};

// qdd: joint accelerations, rad/s² or m/s², one per joint; `velocities` from compute_velocities
// with the same screws. Throws std::invalid_argument on a wrong size. The one W/H recursion of
// the library. Tests: tests/velocity/acceleration_test.cpp.
ChainAccelerations compute_accelerations(const ChainScrews& screws,
                                         const ChainVelocities& velocities, const VectorX& qdd);
void compute_accelerations(const ChainScrews& screws, const ChainVelocities& velocities,
                           const VectorX& qdd, ChainAccelerations& accelerations);

// The course's route, from the joint values and rates alone (no screw matrix), kept because it
// teaches and checks the recursion above:
//   W(i-1,i) = M0,i-1 Ṁ(i-1,i) M(i,0),  W0i = W0,i-1 + W(i-1,i),
//   H0i = H0,i-1 + M0,i-1 M̈(i-1,i) M(i,0) + 2 W0,i-1 W(i-1,i).
// Ṁ and M̈ are general 4x4 matrices (not rigid), so this route multiplies 4x4s.
struct DhDerivativeRoute {
    std::vector<Matrix4> M_dot_im1_i;   // Ṁ(i-1,i), in frame i-1 (m/s, rad/s)
    std::vector<Matrix4> M_ddot_im1_i;  // M̈(i-1,i), in frame i-1
    ChainVelocities velocities;
    ChainAccelerations accelerations;
};
// poses = compute_forward_kinematics(robot, q). SI joint vectors of size n.
DhDerivativeRoute compute_motion_by_dh_derivatives(const Robot& robot, const ChainPoses& poses,
                                                   const VectorX& q, const VectorX& qd,
                                                   const VectorX& qdd);

// α of a link (rad/s², in the frame H is expressed in): the axial vector of H's rotation block,
// whose [ω]×² part is symmetric — the course's "H0i - W0i²".
Vector3 make_angular_acceleration(const AccelerationMatrix& H);
// H from α, ω and the acceleration a_P of one point P of the link (frame 0):
// ([α]× + [ω]×², a_P - ([α]× + [ω]×²) P).
AccelerationMatrix make_acceleration_matrix(const Vector3& alpha, const Vector3& omega,
                                            const Vector3& a_P, const Vector3& P);

}  // namespace robomech
