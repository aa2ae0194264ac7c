// SPDX-License-Identifier: MIT
// A robot file's chain as a MuJoCo model (MJCF text), one body per link nested in chain order,
// each with one hinge or slide joint along its own z axis through its origin, and a site at the
// tool frame. Standard DH: body i is frame i-1 moved by joint i (placed at M(i-2,i-1)(0) in body
// i-1), so link i's frame is M(i-1,i)(0) inside it; modified DH: body i is frame i itself,
// placed at M(i-1,i)(0). Inertias go in as principal moments (diaginertia) and the rotation of
// the principal axes (quat), which MuJoCo keeps exactly (a fullinertia is diagonalised by its
// compiler to ~1e-12, docs/platform.md). No geoms, contacts, limits, damping or armature.
// Tests: tests/bench/peers_agree_test.cpp.
#pragma once

#include <string>

#include "model/robot.hpp"

namespace robomech::bench {

// The name of the tool frame's site in the model.
constexpr const char* kMjcfToolSite = "tool";

std::string make_mjcf(const Robot& robot);

}  // namespace robomech::bench
