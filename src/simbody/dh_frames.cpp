// SPDX-License-Identifier: MIT
#include "simbody/dh_frames.hpp"

namespace robomech::bridge {
namespace {

const double kQuarterTurn = SimTK::Pi / 2;

SimTK::Transform rot_x(double angle) {
    return SimTK::Transform(SimTK::Rotation(angle, SimTK::XAxis));
}
SimTK::Transform rot_y(double angle) {
    return SimTK::Transform(SimTK::Rotation(angle, SimTK::YAxis));
}
SimTK::Transform rot_z(double angle) {
    return SimTK::Transform(SimTK::Rotation(angle, SimTK::ZAxis));
}
SimTK::Transform trans_x(double a) { return SimTK::Transform(SimTK::Vec3(a, 0, 0)); }
SimTK::Transform trans_z(double d) { return SimTK::Transform(SimTK::Vec3(0, 0, d)); }

}  // namespace

MobilizerFrames make_mobilizer_frames(const DhRow& row, DhConvention convention) {
    MobilizerFrames frames;
    frames.type = row.type;
    const bool standard = convention == DhConvention::Standard;
    // The fixed part before the joint's own motion (in P) and after it (X_BM⁻¹, in B).
    SimTK::Transform X_PF, X_MB;
    if (row.type == JointType::Revolute) {
        // The joint turns about z between Rz(θ0) and Tz(d): Rz(q + θ0) = Rz(θ0) Rz(q).
        X_PF = standard ? rot_z(row.theta) : rot_x(row.alpha()) * trans_x(row.a) * rot_z(row.theta);
        X_MB = standard ? trans_z(row.d) * trans_x(row.a) * rot_x(row.alpha()) : trans_z(row.d);
    } else {
        // The joint slides along z after Tz(d0): Tz(d0 + q) = Tz(d0) Ry(-90°) Tx(q) Ry(90°).
        const SimTK::Transform before =
            standard ? rot_z(row.theta) * trans_z(row.d)
                     : rot_x(row.alpha()) * trans_x(row.a) * rot_z(row.theta) * trans_z(row.d);
        X_PF = before * rot_y(-kQuarterTurn);
        X_MB = standard ? rot_y(kQuarterTurn) * trans_x(row.a) * rot_x(row.alpha())
                        : rot_y(kQuarterTurn);
    }
    frames.X_PF = X_PF;
    frames.X_BM = ~X_MB;  // Simbody's ~ on a Transform is its inverse
    return frames;
}

}  // namespace robomech::bridge
