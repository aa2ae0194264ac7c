// SPDX-License-Identifier: MIT
// Compiled in the counting build (ROBOMECH_COUNTING_BUILD, robomech spelled robomech_counted):
// every robomech name below is the counting build's, every Real a CountedReal.
#include "counted_chain.hpp"

#include <functional>

#include "dynamics/articulated_body.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "math/real.hpp"
#include "trajectory/synchronise.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"

#ifndef ROBOMECH_COUNTING_BUILD
#error "counted_chain.cpp belongs to the counting build (src/bench/counting/CMakeLists.txt)"
#endif

namespace robomech_count {
namespace {

using namespace robomech;

LinkInertia make_counted_inertia(const BodyDescription& body) {
    LinkInertia inertia;
    inertia.mass = body.mass;
    inertia.com_in_link = body.com_in_link.cast<Real>();
    inertia.inertia_about_com = body.inertia_about_com.cast<Real>();
    return inertia;
}

Robot make_counted_robot(const ChainDescription& chain) {
    Robot robot;
    robot.name = "counted";
    robot.convention = chain.modified_convention ? DhConvention::Modified : DhConvention::Standard;
    for (const JointDescription& j : chain.joints) {
        Joint joint;
        joint.dh = DhRow(j.prismatic ? JointType::Prismatic : JointType::Revolute, j.theta, j.d,
                         j.a, j.alpha);
        joint.armature = j.armature;
        joint.limits = {j.q_min, j.q_max, j.v_max, j.a_max, j.d_max};
        robot.joints.push_back(joint);
    }
    for (const BodyDescription& body : chain.links) {
        Link link;
        link.inertia = make_counted_inertia(body);
        robot.links.push_back(link);
    }
    robot.payload.full_load = make_counted_inertia(chain.payload);
    robot.payload.ratio = chain.payload_ratio;
    robot.gravity_in_0 = chain.gravity_in_0.cast<Real>();
    robot.M_n_t = RigidTransform::from_matrix(chain.M_n_t.cast<Real>());
    return robot;
}

// The counters' change over one run of `operation`.
OperationCount count(const std::string& name, const std::function<void()>& operation) {
    const OperationCounts before = counted_operations;
    operation();
    const OperationCounts used = counted_operations - before;
    return {name, used.multiplications, used.additions, used.divisions, used.calls};
}

// robomech_engine.cpp's plan: from a quarter to three quarters of each joint's range.
SynchronisedPlan make_counted_plan(const Robot& robot) {
    VectorX q_a(robot.dof()), q_b(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
        const JointLimits& limits = robot.joints[i].limits;
        q_a[i] = 0.75 * limits.q_min + 0.25 * limits.q_max;
        q_b[i] = 0.25 * limits.q_min + 0.75 * limits.q_max;
    }
    return plan_synchronised(robot, ProfileKind::Quintic, q_a, q_b);
}

template <typename Derived>
Eigen::MatrixXd to_double(const Eigen::MatrixBase<Derived>& x) {
    return x.template cast<double>();
}

}  // namespace

CountedRun count_operations(const ChainDescription& chain, const StateDescription& state) {
    const Robot robot = make_counted_robot(chain);
    const VectorX q = state.q.cast<Real>(), qd = state.qd.cast<Real>();
    const VectorX qdd = state.qdd.cast<Real>(), phi = state.phi.cast<Real>();
    // The storage robomech_engine.cpp reuses across calls: sized by a first call, as it is there.
    ChainDynamicsData data;
    ArticulatedBodyData articulated;
    compute_forward_dynamics(robot, q, qd, phi, {}, data);
    compute_forward_dynamics_articulated(robot, q, qd, phi, {}, articulated);
    CountedRun run;
    CountedResults& r = run.results;
    run.counts.push_back(count("fk", [&] {
        compute_forward_kinematics(robot, q, data.poses);
        r.M_0_t = data.poses.M_0_t.to_matrix().cast<double>();
    }));
    run.counts.push_back(count("jacobian", [&] {
        compute_forward_kinematics(robot, q, data.poses);
        compute_screws(robot, data.poses, data.screws);
        r.tool_jacobian = to_double(compute_tool_jacobian(data.poses, data.screws));
    }));
    run.counts.push_back(count("inverse_dynamics", [&] {
        r.phi = to_double(compute_joint_actions(robot, q, qd, qdd, {}, data));
    }));
    run.counts.push_back(
        count("mass_matrix", [&] { r.M = to_double(compute_mass_matrix(robot, q, false, data)); }));
    run.counts.push_back(count("forward_dynamics_crb", [&] {
        r.qdd_composite = to_double(compute_forward_dynamics(robot, q, qd, phi, {}, data));
    }));
    run.counts.push_back(count("forward_dynamics_aba", [&] {
        r.qdd_articulated =
            to_double(compute_forward_dynamics_articulated(robot, q, qd, phi, {}, articulated));
    }));
    run.counts.push_back(count("kinetic_energy", [&] {
        r.kinetic_energy = static_cast<double>(compute_kinetic_energy(robot, q, qd, data));
    }));
    const SynchronisedPlan plan = make_counted_plan(robot);
    r.trajectory_point.resize(robot.dof(), 3);
    run.counts.push_back(count("trajectory_point", [&] {
        for (int i = 0; i < robot.dof(); ++i) {
            const ProfileState point = evaluate_profile(plan.joints[i].profile, state.t * plan.T);
            r.trajectory_point.row(i) << static_cast<double>(point.q),
                static_cast<double>(point.qd), static_cast<double>(point.qdd);
        }
    }));
    if (describe_paul_family_mismatch(robot).empty()) {
        const Matrix4 goal = state.M_0_t.cast<Real>();
        run.counts.push_back(count("inverse_kinematics", [&] {
            const PaulIkResult ik = solve_paul_inverse_kinematics(robot, goal, q);
            r.ik_solutions.resize(robot.dof(), static_cast<int>(ik.solutions.size()));
            for (std::size_t k = 0; k < ik.solutions.size(); ++k)
                r.ik_solutions.col(static_cast<int>(k)) = to_double(ik.solutions[k].q);
        }));
    }
    return run;
}

}  // namespace robomech_count
