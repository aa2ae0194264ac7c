// SPDX-License-Identifier: MIT
// When an animation's frames are taken, and where the robot is at each. Frames come at a chosen
// rate over a motion of duration T: t_k = k / fps for k = 0, 1, ... while t_k < T, and one last
// frame at T itself, so the video starts on the first pose and ends on the last. An integrated
// motion is stored at its own samples (thousands of them); each frame reads it at t_k by cubic
// Hermite interpolation of (q, q̇) between the two samples around t_k: exact for a cubic, an
// error of O(h⁴) otherwise, far below a pixel. Eigen only. Tested in
// tests/render/animation_timing_test.cpp.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace robomech {

// Throws std::invalid_argument for a duration that is negative or not finite, or an fps that is
// not a finite number > 0. A duration of 0 gives the single frame t = 0.
std::vector<double> make_frame_times(double duration, double fps);

// q at `time` (s) of a motion sampled at the increasing times `t` (s), with joint values `Q` and
// velocities `Qd` (n x samples, SI). Times outside [t_0, t_last] give the end samples. Throws
// std::invalid_argument when the sizes disagree or there are no samples.
Eigen::VectorXd interpolate_motion(const Eigen::VectorXd& t, const Eigen::MatrixXd& Q,
                                   const Eigen::MatrixXd& Qd, double time);

}  // namespace robomech
