// SPDX-License-Identifier: MIT
// The camera of a picture, placed as the course places it: MATLAB's view(az, el), ViewP = [140 25]
// in the worked example. The eye looks at a target from the direction
//   d = (sin az cos el, -cos az cos el, sin el)   (frame 0; az = 0, el = 0 looks from -y0),
// with z0 up on the screen, through a perspective lens of a given vertical field of view. Left
// unset, the target and the distance are fitted so that a bounding box fills the image less a
// margin. The resulting matrices are the ones the renderer hands to OpenGL, so a point projected
// here lands where it is drawn. Tested in tests/render/camera_test.cpp.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace robomech {

// An axis-aligned box in frame 0 (m); empty until a point is added.
struct Bounds {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

    bool empty() const { return !(lo.array() <= hi.array()).all(); }
    void add(const Eigen::Vector3d& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    void add(const Bounds& other) {
        if (other.empty()) return;
        add(other.lo);
        add(other.hi);
    }
    Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
};

struct Camera {
    double azimuth_deg = 140.0;       // MATLAB view: about z0, 0 = looking from -y0
    double elevation_deg = 25.0;      // above the x0-y0 plane
    double field_of_view_deg = 30.0;  // vertical, (0, 120)
    double margin = 0.05;             // fraction of each image half-size kept free when fitting
    // Fraction of the image height at the top kept free when fitting, [0, 0.5): a picture's title
    // lines are written there, so the fitted scene goes below them (the margin applies to the
    // rest).
    double top_reserved = 0.0;
    // distance <= 0: the target and the distance are fitted to the scene's bounding box.
    Eigen::Vector3d target_in_0 = Eigen::Vector3d::Zero();  // m
    double distance = 0.0;                                  // m, eye to target
};

// A camera resolved for one image: OpenGL's view and projection matrices and the image size.
struct CameraView {
    Camera camera;                                             // with target and distance filled in
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // frame 0 -> eye (looking along -z)
    Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // eye -> clip
    int width = 0, height = 0;                                 // pixels
    double near_plane = 0.1, far_plane = 100.0;                // m, along the line of sight

    // The 3 x 4 pixel matrix P: [u w, v w, w]ᵀ = P [p_in_0; 1]; (u, v) in pixels from the image's
    // top-left corner, v downward, the first pixel's centre at (0.5, 0.5).
    Eigen::Matrix<double, 3, 4> make_pixel_matrix() const;
    // (u, v) of a point in frame 0 (m); infinite when the point is behind the eye.
    Eigen::Vector2d project_to_pixel(const Eigen::Vector3d& p_in_0) const;
    // Distance of the point along the line of sight (m), negative behind the eye.
    double compute_depth(const Eigen::Vector3d& p_in_0) const;
    // The eye position in frame 0 (m).
    Eigen::Vector3d compute_eye_in_0() const;
    // Moves the clipping planes (m along the line of sight, 0 < near < far) and rebuilds the
    // projection; std::invalid_argument otherwise.
    void set_clipping_planes(double near, double far);
};

// d above: the unit vector from the target towards the eye, in frame 0.
Eigen::Vector3d make_view_direction(double azimuth_deg, double elevation_deg);

// Resolves the camera for a width x height image. A camera with distance <= 0 is fitted to
// `scene` (which must then not be empty); the clipping planes always enclose `scene` and
// `extra` (things that are drawn but need not fit, such as the floor grid). Throws
// std::invalid_argument for a field of view outside (0, 120)°, a margin outside [0, 0.9), a
// top_reserved outside [0, 0.5) or one that leaves no room under it, or a non-positive size.
CameraView make_camera_view(const Camera& camera, const Bounds& scene, const Bounds& extra,
                            int width, int height);

}  // namespace robomech
