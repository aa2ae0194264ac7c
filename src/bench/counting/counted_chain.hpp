// SPDX-License-Identifier: MIT
// The boundary between the benchmark and the counting build of the core (CMakeLists.txt here):
// a chain and a state in plain doubles, no robomech type, so that the normal build (namespace
// robomech, Real = double) and the counting build (namespace robomech_counted, Real =
// CountedReal) can meet in one program. count_operations builds the counting build's Robot from
// the description, runs each operation once, exactly as src/bench/robomech_engine.cpp calls it,
// and returns what the counters saw and what the operations computed.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace robomech_count {

struct JointDescription {
    bool prismatic = false;
    double theta = 0.0, d = 0.0, a = 0.0, alpha = 0.0;  // the DH row's constants, rad and m
    double armature = 0.0;
    // The joint's limits (JointLimits), which the synchronised plan of trajectory_point needs.
    double q_min = 0.0, q_max = 0.0, v_max = 0.0, a_max = 0.0, d_max = 0.0;
};

struct BodyDescription {
    double mass = 0.0;                                            // kg
    Eigen::Vector3d com_in_link = Eigen::Vector3d::Zero();        // m
    Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();  // kg m², link axes
};

struct ChainDescription {
    bool modified_convention = false;  // Craig's (proximal) DH rows, else standard
    std::vector<JointDescription> joints;
    std::vector<BodyDescription> links;  // links[k] moves with joints[k]
    BodyDescription payload;             // at full load, on the last link
    double payload_ratio = 1.0;
    Eigen::Vector3d gravity_in_0 = Eigen::Vector3d(0.0, 0.0, -9.81);
    Eigen::Matrix4d M_n_t = Eigen::Matrix4d::Identity();  // tool frame in the last frame
};

struct StateDescription {
    Eigen::VectorXd q, qd, qdd, phi;  // SI, one per joint
    double t = 0.0;                   // trajectory_point's time, a fraction of the plan's T
    // inverse_kinematics' goal, a pose the robot reaches (counted for Paul's family only).
    Eigen::Matrix4d M_0_t = Eigen::Matrix4d::Identity();
};

// One operation's arithmetic: "multiply-adds" = (multiplications + additions) / 2, the pairs an
// FMA unit executes; divisions and calls (sqrt, sin, cos, atan2, ...) are listed on their own.
struct OperationCount {
    std::string operation;  // the benchmark's name: "fk", "jacobian", ...
    long long multiplications = 0;
    long long additions = 0;  // and subtractions
    long long divisions = 0;
    long long calls = 0;
    double multiply_adds() const { return 0.5 * static_cast<double>(multiplications + additions); }
};

// What the counted operations computed, to compare with the normal build.
struct CountedResults {
    Eigen::Matrix4d M_0_t;
    Eigen::MatrixXd tool_jacobian;
    Eigen::VectorXd phi;  // inverse dynamics at (q, q̇, q̈)
    Eigen::MatrixXd M;
    Eigen::VectorXd qdd_composite;    // forward dynamics at (q, q̇, φ), M and Cholesky
    Eigen::VectorXd qdd_articulated;  // the same by the articulated-body recursion
    double kinetic_energy = 0.0;
    Eigen::MatrixXd trajectory_point;  // n x 3: q, q̇, q̈ of each joint at t
    // Paul's solutions for the goal M_0_t, one column each; empty outside the family.
    Eigen::MatrixXd ik_solutions;
};

struct CountedRun {
    std::vector<OperationCount> counts;  // fk, jacobian, inverse_dynamics, mass_matrix,
                                         // forward_dynamics_crb, forward_dynamics_aba,
                                         // kinetic_energy, trajectory_point, and
                                         // inverse_kinematics for Paul's family
    CountedResults results;
};

CountedRun count_operations(const ChainDescription& chain, const StateDescription& state);

}  // namespace robomech_count
