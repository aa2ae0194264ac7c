// SPDX-License-Identifier: MIT
// The first and second derivatives of a DH matrix with respect to its joint value (course notes
// Part 3, "we have separately calculated the single and double derivative of the homogeneous
// matrix"), differentiated entry by entry from the closed form of model/dh.hpp:
//   Ṁ(i-1,i) = (∂M/∂q) q̇,     M̈(i-1,i) = (∂²M/∂q²) q̇² + (∂M/∂q) q̈
// They feed the course's own route to the acceleration matrices (acceleration.hpp); they use no
// screw matrix, so the two routes check each other.
#pragma once

#include "math/real.hpp"
#include "model/robot.hpp"

namespace robomech {

// ∂M(i-1,i)/∂q at joint value q (rad or m): per rad for a revolute joint, per m for a prismatic
// one. Tests: tests/velocity/dh_derivatives_test.cpp (against finite differences).
Matrix4 make_dh_transform_derivative(DhConvention convention, const DhRow& row, Real q);
// ∂²M(i-1,i)/∂q² (zero for a prismatic joint).
Matrix4 make_dh_transform_second_derivative(DhConvention convention, const DhRow& row, Real q);

}  // namespace robomech
