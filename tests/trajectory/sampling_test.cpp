// SPDX-License-Identifier: MIT
// Sampling on nf frames: the time grid, the frames equal to the profiles, exact end frames, and
// the peak ratios measured on the frames.
#include "trajectory/sampling.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "math/input_error.hpp"
#include "trajectory_checks.hpp"

using namespace robomech;

namespace {
SynchronisedPlan two_joint_plan(ProfileKind kind) {
    Eigen::VectorXd q0(2), q1(2);
    q0 << -0.3, 0.1;
    q1 << 0.9, 0.05;
    const std::vector<JointLimits> limits = {{-3, 3, 1.5, 3.0, 3.0}, {0, 1, 0.5, 1.0, 2.0}};
    return plan_synchronised(kind, q0, q1, limits, {"column", "lift"});
}
}  // namespace

TEST_CASE("Frames are the profiles on a uniform grid from 0 to T", "[sampling]") {
    for (const ProfileKind kind : all_profile_kinds()) {
        const SynchronisedPlan plan = two_joint_plan(kind);
        const int nf = 101;
        const SampledTrajectory samples = sample_trajectory(plan, nf);
        CAPTURE(profile_kind_name(kind), plan.T);
        REQUIRE(samples.t.size() == nf);
        REQUIRE((samples.Q.rows() == 2 && samples.Q.cols() == nf));
        REQUIRE((samples.Qd.rows() == 2 && samples.Qdd.cols() == nf));
        CHECK(samples.execution_time == plan.T);
        CHECK(samples.t[0] == 0.0);
        CHECK(samples.t[nf - 1] == plan.T);
        for (int k = 1; k < nf; ++k)
            CHECK(std::abs(samples.t[k] - samples.t[k - 1] - plan.T / (nf - 1)) < 1e-14 * plan.T);
        for (int i = 0; i < 2; ++i) {
            CHECK(samples.Q(i, 0) == plan.joints[i].profile.q_initial);
            CHECK(samples.Q(i, nf - 1) == plan.joints[i].profile.q_final);
            CHECK(samples.Qd(i, 0) == 0.0);
            CHECK(samples.Qd(i, nf - 1) == 0.0);
            for (int k = 0; k < nf; ++k) {
                const ProfileState state = evaluate_profile(plan.joints[i].profile, samples.t[k]);
                CHECK(samples.Q(i, k) == state.q);
                CHECK(samples.Qd(i, k) == state.qd);
                CHECK(samples.Qdd(i, k) == state.qdd);
            }
        }
    }
}

TEST_CASE("Measured peak ratios approach the exact ones on fine frames", "[sampling]") {
    const std::vector<JointLimits> limits = {{-3, 3, 1.5, 3.0, 3.0}, {0, 1, 0.5, 1.0, 2.0}};
    for (const ProfileKind kind : all_profile_kinds()) {
        const SynchronisedPlan plan = two_joint_plan(kind);
        const SampledPeakRatios measured =
            measure_peak_ratios(sample_trajectory(plan, 20001), limits);
        for (int i = 0; i < 2; ++i) {
            CAPTURE(profile_kind_name(kind), i, measured.velocity[i], measured.acceleration[i],
                    plan.joints[i].velocity_ratio, plan.joints[i].acceleration_ratio);
            CHECK(measured.velocity[i] <= plan.joints[i].velocity_ratio * (1 + 1e-12));
            CHECK(measured.velocity[i] >= plan.joints[i].velocity_ratio * (1 - 1e-6));
            CHECK(measured.acceleration[i] <= plan.joints[i].acceleration_ratio * (1 + 1e-12));
            CHECK(measured.acceleration[i] >= plan.joints[i].acceleration_ratio * (1 - 1e-6));
        }
    }
}

TEST_CASE("Sampling refuses fewer than two frames and bad times", "[sampling]") {
    const SynchronisedPlan plan = two_joint_plan(ProfileKind::Quintic);
    CHECK_THROWS_AS(sample_trajectory(plan, 1), InputError);
    CHECK_THROWS_AS(sample_trajectory(plan, 0), InputError);
    std::vector<Profile> profiles = {plan.joints[0].profile};
    CHECK_THROWS_AS(sample_profiles(profiles, -1.0, 10), InputError);
    CHECK_THROWS_AS(sample_profiles(profiles, NAN, 10), InputError);
    // A longer window than the profile: it rests at its end.
    const SampledTrajectory longer = sample_profiles(profiles, 2.0 * plan.T, 11);
    CHECK(longer.Q(0, 10) == profiles[0].q_final);
    CHECK(longer.Qd(0, 7) == 0.0);
    CHECK_THROWS_AS(measure_peak_ratios(longer, {}), InputError);
}
