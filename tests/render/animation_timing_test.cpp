// SPDX-License-Identifier: MIT
// An animation's frame times (a chosen rate over the motion, ending on its last instant) and the
// integrated motion read at those times (cubic Hermite between samples).
#include "render/animation_timing.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("Frame times: k / fps up to the duration, and a last frame at the duration",
          "[animation]") {
    // A whole number of frame intervals: 0, 1/25, ..., 1 s, 26 frames.
    const std::vector<double> second = make_frame_times(1.0, 25.0);
    REQUIRE(second.size() == 26);
    CHECK(second.front() == 0.0);
    CHECK(second.back() == 1.0);
    CHECK(second[13] == Approx(13.0 / 25.0).epsilon(1e-15));
    // A motion of 1.01 s: the 26 frames up to 1 s, then one at 1.01 s.
    const std::vector<double> longer = make_frame_times(1.01, 25.0);
    REQUIRE(longer.size() == 27);
    CHECK(longer[25] == Approx(1.0).epsilon(1e-15));
    CHECK(longer.back() == 1.01);
    // A motion of no duration is one frame.
    CHECK(make_frame_times(0.0, 25.0) == std::vector<double>{0.0});

    // Any duration and rate: evenly 1/fps apart, only the last interval shorter, never a
    // near-duplicate frame at the end.
    test::RandomStates random(707);
    for (int k = 0; k < 50; ++k) {
        const double duration = random.uniform(0.01, 8.0), fps = random.uniform(1.0, 60.0);
        const std::vector<double> times = make_frame_times(duration, fps);
        CAPTURE(duration, fps);
        REQUIRE(times.size() >= 2);
        CHECK(times.front() == 0.0);
        CHECK(times.back() == duration);
        for (std::size_t j = 1; j + 1 < times.size(); ++j)
            CHECK(times[j] - times[j - 1] == Approx(1.0 / fps).epsilon(1e-12));
        const double last_gap = times.back() - times[times.size() - 2];
        CHECK(last_gap > 1e-6);
        CHECK(last_gap <= 1.0 / fps * (1 + 1e-12));
        // The count follows from the two: ceil(T fps) intervals.
        CHECK(static_cast<double>(times.size()) ==
              Approx(std::ceil(duration * fps - 1e-6 * fps) + 1).epsilon(kRoundingTol));
    }
}

TEST_CASE("Frame times refuse a rate or a duration that is not a positive number", "[animation]") {
    CHECK_THROWS_AS(make_frame_times(1.0, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(make_frame_times(1.0, -25.0), std::invalid_argument);
    CHECK_THROWS_AS(make_frame_times(1.0, std::nan("")), std::invalid_argument);
    CHECK_THROWS_AS(make_frame_times(-1.0, 25.0), std::invalid_argument);
    CHECK_THROWS_AS(make_frame_times(INFINITY, 25.0), std::invalid_argument);
}

TEST_CASE("The motion between samples: a cubic exactly, a smooth motion to O(h^4)", "[animation]") {
    // Two joints moving on cubics, sampled at uneven times with their exact velocities.
    const auto q_at = [](double t) {
        return Eigen::Vector2d(0.3 - 1.2 * t + 0.7 * t * t - 0.25 * t * t * t,
                               -0.1 + 0.4 * t * t * t);
    };
    const auto qd_at = [](double t) {
        return Eigen::Vector2d(-1.2 + 1.4 * t - 0.75 * t * t, 1.2 * t * t);
    };
    Eigen::VectorXd t(5);
    t << 0.0, 0.3, 0.35, 1.1, 2.0;
    Eigen::MatrixXd Q(2, 5), Qd(2, 5);
    for (int k = 0; k < 5; ++k) Q.col(k) = q_at(t[k]), Qd.col(k) = qd_at(t[k]);
    test::RandomStates random(708);
    for (int k = 0; k < 40; ++k) {
        const double time = random.uniform(0.0, 2.0);
        CAPTURE(time);
        CHECK((interpolate_motion(t, Q, Qd, time) - q_at(time)).cwiseAbs().maxCoeff() <=
              robomech::kKinematicsTol);
    }
    // At a sample it is the sample; outside the motion, the end samples.
    CHECK(interpolate_motion(t, Q, Qd, 0.35) == Q.col(2));
    CHECK(interpolate_motion(t, Q, Qd, -1.0) == Q.col(0));
    CHECK(interpolate_motion(t, Q, Qd, 5.0) == Q.col(4));

    // sin t sampled every h = 0.05 s: Hermite's error bound h⁴/384 max|q⁗| = h⁴/384.
    const int samples = 41;
    const double h = 0.05;
    Eigen::VectorXd ts(samples);
    Eigen::MatrixXd S(1, samples), Sd(1, samples);
    for (int k = 0; k < samples; ++k)
        ts[k] = k * h, S(0, k) = std::sin(k * h), Sd(0, k) = std::cos(k * h);
    double worst = 0.0;
    for (int k = 0; k <= 400; ++k) {
        const double time = 2.0 * k / 400.0;
        worst = std::max(worst, std::abs(interpolate_motion(ts, S, Sd, time)[0] - std::sin(time)));
    }
    CHECK(worst <= std::pow(h, 4) / 384.0);
    CHECK(worst > 0.0);

    CHECK_THROWS_AS(
        interpolate_motion(Eigen::VectorXd(), Eigen::MatrixXd(), Eigen::MatrixXd(), 0.0),
        std::invalid_argument);
    CHECK_THROWS_AS(interpolate_motion(t, Q, Qd.leftCols(4), 0.5), std::invalid_argument);
}
