// SPDX-License-Identifier: MIT
// A sampled trajectory (trajectory/sampling) written for people and for MATLAB/Octave:
// CSV, one row per frame: t, q1..qn, qd1..qdn, qdd1..qddn (SI, 17 significant digits);
// MATLAB v5 .mat, as the course's Trajectory.mat: Q, Qd, Qdd (n × nf), t (1 × nf),
// execution_time (1 × 1), all double. Both are written to a temporary file in the target's folder
// and renamed over it (io/atomic_file), so a failed run leaves the previous file intact.
// Proved by tests/io/trajectory_file_test.cpp (read back with matio).
#pragma once

#include <string>

#include "trajectory/sampling.hpp"

namespace robomech {

// Throws InputError naming `what` and the path when the folder is missing or not writable, or
// the file cannot be written.
void write_trajectory_csv(const std::string& path, const SampledTrajectory& samples,
                          const std::string& what = "trajectory CSV");
void write_trajectory_mat(const std::string& path, const SampledTrajectory& samples,
                          const std::string& what = "trajectory .mat");

// The CSV text itself (what write_trajectory_csv writes).
std::string to_trajectory_csv(const SampledTrajectory& samples);

}  // namespace robomech
