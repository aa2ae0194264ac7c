// SPDX-License-Identifier: MIT
// The course robot from the installed robomech: its tool frame M0t at the worked example's Qin,
// the joint actions at a state, and the first of them against the Simbody twin.
#include <Eigen/Core>
#include <cmath>
#include <iostream>

#include "dynamics/joint_space_dynamics.hpp"
#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "simbody/simbody_twin.hpp"

int main() {
    using namespace robomech;
    const Robot robot = load_default_robot();  // the course robot, compiled into the library

    // Qin = [-90°, 0.10 m, 0.40 m, 60°, 50°, 20°]; the library works in SI (rad, m).
    const double deg = std::acos(-1.0) / 180.0;
    Eigen::VectorXd q(6);
    q << -90 * deg, 0.10, 0.40, 60 * deg, 50 * deg, 20 * deg;
    std::cout << "M0t at Qin:\n" << compute_forward_kinematics(robot, q).M_0_t.to_matrix() << "\n";

    // The joint actions φ (N m, N) at q with every joint moving: q̇ = 0.5, q̈ = 1 (rad or m, /s).
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(6, 0.5);
    const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(6, 1.0);
    const Eigen::VectorXd phi = compute_joint_actions(robot, q, qd, qdd);
    const Eigen::VectorXd phi_simbody = SimbodyTwin(robot).calc_inverse_dynamics(q, qd, qdd);

    std::cout.precision(15);
    std::cout << "phi1: robomech " << phi[0] << " N m, Simbody " << phi_simbody[0] << " N m\n";
    return std::abs(phi[0] - phi_simbody[0]) <= 1e-9 ? 0 : 1;
}
