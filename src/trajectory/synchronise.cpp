// SPDX-License-Identifier: MIT
#include "trajectory/synchronise.hpp"

#include <algorithm>

#include "math/input_error.hpp"

namespace robomech {

SynchronisedPlan plan_synchronised(ProfileKind kind, const VectorX& q_initial,
                                   const VectorX& q_final, const std::vector<JointLimits>& limits,
                                   const std::vector<std::string>& joint_names) {
    const int n = static_cast<int>(q_initial.size());
    if (n == 0 || q_final.size() != n || static_cast<int>(limits.size()) != n ||
        static_cast<int>(joint_names.size()) != n)
        throw InputError("synchronisation: expected the same number (>= 1) of initial values (" +
                         std::to_string(q_initial.size()) + "), final values (" +
                         std::to_string(q_final.size()) + "), limits (" +
                         std::to_string(limits.size()) + ") and joint names (" +
                         std::to_string(joint_names.size()) + ")");
    SynchronisedPlan plan;
    plan.kind = kind;
    plan.joints.resize(n);
    // Step 1: each joint's own minimum time T_i; T is the largest.
    for (int i = 0; i < n; ++i) {
        JointPlan& joint = plan.joints[i];
        joint.joint = joint_names[i];
        const MinimumTime minimum =
            make_minimum_time(kind, q_final[i] - q_initial[i], limits[i], joint.joint);
        joint.T_min = minimum.T;
        joint.timing_case = minimum.timing_case;
        if (joint.T_min > plan.T) {
            plan.T = joint.T_min;
            plan.setting_joint = i;
        }
    }
    // Step 2: every joint re-planned to end at T. A joint whose T_i is T keeps its fastest
    // motion (its limits reached exactly); the others are stretched.
    for (int i = 0; i < n; ++i) {
        JointPlan& joint = plan.joints[i];
        joint.profile = joint.T_min == plan.T ? plan_minimum_time(kind, q_initial[i], q_final[i],
                                                                  limits[i], joint.joint)
                                              : plan_with_duration(kind, q_initial[i], q_final[i],
                                                                   limits[i], plan.T, joint.joint);
        const ProfilePeaks peaks = make_profile_peaks(joint.profile);
        joint.V_r = peaks.velocity;
        joint.A_r = peaks.acceleration;
        joint.D_r = peaks.deceleration;
        joint.velocity_ratio = peaks.velocity / limits[i].v_max;
        joint.acceleration_ratio =
            std::max(peaks.acceleration / limits[i].a_max, peaks.deceleration / limits[i].d_max);
    }
    return plan;
}

SynchronisedPlan plan_synchronised(const Robot& robot, ProfileKind kind, const VectorX& q_initial,
                                   const VectorX& q_final) {
    std::vector<JointLimits> limits;
    std::vector<std::string> names;
    for (int i = 0; i < robot.dof(); ++i) {
        limits.push_back(robot.joints[i].limits);
        names.push_back("joint " + std::to_string(i + 1) + ": " + robot.joints[i].name);
    }
    return plan_synchronised(kind, q_initial, q_final, limits, names);
}

Real find_peak_acceleration_time(const SynchronisedPlan& plan) {
    if (plan.setting_joint < 0) return 0.0;
    const Profile& profile = plan.joints[plan.setting_joint].profile;
    if (profile.kind == ProfileKind::Trapezoidal) return 0.5 * profile.ramps.t_a;
    return make_shape_extrema(profile.kind).tau_acceleration * plan.T;
}

}  // namespace robomech
