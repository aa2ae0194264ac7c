// SPDX-License-Identifier: MIT
// CountedReal (math/counted_real.hpp), the counting build's scalar: every binary +, -, *, / is
// counted once, whichever side the double is on; unary minus, comparisons and copies are not;
// sqrt and the transcendental functions are calls. Eigen's own loops count what they execute:
// a 3-vector dot product is 3 products and 2 sums.
#include "math/counted_real.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <type_traits>

#include "math/tolerances.hpp"

namespace {

using robomech::CountedReal;
using robomech::OperationCounts;
using CountedVector3 = Eigen::Matrix<CountedReal, 3, 1>;
using CountedMatrix3 = Eigen::Matrix<CountedReal, 3, 3>;

// The counters' change over `work`.
template <typename Work>
OperationCounts count_counted_real_work(Work work) {
    const OperationCounts before = robomech::counted_operations;
    work();
    return robomech::counted_operations - before;
}

CountedVector3 make_counted_vector(double x, double y, double z) { return {x, y, z}; }

}  // namespace

TEST_CASE("CountedReal converts from double implicitly and back only explicitly",
          "[math][counting]") {
    STATIC_REQUIRE(std::is_convertible_v<double, CountedReal>);
    STATIC_REQUIRE_FALSE(std::is_convertible_v<CountedReal, double>);
    const CountedReal x = 2.5;
    CHECK(static_cast<double>(x) == 2.5);
}

TEST_CASE("CountedReal counts each arithmetic operation once", "[math][counting]") {
    const CountedReal a = 3.0, b = 4.0;
    CountedReal r;
    const OperationCounts used = count_counted_real_work([&] {
        r = a * b + 2.0 * a - b / 2.0;  // 2 products, 2 sums, 1 division
        r += a;
        r *= b;
        r -= 1.0;
        r /= a;
    });
    CHECK(used.multiplications == 3);
    CHECK(used.additions == 4);
    CHECK(used.divisions == 2);
    CHECK(used.calls == 0);
    CHECK(static_cast<double>(r) ==
          Approx(((12.0 + 6.0 - 2.0 + 3.0) * 4.0 - 1.0) / 3.0).epsilon(robomech::kRoundingTol));
}

TEST_CASE("CountedReal does not count negation, comparisons or copies", "[math][counting]") {
    const CountedReal a = 3.0, b = -1.0;
    bool ordered = false;
    CountedReal c;
    const OperationCounts used = count_counted_real_work([&] {
        c = -a;
        ordered = b < a && a >= 3.0 && c != a && c == -3.0;
        const CountedReal copy = c;
        c = abs(copy);
    });
    CHECK(ordered);
    CHECK(static_cast<double>(c) == 3.0);
    CHECK(used.multiplications == 0);
    CHECK(used.additions == 0);
    CHECK(used.divisions == 0);
    CHECK(used.calls == 0);
}

TEST_CASE("CountedReal counts sqrt and the transcendental functions as calls", "[math][counting]") {
    const CountedReal x = 0.5;
    CountedReal r;
    const OperationCounts used = count_counted_real_work(
        [&] { r = sqrt(x) + cos(x) * sin(x) + atan2(x, CountedReal(1.0)); });
    CHECK(used.calls == 4);
    CHECK(used.multiplications == 1);
    CHECK(used.additions == 2);
    CHECK(static_cast<double>(r) ==
          Approx(std::sqrt(0.5) + std::cos(0.5) * std::sin(0.5) + std::atan2(0.5, 1.0))
              .epsilon(robomech::kRoundingTol));
}

TEST_CASE("CountedReal counts a 3-vector dot product as 3 products and 2 sums",
          "[math][counting]") {
    const CountedVector3 u = make_counted_vector(1.0, 2.0, 3.0);
    const CountedVector3 v = make_counted_vector(4.0, 5.0, 6.0);
    CountedReal dot;
    const OperationCounts used = count_counted_real_work([&] { dot = u.dot(v); });
    CHECK(used.multiplications == 3);
    CHECK(used.additions == 2);
    CHECK(used.divisions == 0);
    CHECK(static_cast<double>(dot) == 32.0);
}

TEST_CASE("CountedReal counts a 3x3 matrix times a 3-vector as 9 products and 6 sums",
          "[math][counting]") {
    CountedMatrix3 A;
    A << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0;
    const CountedVector3 x = make_counted_vector(1.0, 0.5, -1.0);
    CountedVector3 y;
    const OperationCounts used = count_counted_real_work([&] { y = A * x; });
    CHECK(used.multiplications == 9);
    CHECK(used.additions == 6);
    CHECK(static_cast<double>(y[0]) == -1.0);
    CHECK(static_cast<double>(y[2]) == 2.0);
    // A cross product: 6 products, 3 differences.
    const OperationCounts cross = count_counted_real_work([&] { y = x.cross(y); });
    CHECK(cross.multiplications == 6);
    CHECK(cross.additions == 3);
}
