// SPDX-License-Identifier: MIT
// The Jacobian (course notes Part 3, "Jacobian Matrix"): the tool twist is J q̇, with one column
// per joint read off its screw matrix L0i at the TCP P (frame 0):
//   J(:, i) = [ axial(L0i) ; L0i P ]      (rows 0-2 angular, 3-5 linear: 6 x n, not n x n)
// and its rate J̇(:, i) = [ axial(L̇0i) ; L̇0i P + L0i Ṗ ] with L̇0i = W0,i-1 L0i - L0i W0,i-1,
// so that (ω̇, P̈) = J q̈ + J̇ q̇. The analytic Jacobian replaces ω by the rates of Euler angles.
#pragma once

#include <optional>

#include "kinematics/forward_kinematics.hpp"
#include "math/euler_angles.hpp"
#include "math/real.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// 6 x n Jacobian of link `frame` (1..n) at a point P moving with it (P in frame 0, m): columns
// of joints after `frame` are zero. Same layout as SimbodyTwin::calc_frame_jacobian: rows 0-2
// rad/s and rows 3-5 m/s per unit joint rate. Throws std::out_of_range for a frame outside 1..n.
// The one Jacobian loop of the library. Tests: tests/velocity/jacobian_test.cpp.
MatrixX compute_frame_jacobian(const ChainScrews& screws, int frame, const Vector3& P_0);
// The Jacobian of the tool at the TCP (frame 0).
MatrixX compute_tool_jacobian(const ChainPoses& poses, const ChainScrews& screws);
// The same from the joint values alone (rad or m): the chain's poses and screws first.
MatrixX compute_tool_jacobian(const Robot& robot, const VectorX& q);

// J̇ of link `frame` at the point P moving with it, for the joint rates in `velocities`
// (rad/s² and m/s² per unit joint rate). J̇ q̇ is the part of (ω̇, P̈) that exists with q̈ = 0.
MatrixX compute_frame_jacobian_derivative(const ChainScrews& screws,
                                          const ChainVelocities& velocities, int frame,
                                          const Vector3& P_0);
MatrixX compute_tool_jacobian_derivative(const ChainPoses& poses, const ChainScrews& screws,
                                         const ChainVelocities& velocities);

// How far J is from a singularity. Units are mixed (rad and m), so the numbers depend on the
// choice of metres and on the point the Jacobian is taken at; compare them for one robot only.
struct JacobianProperties {
    std::optional<Real> determinant;  // det J, for a square J only
    VectorX singular_values;          // σ1 ≥ ... ≥ σr, r = min(6, n)
    Real condition_number = 0.0;      // σ1 / σr (infinite when σr = 0)
    // Yoshikawa's manipulability √det(J Jᵀ) for n ≥ 6, √det(Jᵀ J) for n ≤ 6: the product of the
    // singular values, |det J| for a square J.
    Real manipulability = 0.0;
    // The unit joint-rate vector J moves least (right singular vector of σr) and the unit tool
    // twist it then gives (left singular vector): at a singularity, a motion that moves nothing
    // and a twist no joint rate can give.
    VectorX weakest_joint_motion;
    VectorX weakest_twist;
};
JacobianProperties compute_jacobian_properties(const MatrixX& J);

// ω = E(φ, θ, ψ) (φ̇, θ̇, ψ̇)ᵀ for the angles of R = R1(φ) R2(θ) R3(ψ) (about the moving axes):
// the columns of E are axis 1, R1(φ) axis 2 and R1(φ) R2(θ) axis 3 (frame 0). det E = cos θ
// (XYZ) or -sin θ (ZXZ, ZYZ): zero at the convention's singularity.
Matrix3 make_euler_rate_matrix(EulerConvention convention, const Vector3& angles);

// The analytic Jacobian: rows 0-2 the Euler angle rates (φ̇, θ̇, ψ̇) per unit joint rate, rows 3-5
// the TCP velocity as in J. The angles are branch 1 of R0t (to_euler_angles). At the
// convention's singularity E cannot be inverted: `singular` is raised and rows 0-2 hold the
// minimum-norm least-squares rates (E's pseudo-inverse with singular values below the tolerance
// dropped), so nothing is divided by ~0.
struct AnalyticJacobian {
    EulerConvention convention = EulerConvention::XYZ;
    Vector3 angles = Vector3::Zero();  // (φ, θ, ψ), rad
    Matrix3 E = Matrix3::Identity();
    Real E_determinant = 1.0;
    bool singular = false;
    MatrixX J_A;
};
AnalyticJacobian compute_analytic_jacobian(const MatrixX& J, const Matrix3& R_0_t,
                                           EulerConvention convention,
                                           double singular_tolerance = kEulerSingularTolerance);

}  // namespace robomech
