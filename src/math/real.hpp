// SPDX-License-Identifier: MIT
// The one scalar type name of the core: every computed quantity of src/math .. src/dynamics is a
// Real, and the Eigen types it computes with are spelled through the aliases below. In the
// library Real is double and the aliases are exactly Eigen::Vector3d, Eigen::Matrix3d, ..., so
// nothing changes. The benchmark compiles a few core files a second time with
// ROBOMECH_COUNTING_BUILD defined (src/bench/counting/CMakeLists.txt): Real is then CountedReal
// (math/counted_real.hpp), which counts every arithmetic operation the same source performs.
// A type name and a second build, not templates: the core's public API has no template
// parameters.
#pragma once

#include <Eigen/Core>
#include <cmath>

#ifdef ROBOMECH_COUNTING_BUILD
#include "math/counted_real.hpp"
#endif

namespace robomech {

#ifdef ROBOMECH_COUNTING_BUILD
using Real = CountedReal;
#else
using Real = double;
// The math functions are called unqualified on a Real (cos(theta), not std::cos(theta)), so
// that the counting build finds CountedReal's by argument-dependent lookup; here they are std's.
using std::abs;
using std::acos;
using std::asin;
using std::atan2;
using std::cos;
using std::hypot;
using std::isfinite;
using std::isnan;
using std::remainder;
using std::sin;
using std::sqrt;
#endif

using Vector3 = Eigen::Matrix<Real, 3, 1>;
using Vector4 = Eigen::Matrix<Real, 4, 1>;
using Vector6 = Eigen::Matrix<Real, 6, 1>;
using RowVector4 = Eigen::Matrix<Real, 1, 4>;
using Matrix3 = Eigen::Matrix<Real, 3, 3>;
using Matrix4 = Eigen::Matrix<Real, 4, 4>;
using Matrix6 = Eigen::Matrix<Real, 6, 6>;
using VectorX = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
using MatrixX = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;

}  // namespace robomech
