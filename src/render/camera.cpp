// SPDX-License-Identifier: MIT
#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "math/units.hpp"

namespace robomech {

namespace {

// Rows: the eye's x (right), y (up) and z (towards the viewer) axes in frame 0.
Eigen::Matrix3d make_eye_rotation(double azimuth_deg, double elevation_deg) {
    const Eigen::Vector3d z_eye = make_view_direction(azimuth_deg, elevation_deg);
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    // Looking straight down or up: the screen's up is the azimuth's forward direction.
    if (std::abs(z_eye.z()) > 1.0 - 1e-9) {
        const double az = azimuth_deg * kRadiansPerDegree;
        up = Eigen::Vector3d(-std::sin(az), std::cos(az), 0.0) * (z_eye.z() > 0 ? 1.0 : -1.0);
    }
    const Eigen::Vector3d x_eye = up.cross(z_eye).normalized();
    const Eigen::Vector3d y_eye = z_eye.cross(x_eye);
    Eigen::Matrix3d R;
    R.row(0) = x_eye.transpose();
    R.row(1) = y_eye.transpose();
    R.row(2) = z_eye.transpose();
    return R;
}

std::vector<Eigen::Vector3d> corners(const Bounds& b) {
    std::vector<Eigen::Vector3d> out;
    if (b.empty()) return out;
    for (int k = 0; k < 8; ++k)
        out.emplace_back(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(),
                         k & 4 ? b.hi.z() : b.lo.z());
    return out;
}

}  // namespace

Eigen::Vector3d make_view_direction(double azimuth_deg, double elevation_deg) {
    const double az = azimuth_deg * kRadiansPerDegree, el = elevation_deg * kRadiansPerDegree;
    return Eigen::Vector3d(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
}

namespace {

void check_camera_input(const Camera& camera, int width, int height) {
    if (!(camera.field_of_view_deg > 0.0 && camera.field_of_view_deg < 120.0))
        throw std::invalid_argument("camera field of view must be in (0, 120) degrees");
    if (!(camera.margin >= 0.0 && camera.margin < 0.9))
        throw std::invalid_argument("camera margin must be in [0, 0.9)");
    if (!(camera.top_reserved >= 0.0 && camera.top_reserved < 0.5))
        throw std::invalid_argument("camera top_reserved must be in [0, 0.5)");
    if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
}

// The fitted window in tan(angle) from the line of sight. Horizontally ±tan_h·fill. Vertically
// the image below the reserved band, [-tan_v, tan_v (1 - 2 top)], shrunk by the margin about
// its centre -top·tan_v: from v_lo (< 0) to v_hi, which must stay above the line of sight.
struct FitWindow {
    double tan_h = 0.0, fill = 1.0;
    double v_centre = 0.0, v_lo = 0.0, v_hi = 0.0;
};

FitWindow make_fit_window(const Camera& camera, int width, int height) {
    FitWindow window;
    const double tan_v = std::tan(0.5 * camera.field_of_view_deg * kRadiansPerDegree);
    window.tan_h = tan_v * width / height;
    window.fill = 1.0 - camera.margin;
    const double top = camera.top_reserved;
    window.v_centre = -top * tan_v;
    window.v_hi = window.v_centre + window.fill * (1.0 - top) * tan_v;
    window.v_lo = window.v_centre - window.fill * (1.0 - top) * tan_v;
    if (!(window.v_hi > 0.0))
        throw std::invalid_argument("camera top_reserved leaves no room for the scene");
    return window;
}

// The smallest eye distance from `target` that keeps every corner of `box` inside the window.
double fit_eye_distance(const Eigen::Matrix3d& R, const FitWindow& window,
                        const std::vector<Eigen::Vector3d>& box, const Eigen::Vector3d& target) {
    double distance = 1e-6;
    for (const Eigen::Vector3d& p : box) {
        const Eigen::Vector3d e = R * (p - target);  // eye axes, origin at the target
        distance = std::max(distance, e.z() + std::abs(e.x()) / (window.tan_h * window.fill));
        distance = std::max(distance, e.z() + e.y() / (e.y() >= 0.0 ? window.v_hi : window.v_lo));
    }
    return distance;
}

// The sideways move of the target that centres the image of `box` in the window.
Eigen::Vector3d compute_centring_shift(const Eigen::Matrix3d& R, const FitWindow& window,
                                       const std::vector<Eigen::Vector3d>& box,
                                       const Eigen::Vector3d& target, double distance) {
    double sx_lo = 1e300, sx_hi = -1e300, sy_lo = 1e300, sy_hi = -1e300;
    for (const Eigen::Vector3d& p : box) {
        const Eigen::Vector3d e = R * (p - target);
        const double depth = distance - e.z();
        sx_lo = std::min(sx_lo, e.x() / depth);
        sx_hi = std::max(sx_hi, e.x() / depth);
        sy_lo = std::min(sy_lo, e.y() / depth);
        sy_hi = std::max(sy_hi, e.y() / depth);
    }
    return distance * (0.5 * (sx_lo + sx_hi) * R.row(0).transpose() +
                       (0.5 * (sy_lo + sy_hi) - window.v_centre) * R.row(1).transpose());
}

// Fills in camera.target_in_0 and camera.distance so that `scene` fills the window: move the
// eye back until every corner is inside the window, then centre the corners' image in it by
// shifting the target sideways, and repeat.
void fit_camera_to_scene(const Eigen::Matrix3d& R, const FitWindow& window, const Bounds& scene,
                         Camera& camera) {
    if (scene.empty()) throw std::invalid_argument("cannot fit a camera to an empty scene");
    Eigen::Vector3d target = scene.centre();
    const std::vector<Eigen::Vector3d> box = corners(scene);
    double distance = fit_eye_distance(R, window, box, target);
    // Perspective makes each shift change the depths, so repeat until the shift is a
    // negligible fraction of the distance (it shrinks geometrically; 50 rounds bound it).
    for (int round = 0; round < 50; ++round) {
        const Eigen::Vector3d shift = compute_centring_shift(R, window, box, target, distance);
        target += shift;
        distance = fit_eye_distance(R, window, box, target);  // always fits the current target
        if (shift.norm() < 1e-9 * distance) break;
    }
    camera.target_in_0 = target;
    camera.distance = distance;
}

// Clipping planes around everything drawn, with room to spare.
void fit_clipping_planes(const Eigen::Matrix3d& R, const Eigen::Vector3d& eye, const Bounds& all,
                         CameraView& view) {
    double nearest = view.camera.distance, farthest = view.camera.distance;
    for (const Eigen::Vector3d& p : corners(all)) {
        const double depth = -(R * (p - eye)).z();
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    const double far_plane = std::max(farthest * 1.1, 1e-3);
    view.set_clipping_planes(std::clamp(0.9 * nearest, 1e-3 * far_plane, far_plane * 0.5),
                             far_plane);
}

}  // namespace

CameraView make_camera_view(const Camera& camera, const Bounds& scene, const Bounds& extra,
                            int width, int height) {
    check_camera_input(camera, width, height);
    const Eigen::Matrix3d R = make_eye_rotation(camera.azimuth_deg, camera.elevation_deg);
    const FitWindow window = make_fit_window(camera, width, height);

    CameraView view;
    view.camera = camera;
    view.width = width;
    view.height = height;
    if (camera.distance <= 0.0) fit_camera_to_scene(R, window, scene, view.camera);

    const Eigen::Vector3d eye =
        view.camera.target_in_0 + view.camera.distance * R.row(2).transpose();
    view.view.setIdentity();
    view.view.topLeftCorner<3, 3>() = R;
    view.view.topRightCorner<3, 1>() = -R * eye;

    Bounds all = scene;
    all.add(extra);
    fit_clipping_planes(R, eye, all, view);
    return view;
}

void CameraView::set_clipping_planes(double near, double far) {
    if (!(near > 0.0 && far > near))
        throw std::invalid_argument("clipping planes need 0 < near < far");
    near_plane = near;
    far_plane = far;
    const double tan_v = std::tan(0.5 * camera.field_of_view_deg * kRadiansPerDegree);
    const double tan_h = tan_v * width / height;
    projection.setZero();
    projection(0, 0) = 1.0 / tan_h;
    projection(1, 1) = 1.0 / tan_v;
    projection(2, 2) = (far + near) / (near - far);
    projection(2, 3) = 2.0 * far * near / (near - far);
    projection(3, 2) = -1.0;
}

Eigen::Matrix<double, 3, 4> CameraView::make_pixel_matrix() const {
    // Clip (x, y, w) to (u w, v w, w): u = (x/w + 1) W/2, v = (1 - y/w) H/2.
    Eigen::Matrix<double, 3, 4> S = Eigen::Matrix<double, 3, 4>::Zero();
    S(0, 0) = 0.5 * width;
    S(0, 3) = 0.5 * width;
    S(1, 1) = -0.5 * height;
    S(1, 3) = 0.5 * height;
    S(2, 3) = 1.0;
    return S * projection * view;
}

Eigen::Vector2d CameraView::project_to_pixel(const Eigen::Vector3d& p_in_0) const {
    const Eigen::Vector3d uvw = make_pixel_matrix() * p_in_0.homogeneous();
    if (uvw.z() <= 0.0) return Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    return uvw.head<2>() / uvw.z();
}

double CameraView::compute_depth(const Eigen::Vector3d& p_in_0) const {
    return -(view * p_in_0.homogeneous()).z();
}

Eigen::Vector3d CameraView::compute_eye_in_0() const {
    return -view.topLeftCorner<3, 3>().transpose() * view.topRightCorner<3, 1>();
}

}  // namespace robomech
