// SPDX-License-Identifier: MIT
// The control for back_edge_probe.cpp: the same view compiles the kinematics layer's own headers
// and those below it, so the probe fails for the back edge alone.
#include "kinematics/forward_kinematics.hpp"
#include "math/rigid_transform.hpp"
#include "model/robot.hpp"
