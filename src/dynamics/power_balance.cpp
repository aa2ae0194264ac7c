// SPDX-License-Identifier: MIT
#include "dynamics/power_balance.hpp"

#include <cmath>

#include "dynamics/energy.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech {

double compute_total_energy(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            bool with_armature) {
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const ChainVelocities velocities = compute_velocities(compute_screws(robot, poses), qd);
    const ChainEnergy energy =
        compute_energy(robot, velocities, compute_pseudo_inertias_in_0(robot, poses));
    const double rotors = with_armature ? compute_rotor_kinetic_energy(robot, qd) : 0.0;
    return energy.kinetic_total + energy.potential_total + rotors;
}

double PowerBalance::gap() const { return std::abs(power_in() - energy_rate); }

PowerBalance compute_power_balance(const Robot& robot, const JointMotion& motion, double t,
                                   double h, const ToolWrench& wrench, bool with_armature) {
    const JointMotionState s = motion(t);
    const InverseDynamicsOptions options =
        make_tool_wrench_options(compute_forward_kinematics(robot, s.q), wrench, with_armature);
    const auto energy_at = [&](double time) {
        const JointMotionState at = motion(time);
        return compute_total_energy(robot, at.q, at.qd, with_armature);
    };
    PowerBalance balance;
    balance.joint_power = compute_joint_actions(robot, s.q, s.qd, s.qdd, options).dot(s.qd);
    balance.wrench_power = compute_tool_wrench_power(robot, s.q, s.qd, wrench);
    balance.energy_rate = (energy_at(t + h) - energy_at(t - h)) / (2 * h);
    return balance;
}

}  // namespace robomech
