// SPDX-License-Identifier: MIT
// The one seeded source of random states for the suite. Every test that draws from it prints the
// seed and the state it used on failure (Catch2 CAPTURE), so a failure can be replayed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "model/robot.hpp"

namespace robomech::test {

class RandomStates {
public:
    explicit RandomStates(std::uint64_t seed = 20261214) : engine_(seed) {}

    double uniform(double lo, double hi);
    Eigen::VectorXd uniform_vector(int n, double lo, double hi);

    // A configuration inside every joint's range.
    Eigen::VectorXd configuration(const Robot& robot);
    // Joint velocities / accelerations within +-v_max / +-a_max.
    Eigen::VectorXd velocities(const Robot& robot);
    Eigen::VectorXd accelerations(const Robot& robot);

    // A rotation drawn uniformly (unit quaternion from a 4D Gaussian).
    Eigen::Matrix3d rotation();

    // Positive definite inertia about the centre of mass that satisfies the triangle
    // inequality: principal moments from a random box, then a random rotation.
    Eigen::Matrix3d inertia_about_com(double mass);

    // A random serial chain of n joints (revolute or prismatic at random), random DH constants,
    // random mass properties, random tool and payload, in the given convention.
    Robot chain(int n, DhConvention convention = DhConvention::Standard);

    // The robots most cross-checks run on: the course robot, then one random chain per size
    // n = 2..12 in each DH convention.
    std::vector<Robot> robots_under_test(const Robot& course_robot);

private:
    std::mt19937_64 engine_;
};

// One joint on a fixed base (DH row all zero but its type), carrying one link of `mass` with its
// centre of mass at `com` and inertia 0.01 1 about it; no payload, no armature. Hand cases.
Robot make_single_joint_robot(JointType type, double mass,
                              const Eigen::Vector3d& com = Eigen::Vector3d::Zero());

}  // namespace robomech::test
