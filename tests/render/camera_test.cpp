// SPDX-License-Identifier: MIT
// The camera: MATLAB's view(az, el) directions, the target at the image centre, a fitted camera
// that keeps every corner of the box inside the image, and the pixel matrix against the GL
// matrices it is built from.
#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"

using namespace robomech;

namespace {

Bounds make_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    Bounds b;
    b.add(lo);
    b.add(hi);
    return b;
}

std::vector<Eigen::Vector3d> box_corners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    std::vector<Eigen::Vector3d> corners;
    for (int c = 0; c < 8; ++c)
        corners.emplace_back(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                             c & 4 ? hi.z() : lo.z());
    return corners;
}

// The pixel rectangle the points project to.
struct PixelExtent {
    double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
};
PixelExtent project_points(const CameraView& view, const std::vector<Eigen::Vector3d>& points) {
    PixelExtent e;
    for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector2d uv = view.project_to_pixel(p);
        e.u_lo = std::min(e.u_lo, uv.x());
        e.u_hi = std::max(e.u_hi, uv.x());
        e.v_lo = std::min(e.v_lo, uv.y());
        e.v_hi = std::max(e.v_hi, uv.y());
    }
    return e;
}

}  // namespace

TEST_CASE("view(az, el) directions as in MATLAB", "[camera]") {
    CHECK(make_view_direction(0, 0).isApprox(Eigen::Vector3d(0, -1, 0)));
    CHECK(make_view_direction(90, 0).isApprox(Eigen::Vector3d(1, 0, 0)));
    CHECK(make_view_direction(180, 0).isApprox(Eigen::Vector3d(0, 1, 0)));
    CHECK((make_view_direction(37, 90) - Eigen::Vector3d(0, 0, 1)).norm() < 1e-12);
    // The course's ViewP = [140 25]: in front of +x0 and +y0, above.
    const Eigen::Vector3d d = make_view_direction(140, 25);
    CHECK(d.x() > 0);
    CHECK(d.y() > 0);
    CHECK(d.z() == Approx(std::sin(25 * kPi / 180)).epsilon(kRoundingTol));
    CHECK(d.norm() == Approx(1.0).epsilon(kRoundingTol));
}

TEST_CASE("The target lands at the image centre, z0 points up on the screen", "[camera]") {
    Camera camera;
    camera.target_in_0 = Eigen::Vector3d(0.3, -0.2, 1.0);
    camera.distance = 4.0;
    const CameraView view = make_camera_view(camera, Bounds(), Bounds(), 640, 480);
    const Eigen::Vector2d centre = view.project_to_pixel(camera.target_in_0);
    CHECK(centre.x() == Approx(320.0).epsilon(kRoundingTol));
    CHECK(centre.y() == Approx(240.0).epsilon(kRoundingTol));
    // A point above the target is higher on the screen (smaller v).
    CHECK(view.project_to_pixel(camera.target_in_0 + Eigen::Vector3d(0, 0, 0.5)).y() < 240.0);
    CHECK(view.compute_depth(camera.target_in_0) == Approx(4.0).epsilon(kRoundingTol));
    CHECK((view.compute_eye_in_0() - camera.target_in_0).norm() ==
          Approx(4.0).epsilon(kRoundingTol));
    // view(0, 0) looks from -y0: +x0 is to the right.
    camera.azimuth_deg = 0;
    camera.elevation_deg = 0;
    const CameraView front = make_camera_view(camera, Bounds(), Bounds(), 640, 480);
    CHECK(front.project_to_pixel(camera.target_in_0 + Eigen::Vector3d(0.2, 0, 0)).x() > 320.0);
}

TEST_CASE("A fitted camera keeps every corner of the box inside the margin", "[camera]") {
    test::RandomStates random(7);
    for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d lo = random.uniform_vector(3, -2, 0);
        const Eigen::Vector3d hi = lo + random.uniform_vector(3, 0.05, 3);
        Camera camera;
        camera.azimuth_deg = random.uniform(-180, 180);
        camera.elevation_deg = random.uniform(-60, 80);
        camera.margin = 0.1;
        const int width = k % 2 ? 400 : 300, height = 300;
        CAPTURE(lo, hi, camera.azimuth_deg, camera.elevation_deg, width);
        const Bounds box = make_box(lo, hi);
        const CameraView view = make_camera_view(camera, box, Bounds(), width, height);
        const std::vector<Eigen::Vector3d> corners = box_corners(lo, hi);
        const auto [u_lo, u_hi, v_lo, v_hi] = project_points(view, corners);
        for (const Eigen::Vector3d& p : corners) {
            CHECK(view.compute_depth(p) > view.near_plane);
            CHECK(view.compute_depth(p) < view.far_plane);
        }
        // Inside the margin, and touching it on one axis at least (a tight fit), centred.
        const double mx = 0.05 * width, my = 0.05 * height;  // half the margin of each half
        CHECK(u_lo >= mx - 1e-6);
        CHECK(u_hi <= width - mx + 1e-6);
        CHECK(v_lo >= my - 1e-6);
        CHECK(v_hi <= height - my + 1e-6);
        const bool tight =
            std::abs(u_hi - u_lo - 0.9 * width) < 1.0 || std::abs(v_hi - v_lo - 0.9 * height) < 1.0;
        CHECK(tight);
        CHECK(0.5 * (u_lo + u_hi) == Approx(0.5 * width).margin(1.0));
        CHECK(0.5 * (v_lo + v_hi) == Approx(0.5 * height).margin(1.0));
    }
}

TEST_CASE("A band reserved at the top for a title stays free, the box fits below it", "[camera]") {
    test::RandomStates random(11);
    for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d lo = random.uniform_vector(3, -2, 0);
        const Eigen::Vector3d hi = lo + random.uniform_vector(3, 0.05, 3);
        Camera camera;
        camera.azimuth_deg = random.uniform(-180, 180);
        camera.elevation_deg = random.uniform(-60, 80);
        camera.margin = 0.1;
        camera.top_reserved = random.uniform(0.0, 0.3);
        const int width = k % 2 ? 400 : 300, height = 300;
        CAPTURE(lo, hi, camera.azimuth_deg, camera.elevation_deg, camera.top_reserved, width);
        const CameraView view = make_camera_view(camera, make_box(lo, hi), Bounds(), width, height);
        const auto [u_lo, u_hi, v_lo, v_hi] = project_points(view, box_corners(lo, hi));
        // The free image is rows top·H..H; the margin takes 5% of its height at each end.
        const double band = camera.top_reserved * height, free = height - band;
        const double mx = 0.05 * width, my = 0.05 * free;
        CHECK(u_lo >= mx - 1e-6);
        CHECK(u_hi <= width - mx + 1e-6);
        CHECK(v_lo >= band + my - 1e-6);
        CHECK(v_hi <= height - my + 1e-6);
        const bool tight =
            std::abs(u_hi - u_lo - 0.9 * width) < 1.0 || std::abs(v_hi - v_lo - 0.9 * free) < 1.0;
        CHECK(tight);
        CHECK(0.5 * (u_lo + u_hi) == Approx(0.5 * width).margin(1.0));
        CHECK(0.5 * (v_lo + v_hi) == Approx(band + 0.5 * free).margin(1.0));
    }
}

TEST_CASE("A reserved band outside 0 to 0.5, or one leaving no room, is refused", "[camera]") {
    const Bounds box = make_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
    Camera camera;
    for (const double top : {-0.1, 0.5, 0.7}) {
        camera.top_reserved = top;
        CHECK_THROWS_WITH(make_camera_view(camera, box, Bounds(), 100, 100),
                          Catch::Contains("top_reserved must be in [0, 0.5)"));
    }
    camera.margin = 0.85;  // fill 0.15: a band of 0.2 leaves nothing above the line of sight
    camera.top_reserved = 0.2;
    CHECK_THROWS_WITH(make_camera_view(camera, box, Bounds(), 100, 100),
                      Catch::Contains("leaves no room"));
}

TEST_CASE("The pixel matrix is the GL projection and view followed by the viewport", "[camera]") {
    Camera camera;
    camera.distance = 3.0;
    camera.target_in_0 = Eigen::Vector3d(0, 0, 1);
    const CameraView view = make_camera_view(camera, Bounds(), Bounds(), 200, 100);
    const Eigen::Vector3d p(0.4, -0.3, 1.2);
    const Eigen::Vector4d clip = view.projection * view.view * p.homogeneous();
    const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
    const Eigen::Vector2d uv = view.project_to_pixel(p);
    CHECK(uv.x() == Approx((ndc.x() + 1) * 100).epsilon(kRoundingTol));
    CHECK(uv.y() == Approx((1 - ndc.y()) * 50).epsilon(kRoundingTol));
    CHECK(std::isinf(view.project_to_pixel(view.compute_eye_in_0() +
                                           (view.compute_eye_in_0() - camera.target_in_0))
                         .x()));
    CHECK_THROWS_AS(make_camera_view(Camera(), Bounds(), Bounds(), 100, 100),
                    std::invalid_argument);  // nothing to fit to
    Camera wide = camera;
    wide.field_of_view_deg = 150;
    CHECK_THROWS_AS(make_camera_view(wide, Bounds(), Bounds(), 100, 100), std::invalid_argument);
}
