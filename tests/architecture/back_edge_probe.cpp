// SPDX-License-Identifier: MIT
// Compiled against the kinematics layer's view of src/ by tests/CMakeLists.txt: kinematics sits
// below velocity, so this include must not be found. The test passes only on that error.
#include "kinematics/forward_kinematics.hpp"
#include "velocity/jacobian.hpp"
