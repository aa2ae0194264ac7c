// SPDX-License-Identifier: MIT
// The published tolerances (README, "Tolerances"). Every comparison in the suite uses one of
// these names, so tightening one tightens every test that relies on it.
#pragma once

namespace robomech::test {

// Kinematics against Simbody, finite differences and identities: max abs difference.
constexpr double kKinematicsTol = 1e-12;
// Rigidity of a homogeneous matrix: |RᵀR - I| and |det R - 1|.
constexpr double kRigidityTol = 1e-14;
// Euler angles: rotation rebuilt from the angles against the original, max abs difference.
constexpr double kEulerRoundTripTol = 1e-14;
// Mass properties <-> pseudo-inertia round trip, relative to the largest entry.
constexpr double kInertiaRoundTripTol = 1e-14;
// Dynamics (mass matrix, joint actions, accelerations, energy) relative to the magnitude.
constexpr double kDynamicsTol = 1e-9;

// Finite differences (central, step 1e-5): only where a derivative is checked by differences.
constexpr double kFiniteDifferenceTol = 1e-6;

// Velocity and acceleration matrices W, H and what is read from them, against Simbody and
// between the two routes to H: max abs.
constexpr double kMotionTol = 1e-11;
// Inverse velocity / acceleration round trips away from singularities.
constexpr double kInverseRoundTripTol = 1e-9;

// Trajectories (published in the README).
// A peak may exceed its limit by rounding only: peak/limit <= 1 + kTrajectoryLimitTol, and the
// limit a minimum-time motion reaches is reached to within it.
constexpr double kTrajectoryLimitTol = 1e-9;
// Closed forms that should agree to rounding (a few ulps of the result), relative.
constexpr double kTrajectoryExactTol = 1e-12;
// ∫q̇ dt = DQ by 5-point Gauss-Legendre on 64 graded panels, relative to |DQ|.
constexpr double kTrajectoryQuadratureTol = 1e-10;

}  // namespace robomech::test
