// SPDX-License-Identifier: MIT
#include "trajectory/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "math/input_error.hpp"

namespace robomech {

SampledTrajectory sample_profiles(const std::vector<Profile>& profiles, double T, int nf) {
    if (nf < 2)
        throw InputError("trajectory sampling: the number of frames nf must be >= 2, got " +
                         std::to_string(nf));
    if (!std::isfinite(T) || T < 0.0)
        throw InputError("trajectory sampling: the execution time must be finite and >= 0");
    const int n = static_cast<int>(profiles.size());
    SampledTrajectory samples;
    samples.execution_time = T;
    samples.t.resize(nf);
    samples.Q.resize(n, nf);
    samples.Qd.resize(n, nf);
    samples.Qdd.resize(n, nf);
    for (int k = 0; k < nf; ++k) {
        samples.t[k] = k == nf - 1 ? T : T * k / (nf - 1);
        for (int i = 0; i < n; ++i) {
            const ProfileState state = evaluate_profile(profiles[i], samples.t[k]);
            samples.Q(i, k) = state.q;
            samples.Qd(i, k) = state.qd;
            samples.Qdd(i, k) = state.qdd;
        }
    }
    return samples;
}

SampledTrajectory sample_trajectory(const SynchronisedPlan& plan, int nf) {
    std::vector<Profile> profiles;
    for (const JointPlan& joint : plan.joints) profiles.push_back(joint.profile);
    return sample_profiles(profiles, plan.T, nf);
}

SampledPeakRatios measure_peak_ratios(const SampledTrajectory& samples,
                                      const std::vector<JointLimits>& limits) {
    const int n = static_cast<int>(samples.Q.rows());
    if (static_cast<int>(limits.size()) != n)
        throw InputError("trajectory peak ratios: " + std::to_string(limits.size()) +
                         " joint limits for " + std::to_string(n) + " joints");
    SampledPeakRatios ratios;
    ratios.velocity = Eigen::VectorXd::Zero(n);
    ratios.acceleration = Eigen::VectorXd::Zero(n);
    const int nf = static_cast<int>(samples.Q.cols());
    for (int i = 0; i < n; ++i) {
        const double direction = samples.Q(i, nf - 1) >= samples.Q(i, 0) ? 1.0 : -1.0;
        for (int k = 0; k < nf; ++k) {
            const double qdd = direction * samples.Qdd(i, k);  // > 0 while speeding up
            const double ratio = qdd >= 0.0 ? qdd / limits[i].a_max : -qdd / limits[i].d_max;
            ratios.velocity[i] =
                std::max(ratios.velocity[i], std::abs(samples.Qd(i, k)) / limits[i].v_max);
            ratios.acceleration[i] = std::max(ratios.acceleration[i], ratio);
        }
    }
    return ratios;
}

}  // namespace robomech
