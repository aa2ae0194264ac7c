// SPDX-License-Identifier: MIT
// One DH row as a Simbody mobilizer: M(i-1,i)(q) = X_PF · X_FM(q) · X_BM⁻¹, with P = body i-1,
// B = body i (= DH frame i) and X_FM(q) the mobilizer's own motion: Pin X_FM = Rz(q), Slider
// X_FM = Tx(q). The Slider moves along x, so a DH prismatic joint turns it onto z:
//   Tz(q) = Ry(-90°) Tx(q) Ry(90°).
// Standard: M = Rz(θ) Tz(d) Tx(a) Rx(α); modified (Craig): M = Rx(α) Tx(a) Rz(θ) Tz(d).
// Tested in tests/simbody/dh_frames_test.cpp.
#pragma once

#include <SimTKcommon.h>

#include "model/robot.hpp"

namespace robomech::bridge {

// The constant frames of one mobilizer: F fixed in the parent P, M fixed in the child B.
struct MobilizerFrames {
    JointType type = JointType::Revolute;  // Revolute -> MobilizedBody::Pin, Prismatic -> Slider
    SimTK::Transform X_PF;                 // frame F in the parent body (m)
    SimTK::Transform X_BM;                 // frame M in the child body (m)
};

// The frames for a DH row (constant parts in rad and m) in the given convention.
MobilizerFrames make_mobilizer_frames(const DhRow& row, DhConvention convention);

}  // namespace robomech::bridge
