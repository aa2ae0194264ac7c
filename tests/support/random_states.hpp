// SPDX-License-Identifier: MIT
// The one seeded source of random states for the suite. Every test that draws from it prints the
// seed and the state it used on failure (Catch2 CAPTURE), so a failure can be replayed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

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

private:
    std::mt19937_64 engine_;
};

}  // namespace robomech::test
