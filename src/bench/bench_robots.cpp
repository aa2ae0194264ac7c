// SPDX-License-Identifier: MIT
#include "bench/bench_robots.hpp"

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "dynamics/joint_space_dynamics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/units.hpp"

namespace robomech::bench {
namespace {

Eigen::Matrix3d random_rotation(std::mt19937_64& engine) {
    std::normal_distribution<double> gauss;
    Eigen::Quaterniond quaternion(gauss(engine), gauss(engine), gauss(engine), gauss(engine));
    return quaternion.normalized().toRotationMatrix();
}

}  // namespace

Robot make_random_revolute_chain(int n, std::uint64_t seed) {
    std::mt19937_64 engine(seed);
    const auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(engine);
    };
    Robot robot;
    robot.name = "random revolute chain of " + std::to_string(n);
    robot.source = "<random>";
    for (int i = 0; i < n; ++i) {
        Joint joint;
        joint.name = "joint " + std::to_string(i + 1);
        joint.dh = {JointType::Revolute, uniform(-kPi, kPi), uniform(-0.2, 0.2), uniform(-0.2, 0.2),
                    uniform(-kPi, kPi)};
        joint.limits = {-kPi, kPi, 2.0, 4.0, 4.0};
        robot.joints.push_back(joint);
        Link link;
        link.name = "link " + std::to_string(i + 1);
        link.inertia.mass = uniform(0.5, 5.0);
        link.inertia.com_in_link =
            Eigen::Vector3d(uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.1, 0.1));
        // Principal moments of a solid box (so the triangle inequality holds), turned at random.
        const Eigen::Vector3d box(uniform(0.05, 0.3), uniform(0.05, 0.3), uniform(0.05, 0.3));
        const Eigen::Vector3d squares = box.cwiseProduct(box);
        const Eigen::Vector3d principal =
            link.inertia.mass / 12.0 *
            Eigen::Vector3d(squares.y() + squares.z(), squares.x() + squares.z(),
                            squares.x() + squares.y());
        const Eigen::Matrix3d R = random_rotation(engine);
        link.inertia.inertia_about_com = R * principal.asDiagonal() * R.transpose();
        robot.links.push_back(link);
    }
    robot.M_n_t.R = random_rotation(engine);
    robot.M_n_t.p = Eigen::Vector3d(0.0, 0.0, 0.1);
    robot.payload.ratio = 0.0;
    return robot;
}

std::vector<BenchState> make_state_pool(const Robot& robot, int count, std::uint64_t seed) {
    std::mt19937_64 engine(seed);
    const auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(engine);
    };
    const int n = robot.dof();
    std::vector<BenchState> pool(count);
    for (BenchState& state : pool) {
        state.q.resize(n);
        state.qd.resize(n);
        state.qdd.resize(n);
        for (int i = 0; i < n; ++i) {
            const JointLimits& limits = robot.joints[i].limits;
            state.q[i] = uniform(limits.q_min, limits.q_max);
            state.qd[i] = uniform(-limits.v_max, limits.v_max);
            state.qdd[i] = uniform(-limits.a_max, limits.a_max);
        }
        state.phi = compute_joint_actions(robot, state.q, state.qd, state.qdd);
        state.t = uniform(0.0, 1.0);  // a fraction of the plan's T, scaled by the engine
        state.M_0_t = compute_forward_kinematics(robot, state.q).M_0_t.to_matrix();
    }
    return pool;
}

}  // namespace robomech::bench
