// SPDX-License-Identifier: MIT
// A goal pose typed by a person: position (m) and Euler angles (degrees) in a named convention,
// or a 4x4 matrix of 16 numbers, row by row. Everything is checked before it reaches a solver.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace robomech {

// --pose x y z a b c with --euler XYZ|ZXZ|ZYZ: M0t = [R(a, b, c) p; 0 1]. Throws InputError
// naming the option when the count is not 6, a value is not a finite number, or the convention
// does not exist.
Eigen::Matrix4d parse_pose_with_euler_angles(const std::vector<std::string>& values,
                                             const std::string& convention,
                                             const std::string& option);

// --matrix m11 m12 ... m44: 16 numbers, row-major; the rotation must be orthonormal with
// det +1 and the last row 0 0 0 1 (InputError otherwise).
Eigen::Matrix4d parse_pose_matrix(const std::vector<std::string>& values,
                                  const std::string& option);

}  // namespace robomech
