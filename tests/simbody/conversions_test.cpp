// SPDX-License-Identifier: MIT
// The bridge's Eigen <-> SimTK conversions, each on its own.
#include "simbody/conversions.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <stdexcept>

#include "math/tolerances.hpp"
#include "simbody/dh_by_hand.hpp"
#include "support/random_states.hpp"

using namespace robomech;
using namespace robomech::bridge;
using robomech::kInertiaRoundTripTol;
using robomech::kKinematicsTol;
using robomech::test::RandomStates;

namespace {

Eigen::Matrix4d random_pose(RandomStates& random) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.topLeftCorner<3, 3>() = random.rotation();
    M.topRightCorner<3, 1>() = random.uniform_vector(3, -2.0, 2.0);
    return M;
}

}  // namespace

TEST_CASE("Vec3 and Mat33 convert entry by entry", "[simbody][conversions]") {
    const Eigen::Vector3d v(1.5, -2.25, 3.125);
    const SimTK::Vec3 sv = to_simtk(v);
    CHECK(sv[0] == 1.5);
    CHECK(sv[1] == -2.25);
    CHECK(sv[2] == 3.125);
    CHECK(from_simtk(sv) == v);

    Eigen::Matrix3d m;
    m << 1, 2, 3, 4, 5, 6, 7, 8, 9;
    const SimTK::Mat33 sm = to_simtk(m);
    CHECK(sm(0, 1) == 2.0);  // row, column as in Eigen
    CHECK(sm(2, 0) == 7.0);
    CHECK(from_simtk(sm) == m);
}

TEST_CASE("Matrix4d <-> Transform round trips exactly and means the same",
          "[simbody][conversions]") {
    const std::uint64_t seed = 11;
    RandomStates random(seed);
    for (int k = 0; k < 50; ++k) {
        const Eigen::Matrix4d M_a = random_pose(random), M_b = random_pose(random);
        const Eigen::Vector3d p = random.uniform_vector(3, -1.0, 1.0);
        CAPTURE(seed, k);
        const SimTK::Transform X_a = to_simtk_transform(M_a), X_b = to_simtk_transform(M_b);
        CHECK(from_simtk(X_a) == M_a);  // bit for bit: the rotation is not re-orthogonalised
        // A point maps the same way, and composition is the same product.
        const Eigen::Vector4d p_h(p.x(), p.y(), p.z(), 1.0);
        CHECK((from_simtk(X_a * to_simtk(p)) - (M_a * p_h).head<3>()).cwiseAbs().maxCoeff() <
              kKinematicsTol);
        CHECK((from_simtk(X_a * X_b) - M_a * M_b).cwiseAbs().maxCoeff() < kKinematicsTol);
        CHECK((from_simtk(~X_a) - M_a.inverse()).cwiseAbs().maxCoeff() < kKinematicsTol);
    }
    // And from Simbody's side: a Transform built by Simbody comes back as the same matrix.
    const SimTK::Transform X(SimTK::Rotation(0.7, SimTK::UnitVec3(1, 2, 3)), SimTK::Vec3(1, -2, 3));
    const SimTK::Transform back = to_simtk_transform(from_simtk(X));
    CHECK(SimTK::Mat33(back.R()) == SimTK::Mat33(X.R()));
    CHECK(back.p() == X.p());
    const Eigen::Matrix4d expected =
        robomech::test::translation_by(Eigen::Vector3d(1, -2, 3)) *
        robomech::test::rotation_about(Eigen::Vector3d(1, 2, 3).normalized(), 0.7);
    CHECK((from_simtk(X) - expected).cwiseAbs().maxCoeff() < kKinematicsTol);
}

TEST_CASE("A matrix that is not rigid is refused", "[simbody][conversions]") {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M(0, 0) = 2.0;
    CHECK_THROWS_AS(to_simtk_transform(M), std::invalid_argument);
    M = Eigen::Matrix4d::Identity();
    M(0, 0) = -1.0;  // a reflection
    CHECK_THROWS_AS(to_simtk_transform(M), std::invalid_argument);
    M = Eigen::Matrix4d::Identity();
    M(3, 0) = 0.5;
    CHECK_THROWS_AS(to_simtk_transform(M), std::invalid_argument);
}

TEST_CASE("MassProperties by hand: point masses and the tensor's sign", "[simbody][conversions]") {
    // A 2 kg point at (1, 0, 0): about the origin Ixx = 0, Iyy = Izz = 2.
    LinkInertia point;
    point.mass = 2.0;
    point.com_in_link = Eigen::Vector3d(1, 0, 0);
    SimTK::MassProperties mp = to_simtk_mass_properties(point);
    CHECK(mp.getMass() == 2.0);
    CHECK(from_simtk(mp.getMassCenter()) == point.com_in_link);
    Eigen::Matrix3d expected = Eigen::Vector3d(0, 2, 2).asDiagonal();
    CHECK((from_simtk(mp.calcInertia().toMat33()) - expected).cwiseAbs().maxCoeff() <
          kInertiaRoundTripTol);
    // A 1 kg point at (1, 1, 0): the tensor entry Ixy = -∫xy dm = -1, as Simbody stores it.
    point.mass = 1.0;
    point.com_in_link = Eigen::Vector3d(1, 1, 0);
    mp = to_simtk_mass_properties(point);
    expected << 1, -1, 0, -1, 1, 0, 0, 0, 2;
    CHECK((from_simtk(mp.calcInertia().toMat33()) - expected).cwiseAbs().maxCoeff() <
          kInertiaRoundTripTol);
}

TEST_CASE("MassProperties from random LinkInertia: parallel-axis shift", "[simbody][conversions]") {
    const std::uint64_t seed = 12;
    RandomStates random(seed);
    for (int k = 0; k < 100; ++k) {
        LinkInertia link;
        link.mass = random.uniform(0.1, 30.0);
        link.com_in_link = random.uniform_vector(3, -0.5, 0.5);
        link.inertia_about_com = random.inertia_about_com(link.mass);
        CAPTURE(seed, k);
        const SimTK::MassProperties mp = to_simtk_mass_properties(link);
        CHECK(mp.getMass() == link.mass);
        CHECK(from_simtk(mp.getMassCenter()) == link.com_in_link);
        // I_O = I_C + m (|c|² 1 - c cᵀ), written out by hand.
        const Eigen::Vector3d& c = link.com_in_link;
        const Eigen::Matrix3d I_O =
            link.inertia_about_com +
            link.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
        const Eigen::Matrix3d simbody = from_simtk(mp.calcInertia().toMat33());
        CHECK((simbody - I_O).cwiseAbs().maxCoeff() <
              kInertiaRoundTripTol * I_O.cwiseAbs().maxCoeff());
        // Simbody's own shift back to the centre of mass recovers the central inertia.
        const Eigen::Matrix3d central = from_simtk(mp.calcCentralInertia().toMat33());
        CHECK((central - link.inertia_about_com).cwiseAbs().maxCoeff() <
              kInertiaRoundTripTol * I_O.cwiseAbs().maxCoeff());
    }
}

TEST_CASE("MassProperties refuses masses Simbody cannot hold", "[simbody][conversions]") {
    LinkInertia link;
    link.mass = -1.0;
    CHECK_THROWS_AS(to_simtk_mass_properties(link), std::invalid_argument);
    link.mass = 0.0;
    link.inertia_about_com = Eigen::Matrix3d::Identity();
    CHECK_THROWS_AS(to_simtk_mass_properties(link), std::invalid_argument);
    link.inertia_about_com.setZero();
    CHECK(to_simtk_mass_properties(link).getMass() == 0.0);  // a massless link is fine
}
