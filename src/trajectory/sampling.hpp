// SPDX-License-Identifier: MIT
// A trajectory sampled on nf frames, as the course's Trajectory.mat holds it: Q, Qd, Qdd are
// (number of joints × nf) arrays, t the frame times 0 = t_1 < ... < t_nf = T (uniform), and the
// execution time T. io/trajectory_file writes it as CSV and MATLAB .mat.
// Proved by tests/trajectory/sampling_test.cpp.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/robot.hpp"
#include "trajectory/profile.hpp"
#include "trajectory/synchronise.hpp"

namespace robomech {

struct SampledTrajectory {
    Eigen::RowVectorXd t;         // 1 × nf, s
    Eigen::MatrixXd Q;            // n × nf: rad or m
    Eigen::MatrixXd Qd;           // n × nf: rad/s or m/s
    Eigen::MatrixXd Qdd;          // n × nf: rad/s² or m/s²
    double execution_time = 0.0;  // T, s
};

// nf >= 2 frames over [0, T]; a profile shorter than T rests after its end. T = 0 gives nf
// frames at t = 0. Throws InputError when nf < 2 or T is negative or not finite.
SampledTrajectory sample_profiles(const std::vector<Profile>& profiles, double T, int nf);

// Every joint of a synchronised plan over [0, plan.T].
SampledTrajectory sample_trajectory(const SynchronisedPlan& plan, int nf);

// Peak ratios measured on the frames, per joint: max |q̇|/v_max, and max over the frames of
// q̈/a_max while speeding up (q̈ in the direction of the joint's displacement Q(:, nf) − Q(:, 1))
// and |q̈|/d_max while slowing down.
struct SampledPeakRatios {
    Eigen::VectorXd velocity;
    Eigen::VectorXd acceleration;
};
SampledPeakRatios measure_peak_ratios(const SampledTrajectory& samples,
                                      const std::vector<JointLimits>& limits);

}  // namespace robomech
