// SPDX-License-Identifier: MIT
// Euler angles in the three conventions the course uses (Part 2):
//   XYZ: R = Rx(φ) Ry(θ) Rz(ψ)     ZXZ: R = Rz(φ) Rx(θ) Rz(ψ)     ZYZ: R = Rz(φ) Ry(θ) Rz(ψ)
// (rotations about the moving axes, composed left to right). Each rotation has two angle sets:
// branch 1 with θ in [-90°, 90°] (XYZ) or [0, 180°] (ZXZ, ZYZ), branch 2 with φ + 180°.
// At the convention's singularity (θ = ±90° for XYZ, θ = 0 or 180° for ZXZ/ZYZ) only φ ± ψ is
// defined; we report it in φ and set ψ = 0, and raise `singular`.
#pragma once

#include <array>
#include <string>

#include "math/real.hpp"

namespace robomech {

enum class EulerConvention { XYZ, ZXZ, ZYZ };

constexpr std::array<EulerConvention, 3> kEulerConventions = {
    EulerConvention::XYZ, EulerConvention::ZXZ, EulerConvention::ZYZ};

std::string to_string(EulerConvention convention);

// "XYZ", "ZXZ" or "ZYZ" (case-insensitive); throws InputError naming the allowed values.
EulerConvention parse_euler_convention(const std::string& name);

// The unit axis of the k-th rotation (k = 0, 1, 2) of the convention, in its own frame:
// XYZ gives x, y, z; ZXZ z, x, z; ZYZ z, y, z.
Vector3 make_euler_axis(EulerConvention convention, int k);

// The rotation R for angles (φ, θ, ψ) in rad.
Matrix3 make_rotation_from_euler(EulerConvention convention, const Vector3& angles);

struct EulerAngles {
    Vector3 branch_1;  // (φ, θ, ψ), rad, each in (-π, π]
    Vector3 branch_2;
    bool singular = false;            // θ at the convention's singularity (within the tolerance)
    Real singularity_distance = 0.0;  // |cos θ| (XYZ) or |sin θ| (ZXZ, ZYZ)
};

// Default distance from the singularity below which it is flagged: |cos θ| or |sin θ| < 1e-9.
constexpr double kEulerSingularTolerance = 1e-9;

// Both angle sets of a rotation matrix. R must be a rotation (orthonormal, det +1).
// Every set returned rebuilds R to round-off, also at and near the singularity, because ψ is
// recovered from R after φ has been taken out (so an ill-defined φ never spoils R).
EulerAngles to_euler_angles(EulerConvention convention, const Matrix3& R,
                            double singular_tolerance = kEulerSingularTolerance);

// Given the first angle φ, the other two follow exactly from R1(φ)ᵀ R = R2(θ) R3(ψ): the set
// (φ, θ, ψ) rebuilds R whenever such a θ, ψ exist (always, if φ came from to_euler_angles or
// R is at the singularity). Used where φ is chosen, e.g. to keep a wrist joint still.
Vector3 complete_euler_angles(EulerConvention convention, const Matrix3& R, Real phi);

// URDF's roll-pitch-yaw (fixed axes x, y, z): R = Rz(yaw) Ry(pitch) Rx(roll), angles (roll,
// pitch, yaw) in rad. Read as the XYZ set of Rᵀ = Rx(-roll) Ry(-pitch) Rz(-yaw), so the
// singularity (pitch = ±90°) is handled as to_euler_angles handles it: the set rebuilds R.
Matrix3 make_rotation_from_rpy(const Vector3& rpy);
Vector3 to_roll_pitch_yaw(const Matrix3& R);

}  // namespace robomech
