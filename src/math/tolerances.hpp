// SPDX-License-Identifier: MIT
// The published tolerances (README, "Published tolerances"): the lessons' cross-checks and the
// tests use these names, so tightening one tightens every check that relies on it. The README
// table lists exactly these constants.
#pragma once

namespace robomech {

// Arithmetic checked against a formula worked by hand (a parsed number, a unit conversion, a
// ratio, a pixel): rounding only, relative.
constexpr double kRoundingTol = 1e-12;
// The same for what the renderer holds in float (the normals it hands to OpenGL): a few float
// ulps, relative.
constexpr double kFloatRoundingTol = 1e-6;

// Kinematics (frames, positions, Jacobians) against Simbody, finite differences and identities:
// max abs difference.
constexpr double kKinematicsTol = 1e-12;
// Rigidity of a homogeneous matrix: |RᵀR - I| and |det R - 1|.
constexpr double kRigidityTol = 1e-14;
// Euler angles: rotation rebuilt from the angles against the original, max abs difference.
constexpr double kEulerRoundTripTol = 1e-14;
// Mass properties <-> pseudo-inertia round trip, relative to the largest entry.
constexpr double kInertiaRoundTripTol = 1e-14;
// Dynamics (mass matrix, joint actions, accelerations, energy) relative to the magnitude.
constexpr double kDynamicsTol = 1e-9;
// Required: M(q) against Simbody's calcM, relative to its largest entry (tighter than
// kDynamicsTol; lesson 6 and the mass-matrix test hold M to it).
constexpr double kMassMatrixTol = 1e-10;

// Finite differences (central, step 1e-5): only where a derivative is checked by differences.
constexpr double kFiniteDifferenceTol = 1e-6;

// Velocity and acceleration matrices W, H and what is read from them, against Simbody and
// between the two routes to H: max abs.
constexpr double kMotionTol = 1e-11;
// Inverse velocity / acceleration round trips away from singularities.
constexpr double kInverseRoundTripTol = 1e-9;
// Inverse kinematics (closed form and numerical) reproduces the goal pose, and a TCP driven on a
// straight line stays on it and on the slerp of the tool: max abs.
constexpr double kPoseTol = 1e-10;
// The same within 1e-6 of a singularity (wrist, shoulder, full stretch), where the free or
// ill-conditioned joints are read from entries of the order of that distance: max abs.
constexpr double kNearSingularIkPoseTol = 1e-8;
// A configuration found again among the inverse kinematics' solutions: largest joint difference
// (rad, revolute joints modulo 2π, or m). Looser than the pose, because a joint near a
// singularity is fixed by the pose only to the pose's error over the distance to it.
constexpr double kIkJointMatchTol = 1e-6;

// Trajectories.
// A peak may exceed its limit by rounding only: peak/limit <= 1 + kTrajectoryLimitTol, and the
// limit a minimum-time motion reaches is reached to within it.
constexpr double kTrajectoryLimitTol = 1e-9;
// Required: the joint that sets the synchronised duration T reaches one of its limits,
// |peak/limit - 1| for that joint.
constexpr double kTrajectorySettingTol = 1e-6;
// Closed forms that should agree to rounding (a few ulps of the result), relative.
constexpr double kTrajectoryExactTol = 1e-12;
// ∫q̇ dt = DQ by 5-point Gauss-Legendre on 64 graded panels, relative to |DQ|.
constexpr double kTrajectoryQuadratureTol = 1e-10;

// Forward dynamics integrated by an adaptive solver (lesson 7); a fixed-step solver is not held
// to these, its accuracy being set by its step.
// Open-loop tracking of the planned motion, largest joint error (rad or m): the integrator's
// own error, accumulated over the motion.
constexpr double kOpenLoopTrackingTol = 1e-5;
// Where an open-loop motion is unstable its tracking error exceeds kOpenLoopTrackingTol by the
// integrator's error, amplified; that error must shrink at least to this ratio when the solver's
// tolerance is tightened 100 times (lesson 7), as an integration error does and a disagreement
// between inverse and forward dynamics does not.
constexpr double kIntegrationErrorShrinkRatio = 0.1;
// Tracking with the computed-torque loop, which pulls the error back: largest joint error.
constexpr double kFeedbackTrackingTol = 1e-6;
// Free motion without gravity or actions keeps its energy: largest drift relative to E(0).
constexpr double kEnergyDriftTol = 1e-8;
// Our integration against Simbody's integrator on the twin, largest joint difference: both runs
// carry their integrators' errors.
constexpr double kIntegrationAgreementTol = 1e-6;

// Published values of another toolkit, printed to four decimals (the Robotics Toolbox's own
// tests of its PUMA 560): max abs, in the values' units.
constexpr double kPublishedValueTol = 1e-4;

}  // namespace robomech
