// SPDX-License-Identifier: MIT
// Inverse velocity and acceleration kinematics (course notes Part 3, "Inverse Kinematics ... using
// Jacobian Matrix"): the joint rates that give a tool twist v = (ω, Ṗ) and a twist rate a = (ω̇, P̈):
//   q̇ = J⁻¹ v,     q̈ = J⁻¹ (a - J̇ q̇)
// J⁻¹ exists only away from singularities: when |det J| < tiny (the course's `tiny`) we switch to
// damped least squares, q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ v, and say so; for n ≠ 6 the pseudo-inverse J⁺.
#pragma once

#include <Eigen/Core>
#include <string>

namespace robomech {

// Below this |det J| (n = 6) or manipulability √det(J Jᵀ) / √det(Jᵀ J) (n ≠ 6, the same number
// for a square J) the inverse is replaced by damped least squares. Units of det J: for the course
// robot det J = -d3 cos q5, in metres; 1e-3 is |cos q5| < 1.1e-3 at d3 = 0.9 m, q5 within 0.06°
// of ±90°.
constexpr double kDefaultTiny = 1e-3;
// The damping λ at det J = 0. It grows smoothly from 0 at |det J| = tiny, λ² = λmax² (1 - (w /
// tiny)²), so the joint rates do not jump where the method switches; |q̇| ≤ |v| / (2λ).
constexpr double kDefaultMaxDamping = 1e-2;

struct InverseKinematicsOptions {
    double tiny = kDefaultTiny;
    double max_damping = kDefaultMaxDamping;
};

enum class InverseMethod {
    Inverse,        // n = 6, |det J| ≥ tiny: J⁻¹ (LU solve)
    PseudoInverse,  // n ≠ 6, manipulability ≥ tiny: J⁺ = V Σ⁻¹ Uᵀ (least squares for n < 6,
                    // minimum norm for n > 6)
    DampedLeastSquares,  // |det J| or manipulability < tiny: near or at a singularity
};
std::string to_string(InverseMethod method);

struct InverseSolution {
    Eigen::VectorXd x;  // q̇ (rad/s, m/s) or q̈ (rad/s², m/s²), one per joint
    InverseMethod method = InverseMethod::Inverse;
    double measure = 0.0;   // |det J| (n = 6) or the manipulability (n ≠ 6) that chose the method
    double damping = 0.0;   // λ used (0 unless DampedLeastSquares)
    double residual = 0.0;  // |J x - rhs|, 2-norm: zero up to round-off unless damped or n < 6
    bool singular() const { return method == InverseMethod::DampedLeastSquares; }
};

// Solves J x = rhs by the method above. J: 6 x n; rhs: 6. Throws std::invalid_argument on
// mismatched sizes or options that are not positive and finite. Never divides by a number
// below the damping. Tests: tests/velocity/inverse_velocity_test.cpp.
InverseSolution compute_jacobian_solution(const Eigen::MatrixXd& J, const Eigen::VectorXd& rhs,
                                          const InverseKinematicsOptions& options = {});

// q̇ from the tool twist (ω, Ṗ) in frame 0 (rad/s, m/s), ordered like J's rows.
InverseSolution compute_inverse_velocity(const Eigen::MatrixXd& J, const Eigen::VectorXd& twist,
                                         const InverseKinematicsOptions& options = {});
// q̈ from the twist rate (ω̇, P̈) in frame 0 (rad/s², m/s²) and J̇ q̇ at the current q̇.
InverseSolution compute_inverse_acceleration(const Eigen::MatrixXd& J,
                                             const Eigen::VectorXd& J_dot_qd,
                                             const Eigen::VectorXd& twist_rate,
                                             const InverseKinematicsOptions& options = {});

}  // namespace robomech
