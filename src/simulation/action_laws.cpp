// SPDX-License-Identifier: MIT
#include "simulation/action_laws.hpp"

#include "dynamics/joint_space_dynamics.hpp"

namespace robomech {

ActionLaw make_zero_actions(int dof) {
    return [dof](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {
        return Eigen::VectorXd::Zero(dof).eval();
    };
}

ActionLaw make_constant_actions(const Eigen::VectorXd& phi) {
    return [phi](double, const Eigen::VectorXd&, const Eigen::VectorXd&) { return phi; };
}

ActionLaw make_open_loop_actions(const Robot& robot, PlannedMotion plan,
                                 const InverseDynamicsOptions& dynamics) {
    return [&robot, plan = std::move(plan), dynamics](double t, const Eigen::VectorXd&,
                                                      const Eigen::VectorXd&) {
        const PlannedState planned = plan(t);
        return compute_joint_actions(robot, planned.q, planned.qd, planned.qdd, dynamics);
    };
}

ActionLaw make_computed_torque_actions(const Robot& robot, PlannedMotion plan, double omega,
                                       double zeta, const InverseDynamicsOptions& dynamics) {
    const double Kp = omega * omega, Kd = 2.0 * zeta * omega;
    return [&robot, plan = std::move(plan), Kp, Kd, dynamics](double t, const Eigen::VectorXd& q,
                                                              const Eigen::VectorXd& qd) {
        const PlannedState planned = plan(t);
        const Eigen::VectorXd qdd_command =
            planned.qdd + Kd * (planned.qd - qd) + Kp * (planned.q - q);
        return compute_joint_actions(robot, q, qd, qdd_command, dynamics);
    };
}

}  // namespace robomech
