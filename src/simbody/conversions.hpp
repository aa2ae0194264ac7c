// SPDX-License-Identifier: MIT
// Conversions between our types (Eigen, LinkInertia) and Simbody's (SimTK), internal to the
// Simbody bridge: this header includes Simbody, so only files compiled with -UNDEBUG see it
// (docs/platform.md, "The NDEBUG trap"). A homogeneous matrix M = [R p; 0 1] is the Transform
// X = (R, p); MassProperties take the inertia about the body origin, I_O = I_C + m (|c|² 1 - c cᵀ).
// Tested in tests/simbody/conversions_test.cpp.
#pragma once

#include <SimTKcommon.h>

#include <Eigen/Core>

#include "model/robot.hpp"

namespace robomech::bridge {

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v);
SimTK::Mat33 to_simtk(const Eigen::Matrix3d& m);
// A rigid homogeneous matrix as a Transform. Throws std::invalid_argument when the matrix is not
// rigid to 1e-9 (RᵀR = 1, det R = 1, last row 0 0 0 1); the rotation is then taken as it is.
SimTK::Transform to_simtk_transform(const Eigen::Matrix4d& M);

Eigen::Vector3d from_simtk(const SimTK::Vec3& v);
Eigen::Matrix3d from_simtk(const SimTK::Mat33& m);
Eigen::Matrix4d from_simtk(const SimTK::Transform& X);

// A link's mass properties (mass kg, centre of mass m and inertia about it kg m², all in the
// link frame) as Simbody's MassProperties: centre of mass in B and inertia about B's origin.
// Throws std::invalid_argument for a negative mass, or a zero mass with a nonzero inertia.
SimTK::MassProperties to_simtk_mass_properties(const LinkInertia& inertia);

}  // namespace robomech::bridge
