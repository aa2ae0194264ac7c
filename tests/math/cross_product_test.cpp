// SPDX-License-Identifier: MIT
// The one [u]× and the one axial vector: [u]× x = u × x for random vectors, axial([u]×) = u
// exactly, and the axial vector ignores a symmetric part (what round-off leaves in a product).
#include "math/cross_product.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "math/tolerances.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("[u]x x is u x x, and axial([u]x) is u", "[math][cross_product]") {
    test::RandomStates random(71);
    for (int k = 0; k < 1000; ++k) {
        const Eigen::Vector3d u = random.uniform_vector(3, -5, 5);
        const Eigen::Vector3d x = random.uniform_vector(3, -5, 5);
        CAPTURE(k, u.transpose(), x.transpose());
        const Eigen::Matrix3d U = make_cross_product_matrix(u);
        CHECK((U * x - u.cross(x)).cwiseAbs().maxCoeff() <= robomech::kKinematicsTol);
        CHECK((U + U.transpose()).cwiseAbs().maxCoeff() == 0.0);
        CHECK(make_axial_vector(U) == u);
        const Eigen::Matrix3d S = x * x.transpose();  // symmetric
        CHECK((make_axial_vector(U + S) - u).cwiseAbs().maxCoeff() <= robomech::kKinematicsTol);
    }
}
