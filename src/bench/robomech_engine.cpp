// SPDX-License-Identifier: MIT
// robomech itself: for each operation the library's entry point that starts from the joint state
// (forward kinematics: compute_frames, the recursion the Jacobian and the dynamics start from,
// into frames that are reused, as KDL's frames and MuJoCo's mjData are; the lessons'
// compute_forward_kinematics runs the same steps and also writes the 4x4 views they print).
#include <algorithm>
#include <stdexcept>
#include <string>

#include "bench/engine.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "trajectory/synchronise.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"
#include "velocity/velocity.hpp"

namespace robomech::bench {
namespace {

class RobomechEngine final : public Engine {
public:
    explicit RobomechEngine(const Robot& robot)
        : robot_(robot), has_ik_(describe_paul_family_mismatch(robot).empty()) {
        // One synchronised plan from the zero (or mid-range) pose to the far end of each range.
        Eigen::VectorXd q_a(robot.dof()), q_b(robot.dof());
        for (int i = 0; i < robot.dof(); ++i) {
            const JointLimits& limits = robot.joints[i].limits;
            q_a[i] = 0.75 * limits.q_min + 0.25 * limits.q_max;
            q_b[i] = 0.25 * limits.q_min + 0.75 * limits.q_max;
        }
        plan_ = plan_synchronised(robot, ProfileKind::Quintic, q_a, q_b);
    }

    std::string name() const override { return "robomech"; }

    bool supports(Operation operation) const override {
        return operation != Operation::InverseKinematics || has_ik_;
    }

    EngineResults evaluate(const BenchState& s) override {
        EngineResults r;
        const ChainPoses poses = compute_forward_kinematics(robot_, s.q);
        const ChainScrews screws = compute_screw_matrices(robot_, poses);
        r.M_0_t = poses.M_0_t;
        r.tool_jacobian = compute_tool_jacobian(poses, screws);
        r.phi = compute_joint_actions(robot_, s.q, s.qd, s.qdd);
        r.M = compute_mass_matrix(robot_, screws, compute_pseudo_inertias_in_0(robot_, poses));
        r.qdd = compute_forward_dynamics(robot_, s.q, s.qd, s.phi);
        r.kinetic_energy = kinetic_energy(s);
        // The entry points the clock runs give the same as the lessons' 4x4 route.
        check_same(compute_frames(robot_, s.q, frames_).to_matrix(), r.M_0_t, "tool frame");
        check_same(compute_tool_jacobian(robot_, s.q), r.tool_jacobian, "jacobian");
        check_same(compute_mass_matrix(robot_, s.q), r.M, "mass matrix");
        check_same(Eigen::MatrixXd::Constant(1, 1, compute_kinetic_energy(robot_, s.q, s.qd)),
                   Eigen::MatrixXd::Constant(1, 1, r.kinetic_energy), "kinetic energy");
        return r;
    }

    double run(Operation operation, const std::vector<BenchState>& pool, int calls) override {
        double checksum = 0.0;
        const int size = static_cast<int>(pool.size());
        for (int k = 0; k < calls; ++k) checksum += call(operation, pool[k % size]);
        return checksum;
    }

private:
    double call(Operation operation, const BenchState& s) {
        switch (operation) {
            case Operation::ForwardKinematics:
                return compute_frames(robot_, s.q, frames_).p[0];
            case Operation::ToolJacobian:
                return compute_tool_jacobian(robot_, s.q)(3, 0);
            case Operation::InverseDynamics:
                return compute_joint_actions(robot_, s.q, s.qd, s.qdd)[0];
            case Operation::MassMatrix:
                return compute_mass_matrix(robot_, s.q)(0, 0);
            case Operation::ForwardDynamics:
                return compute_forward_dynamics(robot_, s.q, s.qd, s.phi)[0];
            case Operation::KineticEnergy:
                return compute_kinetic_energy(robot_, s.q, s.qd);
            case Operation::InverseKinematics:
                return solve_paul_inverse_kinematics(robot_, s.M_0_t, s.q).solutions[0].q[0];
            case Operation::TrajectoryPoint: {
                double sum = 0.0;
                for (const JointPlan& joint : plan_.joints) {
                    const ProfileState state = evaluate_profile(joint.profile, s.t * plan_.T);
                    sum += state.q + state.qd + state.qdd;
                }
                return sum;
            }
        }
        return 0.0;
    }

    static void check_same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what) {
        const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
        if (!((a - b).cwiseAbs().maxCoeff() <= 1e-12 * scale))
            throw std::runtime_error(std::string("robomech: the fast ") + what +
                                     " differs from the 4x4 route");
    }

    double kinetic_energy(const BenchState& s) const {
        const ChainPoses poses = compute_forward_kinematics(robot_, s.q);
        const ChainVelocities velocities =
            compute_velocities(compute_screw_matrices(robot_, poses), s.qd);
        return compute_energy(robot_, velocities.W_0, compute_pseudo_inertias_in_0(robot_, poses))
            .kinetic_total;
    }

    Robot robot_;
    std::vector<RigidTransform> frames_ = std::vector<RigidTransform>(robot_.dof() + 1);
    bool has_ik_;
    SynchronisedPlan plan_;
};

}  // namespace

std::unique_ptr<Engine> make_robomech_engine(const Robot& robot) {
    return std::make_unique<RobomechEngine>(robot);
}

}  // namespace robomech::bench
