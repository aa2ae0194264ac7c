// SPDX-License-Identifier: MIT
#include "dynamics/pseudo_inertia.hpp"

#include <catch2/catch.hpp>

#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;
using robomech::kInertiaRoundTripTol;

TEST_CASE("Pseudo-inertia of a point mass is m (p, 1)(p, 1)ᵀ", "[pseudo_inertia]") {
    LinkInertia point;
    point.mass = 2.0;
    point.com_in_link = Eigen::Vector3d(0.1, -0.2, 0.3);
    Eigen::Vector4d p;
    p << point.com_in_link, 1.0;
    CHECK((to_pseudo_inertia(point).to_matrix() - 2.0 * p * p.transpose()).cwiseAbs().maxCoeff() <
          1e-16);
}

TEST_CASE("Pseudo-inertia of a box centred at the origin, worked by hand", "[pseudo_inertia]") {
    // Solid box of sides (x, y, z): ∫x² dm = m x²/12, and Ixx = m (y² + z²)/12.
    const double m = 3.0, x = 0.4, y = 0.2, z = 0.6;
    LinkInertia box;
    box.mass = m;
    box.inertia_about_com.diagonal() << m * (y * y + z * z) / 12, m * (x * x + z * z) / 12,
        m * (x * x + y * y) / 12;
    const Eigen::Matrix4d J = to_pseudo_inertia(box).to_matrix();
    CHECK(J(0, 0) == Approx(m * x * x / 12).epsilon(1e-15));
    CHECK(J(1, 1) == Approx(m * y * y / 12).epsilon(1e-15));
    CHECK(J(2, 2) == Approx(m * z * z / 12).epsilon(1e-15));
    CHECK(J(3, 3) == m);
    CHECK(J.topRightCorner<3, 1>().norm() == 0.0);
}

TEST_CASE("The course's relations hold: Ixx = Jyy + Jzz, Ixy = -Jxy (about the origin)",
          "[pseudo_inertia]") {
    test::RandomStates random(61);
    for (int k = 0; k < 200; ++k) {
        LinkInertia link;
        link.mass = random.uniform(0.1, 30);
        link.com_in_link = random.uniform_vector(3, -1, 1);
        link.inertia_about_com = random.inertia_about_com(link.mass);
        const Eigen::Matrix4d J = to_pseudo_inertia(link).to_matrix();
        const Eigen::Vector3d& c = link.com_in_link;
        // The tensor about the frame origin, by the parallel-axis theorem.
        const Eigen::Matrix3d I_origin =
            link.inertia_about_com +
            link.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
        const double scale = I_origin.cwiseAbs().maxCoeff();
        CAPTURE(k);
        CHECK(std::abs(I_origin(0, 0) - (J(1, 1) + J(2, 2))) < 1e-14 * scale);
        CHECK(std::abs(I_origin(1, 1) - (J(0, 0) + J(2, 2))) < 1e-14 * scale);
        CHECK(std::abs(I_origin(2, 2) - (J(0, 0) + J(1, 1))) < 1e-14 * scale);
        CHECK(std::abs(I_origin(0, 1) + J(0, 1)) < 1e-14 * scale);
        CHECK(std::abs(I_origin(0, 2) + J(0, 2)) < 1e-14 * scale);
        CHECK(std::abs(I_origin(1, 2) + J(1, 2)) < 1e-14 * scale);
        CHECK((J - J.transpose()).cwiseAbs().maxCoeff() == 0.0);
    }
}

TEST_CASE("Mass properties <-> pseudo-inertia round-trip", "[pseudo_inertia]") {
    test::RandomStates random(62);
    for (int k = 0; k < 1000; ++k) {
        LinkInertia link;
        link.mass = random.uniform(0.1, 30);
        link.com_in_link = random.uniform_vector(3, -1, 1);
        link.inertia_about_com = random.inertia_about_com(link.mass);
        const LinkInertia back = from_pseudo_inertia(to_pseudo_inertia(link));
        const double scale = std::max(link.inertia_about_com.cwiseAbs().maxCoeff(),
                                      link.mass * link.com_in_link.squaredNorm());
        CAPTURE(k, link.mass, link.com_in_link);
        CHECK(std::abs(back.mass - link.mass) == 0.0);
        CHECK((back.com_in_link - link.com_in_link).cwiseAbs().maxCoeff() < kInertiaRoundTripTol);
        CHECK((back.inertia_about_com - link.inertia_about_com).cwiseAbs().maxCoeff() <
              10 * kInertiaRoundTripTol * scale);
    }
}

TEST_CASE("A pseudo-inertia without mass is refused", "[pseudo_inertia]") {
    CHECK_THROWS_AS(from_pseudo_inertia(PseudoInertiaMatrix()), std::invalid_argument);
}

TEST_CASE("A link's J with the payload is the sum of the two bodies' pseudo-inertias",
          "[pseudo_inertia]") {
    // make_link_pseudo_inertia adds J(payload) to the last link's J; make_link_inertia combines
    // centres of mass and shifts both tensors to the common one. The same body, two ways.
    test::RandomStates random(63);
    for (int k = 0; k < 200; ++k) {
        Robot robot = random.chain(1 + k % 6);
        const int n = robot.dof();
        robot.payload.full_load.mass = random.uniform(0.1, 20);
        robot.payload.full_load.com_in_link = random.uniform_vector(3, -0.5, 0.5);
        robot.payload.full_load.inertia_about_com =
            random.inertia_about_com(robot.payload.full_load.mass);
        robot.payload.ratio = k % 4 == 0 ? 0.0 : random.uniform(0, 1);
        for (int i = 1; i <= n; ++i) {
            const Eigen::Matrix4d J = make_link_pseudo_inertia(robot, i).to_matrix();
            const Eigen::Matrix4d combined =
                to_pseudo_inertia(make_link_inertia(robot, i)).to_matrix();
            CAPTURE(k, i, n, robot.payload.ratio);
            CHECK((J - combined).cwiseAbs().maxCoeff() <
                  kInertiaRoundTripTol * std::max(1.0, combined.cwiseAbs().maxCoeff()));
            CHECK((J - J.transpose()).cwiseAbs().maxCoeff() == 0.0);
        }
        CHECK_THROWS_AS(make_link_pseudo_inertia(robot, 0), std::out_of_range);
        CHECK_THROWS_AS(make_link_pseudo_inertia(robot, n + 1), std::out_of_range);
    }
}
