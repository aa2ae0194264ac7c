// SPDX-License-Identifier: MIT
// Forward velocity and acceleration kinematics of the tool centre point (course notes Part 3,
// "Linear/Angular Velocity of the TCP"): with P the TCP in frame 0,
//   P = M0t (0, 0, 0, 1)ᵀ,    Ṗ = W0t P,    P̈ = H0t P,
// where W0t = W0n and H0t = H0n because the tool is rigid with the last link; the tool's angular
// velocity and acceleration are those of link n.
#pragma once

#include <Eigen/Core>

#include "kinematics/forward_kinematics.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

// All in frame 0.
struct TcpVelocity {
    Eigen::Vector3d P_0 = Eigen::Vector3d::Zero();      // TCP position (m)
    Eigen::Vector3d P_dot_0 = Eigen::Vector3d::Zero();  // TCP velocity (m/s)
    Eigen::Vector3d omega_0 = Eigen::Vector3d::Zero();  // tool angular velocity (rad/s)
};
struct TcpAcceleration {
    Eigen::Vector3d P_ddot_0 = Eigen::Vector3d::Zero();     // TCP acceleration (m/s²)
    Eigen::Vector3d omega_dot_0 = Eigen::Vector3d::Zero();  // tool angular acceleration (rad/s²)
};

// Tests: tests/velocity/tcp_motion_test.cpp.
TcpVelocity make_tcp_velocity(const ChainPoses& poses, const ChainVelocities& velocities);
TcpAcceleration make_tcp_acceleration(const ChainPoses& poses,
                                      const ChainAccelerations& accelerations);

// The tool twist (ω, Ṗ) and its rate (ω̇, P̈) as 6-vectors, rows ordered like the Jacobian's
// (0-2 angular, 3-5 linear): what J q̇ and J q̈ + J̇ q̇ give.
Eigen::Matrix<double, 6, 1> to_twist(const TcpVelocity& tcp);
Eigen::Matrix<double, 6, 1> to_twist_rate(const TcpAcceleration& tcp);

}  // namespace robomech
