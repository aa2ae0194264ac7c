// SPDX-License-Identifier: MIT
// Synchronisation: T is the largest T_i, every joint ends exactly at T and at rest, no joint
// exceeds a limit, the joint that sets T reaches one, and the course robot's worked example
// plans with every profile.
#include "trajectory/synchronise.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "io/robot_file.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"
#include "trajectory/sampling.hpp"
#include "trajectory_checks.hpp"

using namespace robomech;
using Catch::Matchers::Contains;
using robomech::kTrajectoryLimitTol;

namespace {

// A random motion of n joints, each resting (its goal its start) with probability `resting`,
// and its plan.
struct RandomPlan {
    Eigen::VectorXd q0, q1;
    std::vector<JointLimits> limits;
    SynchronisedPlan plan;
};

RandomPlan plan_random_motion(test::RandomStates& random, ProfileKind kind, int n, double resting) {
    RandomPlan made{Eigen::VectorXd(n), Eigen::VectorXd(n), {}, {}};
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) {
        const test::RandomMotion m = test::random_motion(random);
        made.q0[i] = m.q_initial;
        made.q1[i] =
            random.uniform(0.0, 1.0) < resting ? m.q_initial : m.q_initial + m.displacement;
        made.limits.push_back(m.limits);
        names.push_back("joint " + std::to_string(i + 1));
    }
    made.plan = plan_synchronised(kind, made.q0, made.q1, made.limits, names);
    return made;
}

}  // namespace

TEST_CASE("Synchronised joints all end at T within their limits", "[synchronise]") {
    test::RandomStates random(521);
    for (const ProfileKind kind : all_profile_kinds()) {
        for (int k = 0; k < 300; ++k) {
            const int n = static_cast<int>(random.uniform(1.0, 9.0));
            const RandomPlan made = plan_random_motion(random, kind, n, 0.1);
            const Eigen::VectorXd &q0 = made.q0, &q1 = made.q1;
            const std::vector<JointLimits>& limits = made.limits;
            const SynchronisedPlan& plan = made.plan;
            CAPTURE(profile_kind_name(kind), k, n, plan.T, plan.setting_joint);
            double largest = 0.0;
            for (const JointPlan& joint : plan.joints) largest = std::max(largest, joint.T_min);
            CHECK(plan.T == largest);
            REQUIRE(plan.joints.size() == static_cast<std::size_t>(n));
            if (plan.T > 0.0) {
                REQUIRE(plan.setting_joint >= 0);
                const JointPlan& slowest = plan.joints[plan.setting_joint];
                CHECK(slowest.T_min == plan.T);
                CHECK(std::max(slowest.velocity_ratio, slowest.acceleration_ratio) >=
                      1.0 - kTrajectoryLimitTol);
            }
            for (int i = 0; i < n; ++i) {
                const JointPlan& joint = plan.joints[i];
                CAPTURE(i, joint.T_min, joint.velocity_ratio, joint.acceleration_ratio,
                        timing_case_name(joint.timing_case));
                CHECK(joint.profile.duration == plan.T);
                const ProfileState end = evaluate_profile(joint.profile, plan.T);
                CHECK(end.q == q1[i]);
                CHECK(end.qd == 0.0);
                CHECK(evaluate_profile(joint.profile, 0.0).q == q0[i]);
                CHECK(joint.velocity_ratio <= 1.0 + kTrajectoryLimitTol);
                CHECK(joint.acceleration_ratio <= 1.0 + kTrajectoryLimitTol);
                CHECK(joint.velocity_ratio == Approx(joint.V_r / limits[i].v_max).epsilon(1e-15));
                // A stretched shape is slower in every respect: its ratios drop below 1.
                if (kind != ProfileKind::Trapezoidal && joint.T_min < plan.T) {
                    CHECK(joint.velocity_ratio < 1.0);
                    CHECK(joint.acceleration_ratio < 1.0);
                }
            }
            // Measured on the frames, too.
            const SampledTrajectory samples = sample_trajectory(plan, 400);
            const SampledPeakRatios measured = measure_peak_ratios(samples, limits);
            CHECK(measured.velocity.maxCoeff() <= 1.0 + kTrajectoryLimitTol);
            CHECK(measured.acceleration.maxCoeff() <= 1.0 + kTrajectoryLimitTol);
        }
    }
}

TEST_CASE("The setting joint speeds up hardest at find_peak_acceleration_time", "[synchronise]") {
    test::RandomStates random(733);
    for (const ProfileKind kind : all_profile_kinds()) {
        for (int k = 0; k < 200; ++k) {
            const int n = static_cast<int>(random.uniform(1.0, 7.0));
            const SynchronisedPlan plan = plan_random_motion(random, kind, n, 0.0).plan;
            if (plan.setting_joint < 0) continue;
            const double t = find_peak_acceleration_time(plan);
            const JointPlan& slowest = plan.joints[plan.setting_joint];
            CAPTURE(profile_kind_name(kind), k, plan.T, t, slowest.A_r);
            // Inside the first half; only the cubic peaks at its very start.
            CHECK((kind == ProfileKind::Cubic ? t == 0.0 : t > 0.0));
            CHECK(t < 0.5 * plan.T);
            // |q̈| there is the reached peak A_r, and no sampled instant is higher.
            const double at_t = std::abs(evaluate_profile(slowest.profile, t).qdd);
            CHECK(at_t == Approx(slowest.A_r).epsilon(kTrajectoryLimitTol));
            for (int j = 0; j <= 100; ++j) {
                const double elsewhere =
                    std::abs(evaluate_profile(slowest.profile, plan.T * j / 200.0).qdd);
                CHECK(elsewhere <= at_t * (1.0 + kTrajectoryLimitTol));
            }
        }
    }
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(2, 0.4);
    const std::vector<JointLimits> limits(2, JointLimits{-1, 1, 0.5, 1.0, 1.0});
    CHECK(find_peak_acceleration_time(
              plan_synchronised(ProfileKind::Quintic, q, q, limits, {"a", "b"})) == 0.0);
}

TEST_CASE("A plan where no joint moves has T = 0 and no setting joint", "[synchronise]") {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(3, 0.4);
    const std::vector<JointLimits> limits(3, JointLimits{-1, 1, 0.5, 1.0, 1.0});
    for (const ProfileKind kind : all_profile_kinds()) {
        const SynchronisedPlan plan = plan_synchronised(kind, q, q, limits, {"a", "b", "c"});
        CAPTURE(profile_kind_name(kind));
        CHECK(plan.T == 0.0);
        CHECK(plan.setting_joint == -1);
        for (const JointPlan& joint : plan.joints) {
            CHECK(joint.timing_case == TimingCase::Rest);
            CHECK((joint.V_r == 0.0 && joint.A_r == 0.0 && joint.velocity_ratio == 0.0));
        }
        const SampledTrajectory samples = sample_trajectory(plan, 5);
        CHECK(samples.Q.allFinite());
        CHECK((samples.Q.array() == 0.4).all());
        CHECK((samples.Qd.array() == 0.0).all());
    }
}

TEST_CASE("The worked example synchronises with every profile on the course robot",
          "[synchronise]") {
    const Robot robot = load_default_robot();
    constexpr double deg = kPi / 180.0;
    Eigen::VectorXd q0(6), q1(6);
    q0 << -90 * deg, 0.10, 0.40, 60 * deg, 50 * deg, 20 * deg;  // the worked example's Qin
    q1 << 0.5, 0.6, 0.2, -0.4, 1.0, 2.0;                        // a goal inside every range
    for (const ProfileKind kind : all_profile_kinds()) {
        const SynchronisedPlan plan = plan_synchronised(robot, kind, q0, q1);
        CAPTURE(profile_kind_name(kind), plan.T, plan.setting_joint);
        REQUIRE(plan.setting_joint >= 0);
        CHECK(plan.joints[plan.setting_joint].joint.find("joint ") == 0);
        const JointPlan& slowest = plan.joints[plan.setting_joint];
        CHECK(std::abs(std::max(slowest.velocity_ratio, slowest.acceleration_ratio) - 1.0) <=
              kTrajectoryLimitTol);
        for (const JointPlan& joint : plan.joints) {
            CHECK(joint.velocity_ratio <= 1.0 + kTrajectoryLimitTol);
            CHECK(joint.acceleration_ratio <= 1.0 + kTrajectoryLimitTol);
        }
    }
    // The course's trapezoid: the slowest joint is in its own case, the others stretched.
    const SynchronisedPlan trapezoid = plan_synchronised(robot, ProfileKind::Trapezoidal, q0, q1);
    for (int i = 0; i < robot.dof(); ++i) {
        const RampChoice choice = trapezoid.joints[i].profile.ramps.choice;
        CAPTURE(i, ramp_choice_name(choice));
        if (i == trapezoid.setting_joint)
            CHECK(choice == RampChoice::MinimumTime);
        else
            CHECK(choice != RampChoice::MinimumTime);
    }
}

TEST_CASE("Synchronisation rejects unequal sizes and names a joint with bad limits",
          "[synchronise]") {
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2), q1 = Eigen::VectorXd::Ones(2);
    std::vector<JointLimits> limits(2, JointLimits{-1, 1, 0.5, 1.0, 1.0});
    CHECK_THROWS_AS(plan_synchronised(ProfileKind::Quintic, q0, q1, limits, {"only one"}),
                    InputError);
    CHECK_THROWS_AS(
        plan_synchronised(ProfileKind::Quintic, Eigen::VectorXd(), Eigen::VectorXd(), {}, {}),
        InputError);
    limits[1].a_max = -2.0;
    CHECK_THROWS_WITH(plan_synchronised(ProfileKind::Quintic, q0, q1, limits, {"base", "lift"}),
                      Contains("joint 'lift'") && Contains("a_max") && Contains("-2"));
}
