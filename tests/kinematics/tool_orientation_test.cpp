// SPDX-License-Identifier: MIT
#include "kinematics/tool_orientation.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

// The independent route: R1(φ) R2(θ) R3(ψ) as Eigen's angle-axis rotations about the moving
// axes of the convention.
Eigen::Matrix3d rebuild_with_angle_axis(EulerConvention convention, const Eigen::Vector3d& a) {
    const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                          Z = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d first = convention == EulerConvention::XYZ ? X : Z;
    const Eigen::Vector3d second = convention == EulerConvention::ZXZ ? X : Y;
    const Eigen::Vector3d third = Z;
    return (Eigen::AngleAxisd(a[0], first) * Eigen::AngleAxisd(a[1], second) *
            Eigen::AngleAxisd(a[2], third))
        .toRotationMatrix();
}

double independent_round_trip_error(const ToolEulerAngles& tool, const Eigen::Matrix3d& R) {
    double largest = 0.0;
    for (const Eigen::Vector3d& set : {tool.angles.branch_1, tool.angles.branch_2})
        largest = std::max(
            largest, (rebuild_with_angle_axis(tool.convention, set) - R).cwiseAbs().maxCoeff());
    return largest;
}

}  // namespace

TEST_CASE("The tool's Euler angles rebuild R0t in every convention, both branches",
          "[kinematics][tool_orientation]") {
    test::RandomStates random(1211);
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Matrix3d R = random.rotation();
        CAPTURE(trial, R);
        const std::vector<ToolEulerAngles> tool_angles = compute_tool_euler_angles(R);
        REQUIRE(tool_angles.size() == kEulerConventions.size());
        for (std::size_t c = 0; c < tool_angles.size(); ++c) {
            const ToolEulerAngles& tool = tool_angles[c];
            CHECK(tool.convention == kEulerConventions[c]);
            CHECK(tool.round_trip_error <= kEulerRoundTripTol);
            CHECK(independent_round_trip_error(tool, R) <= kEulerRoundTripTol);
            // The two branches are different angle sets of one rotation.
            CHECK((tool.angles.branch_1 - tool.angles.branch_2).cwiseAbs().maxCoeff() > 1e-3);
        }
        CHECK(compute_largest_round_trip_error(tool_angles) <= kEulerRoundTripTol);
    }
}

TEST_CASE("The round-trip error measures how far a matrix is from what its angles rebuild",
          "[kinematics][tool_orientation]") {
    // A matrix that is not quite a rotation: no angle set rebuilds it, and the error reported
    // must be what the independent rebuild measures, not the rounding of a rotation.
    test::RandomStates random(1212);
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::Matrix3d R = random.rotation();
        Eigen::Matrix3d spoiled = R;
        spoiled(trial % 3, (trial / 3) % 3) += 1e-6;
        CAPTURE(trial, R);
        const std::vector<ToolEulerAngles> tool_angles = compute_tool_euler_angles(spoiled);
        double largest = 0.0;
        for (const ToolEulerAngles& tool : tool_angles) {
            const double independent = independent_round_trip_error(tool, spoiled);
            CHECK(independent > 1e-7);
            CHECK(tool.round_trip_error == Approx(independent).margin(kEulerRoundTripTol));
            largest = std::max(largest, independent);
        }
        CHECK(compute_largest_round_trip_error(tool_angles) ==
              Approx(largest).margin(kEulerRoundTripTol));
    }
    CHECK(compute_largest_round_trip_error({}) == 0.0);
}

TEST_CASE("At a convention's singularity the angles are flagged and still rebuild R0t",
          "[kinematics][tool_orientation]") {
    test::RandomStates random(1213);
    for (int trial = 0; trial < 20; ++trial) {
        const double phi = random.uniform(-kPi, kPi), psi = random.uniform(-kPi, kPi);
        // θ = 90° is XYZ's singularity; ZXZ and ZYZ are regular there.
        const Eigen::Matrix3d R =
            rebuild_with_angle_axis(EulerConvention::XYZ, {phi, kPi / 2, psi});
        CAPTURE(trial, phi, psi);
        const std::vector<ToolEulerAngles> tool_angles = compute_tool_euler_angles(R);
        CHECK(tool_angles[0].angles.singular);
        CHECK_FALSE(tool_angles[1].angles.singular);
        CHECK_FALSE(tool_angles[2].angles.singular);
        for (const ToolEulerAngles& tool : tool_angles) {
            CHECK(tool.round_trip_error <= kEulerRoundTripTol);
            CHECK(independent_round_trip_error(tool, R) <= kEulerRoundTripTol);
        }
    }
}
