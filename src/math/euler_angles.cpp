// SPDX-License-Identifier: MIT
#include "math/euler_angles.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "math/homogeneous.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"

namespace robomech {
namespace {

Matrix3 rotation_about(char axis, Real angle) {
    switch (axis) {
        case 'X':
            return make_Rx(angle).topLeftCorner<3, 3>();
        case 'Y':
            return make_Ry(angle).topLeftCorner<3, 3>();
        default:
            return make_Rz(angle).topLeftCorner<3, 3>();
    }
}

std::array<char, 3> axes_of(EulerConvention convention) {
    switch (convention) {
        case EulerConvention::XYZ:
            return {'X', 'Y', 'Z'};
        case EulerConvention::ZXZ:
            return {'Z', 'X', 'Z'};
        default:
            return {'Z', 'Y', 'Z'};
    }
}

Vector3 unit_axis(char axis) {
    switch (axis) {
        case 'X':
            return Vector3::UnitX();
        case 'Y':
            return Vector3::UnitY();
        default:
            return Vector3::UnitZ();
    }
}

Real wrap_to_pi(Real angle) {
    Real wrapped = remainder(angle, 2.0 * kPi);
    if (wrapped <= -kPi) wrapped += 2.0 * kPi;
    return wrapped;
}

}  // namespace

Vector3 make_euler_axis(EulerConvention convention, int k) {
    return unit_axis(axes_of(convention)[k]);
}

// Given φ, the rest R' = R1(φ)ᵀ R = R2(θ) R3(ψ) determines θ and ψ exactly.
Vector3 complete_euler_angles(EulerConvention convention, const Matrix3& R, Real phi) {
    const auto axes = axes_of(convention);
    const Matrix3 rest = rotation_about(axes[0], phi).transpose() * R;
    Real theta = 0.0, psi = 0.0;
    if (axes[1] == 'Y') {
        // Ry(θ) Rz(ψ) = [cθcψ -cθsψ sθ; sψ cψ 0; -sθcψ sθsψ cθ]
        theta = atan2(rest(0, 2), rest(2, 2));
        psi = atan2(rest(1, 0), rest(1, 1));
    } else {
        // Rx(θ) Rz(ψ) = [cψ -sψ 0; cθsψ cθcψ -sθ; sθsψ sθcψ cθ]
        theta = atan2(-rest(1, 2), rest(2, 2));
        psi = atan2(-rest(0, 1), rest(0, 0));
    }
    return Vector3(wrap_to_pi(phi), theta, wrap_to_pi(psi));
}

std::string to_string(EulerConvention convention) {
    const auto axes = axes_of(convention);
    return std::string(axes.begin(), axes.end());
}

EulerConvention parse_euler_convention(const std::string& name) {
    std::string upper = name;
    std::transform(upper.begin(), upper.end(), upper.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    for (const EulerConvention convention : kEulerConventions)
        if (to_string(convention) == upper) return convention;
    throw InputError("unknown Euler convention '" + name + "': expected XYZ, ZXZ or ZYZ");
}

Matrix3 make_rotation_from_euler(EulerConvention convention, const Vector3& angles) {
    const auto axes = axes_of(convention);
    return rotation_about(axes[0], angles[0]) * rotation_about(axes[1], angles[1]) *
           rotation_about(axes[2], angles[2]);
}

EulerAngles to_euler_angles(EulerConvention convention, const Matrix3& R,
                            double singular_tolerance) {
    EulerAngles result;
    Real phi = 0.0;
    switch (convention) {
        case EulerConvention::XYZ:
            // r23 = -sφ cθ, r33 = cφ cθ; singular: R = Rx(φ) Ry(±90°), r22 = cφ, r32 = sφ.
            result.singularity_distance = hypot(R(1, 2), R(2, 2));
            result.singular = result.singularity_distance < singular_tolerance;
            phi = result.singular ? atan2(R(2, 1), R(1, 1)) : atan2(-R(1, 2), R(2, 2));
            break;
        case EulerConvention::ZXZ:
            // r13 = sφ sθ, r23 = -cφ sθ; singular: R = Rz(φ) Rx(0 or 180°), r11 = cφ, r21 = sφ.
            result.singularity_distance = hypot(R(0, 2), R(1, 2));
            result.singular = result.singularity_distance < singular_tolerance;
            phi = result.singular ? atan2(R(1, 0), R(0, 0)) : atan2(R(0, 2), -R(1, 2));
            break;
        case EulerConvention::ZYZ:
            // r13 = cφ sθ, r23 = sφ sθ; singular: R = Rz(φ) Ry(0 or 180°), r22 = cφ, r12 = -sφ.
            result.singularity_distance = hypot(R(0, 2), R(1, 2));
            result.singular = result.singularity_distance < singular_tolerance;
            phi = result.singular ? atan2(-R(0, 1), R(1, 1)) : atan2(R(1, 2), R(0, 2));
            break;
    }
    result.branch_1 = complete_euler_angles(convention, R, phi);
    result.branch_2 = complete_euler_angles(convention, R, phi + kPi);
    return result;
}

Matrix3 make_rotation_from_rpy(const Vector3& rpy) {
    return make_rotation_from_euler(EulerConvention::XYZ, -rpy).transpose();
}

Vector3 to_roll_pitch_yaw(const Matrix3& R) {
    return -to_euler_angles(EulerConvention::XYZ, R.transpose()).branch_1;
}

}  // namespace robomech
