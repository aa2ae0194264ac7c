// SPDX-License-Identifier: MIT
// The Simbody side of the twin, for the code above the bridge that must see SimTK types (the
// renderer): its system and matter subsystem, its bodies, a state realized at q, and the
// decorations fixed on its bodies, generated for a state as Simbody's own Visualizer does
// (System::calcDecorativeGeometryAndAppend, stages Topology..Position). This header includes
// Simbody, so only files compiled with -UNDEBUG may include it (docs/platform.md).
// Tested in tests/render/robot_decorations_test.cpp.
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <vector>

#include "simbody/simbody_twin.hpp"

namespace robomech::bridge {

// A piece of decorative geometry fixed on body `body` of the twin (0 = Ground, i = link i, whose
// frame B is DH frame i), placed by X_BD (geometry frame D in B, m).
struct BodyDecoration {
    int body = 0;
    SimTK::Transform X_BD;
    SimTK::DecorativeGeometry geometry;
};

struct TwinAccess {
    static const SimTK::MultibodySystem& system(const SimbodyTwin& twin);
    static const SimTK::SimbodyMatterSubsystem& matter(const SimbodyTwin& twin);
    // The mobilized body of body 0..n (throws std::out_of_range outside).
    static const SimTK::MobilizedBody& body(const SimbodyTwin& twin, int body);
    // The tool frame T in the last body n (m).
    static const SimTK::Transform& X_BT(const SimbodyTwin& twin);

    // Sets q (rad or m per joint) in the twin's one state and realizes it to Position. The
    // reference stays valid until the twin's next query (one twin per thread).
    static const SimTK::State& realize_position(const SimbodyTwin& twin, const Eigen::VectorXd& q);

    // Fixes the decorations on the twin's bodies, turns Simbody's default geometry (body frames,
    // mobilizer frames) off, and realizes the topology again. The twin's other queries are
    // unaffected: decorations carry no mass and no constraint.
    static void add_body_decorations(SimbodyTwin& twin,
                                     const std::vector<BodyDecoration>& decorations);

    // Every decoration of the system for a state realized to Position, each with its body id (a
    // MobilizedBodyIndex) and its transform in that body.
    static SimTK::Array_<SimTK::DecorativeGeometry> generate_decorations(const SimbodyTwin& twin,
                                                                         const SimTK::State& state);
};

}  // namespace robomech::bridge
