// SPDX-License-Identifier: MIT
// Pictures of the robot: the robot's Simbody twin carries its visual meshes as
// decorations, a Scene adds frames, arrows, paths, labels and a floor as decorations too, and an
// off-screen OpenGL renderer (OSMesa, software, no display) draws them for the twin's state at
// each configuration — one scene description (Simbody's), one renderer. Eigen only: lessons
// built with -DNDEBUG include this header. Usage in docs/rendering.md:
//   const RobotRenderer renderer(robot);
//   Scene scene;
//   scene.add_robot(q).show_all_frames();
//   renderer.render(scene).write_png(cli.output_folder() + "/robot_dh_frames.png");
// Tested in tests/render/robot_renderer_test.cpp.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace robomech {

struct RenderOptions {
    int width = 1280;       // pixels of the picture, 1..8192
    int height = 960;       // pixels, 1..8192
    int supersampling = 3;  // each pixel the mean of s x s samples, 1..8 (1 = no anti-aliasing)
    Camera camera;          // view point (course ViewP = [140 25]); distance fitted when <= 0
    // The course's `wrist` factor: the meshes of links first_wrist_link..n are drawn this many
    // times larger about their own frame origins (the kinematics is unchanged). > 0.
    double wrist_magnification = 1.0;
    int first_wrist_link = 4;  // the course robot's spherical wrist is links 4-6
    Eigen::Vector3d background = Eigen::Vector3d::Ones();  // RGB in [0, 1]
};

// A rendered picture and the camera it was seen through: camera.project_to_pixel(p_in_0) is
// where a point of frame 0 lands in `image`, and camera.camera (target and distance filled in)
// renders later frames of an animation from the same place.
struct RenderedImage {
    Image image;
    CameraView camera;
    // With a detail: its camera, and the inset's top-left pixel in `image` (the inset covers
    // detail_camera.width x detail_camera.height pixels from there).
    std::optional<CameraView> detail_camera;
    Eigen::Vector2i detail_corner_px = Eigen::Vector2i::Zero();

    // Writes the PNG atomically; throws InputError naming the path on failure.
    void write_png(const std::string& path) const;
};

class RobotRenderer {
public:
    // Builds the robot's Simbody twin with its visual meshes (assimp: any format it reads) fixed
    // on the bodies; links without meshes are drawn as sticks along their DH frames. Throws
    // InputError naming a mesh file that is missing, empty or unreadable, and std::runtime_error
    // when no off-screen OpenGL context can be made.
    explicit RobotRenderer(const Robot& robot);
    ~RobotRenderer();
    RobotRenderer(RobotRenderer&&) noexcept;
    RobotRenderer& operator=(RobotRenderer&&) noexcept;

    // Draws the scene. Throws InputError for options outside their ranges and
    // std::invalid_argument for a robot whose q has the wrong size or a frame outside 0..n.
    // Not thread-safe: one renderer per thread.
    RenderedImage render(const Scene& scene, const RenderOptions& options = {}) const;

    // One picture per scene, all through one camera fitted to all of them (unless the options fix
    // it), laid out `columns` to a row with a grey gap: solutions side by side, each with its
    // own title.
    Image render_tiled(const std::vector<Scene>& scenes, int columns,
                       const RenderOptions& options = {}) const;

    // One camera for all these scenes: options.camera itself when its distance is set, else
    // fitted to every scene's bounds with the tallest title's band kept free at the top. What
    // render_tiled and animations use, so the view stays still from picture to picture.
    Camera fit_camera(const std::vector<Scene>& scenes, const RenderOptions& options = {}) const;

    // The bounding box (frame 0, m) the camera is fitted to: robots, frames, arrows, paths and
    // labels, without the floor. For an animation: the union over its frames, then a Camera
    // fitted once (make_camera_view) keeps the view still.
    Bounds compute_scene_bounds(const Scene& scene, const RenderOptions& options = {}) const;

    const Robot& robot() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The camera fitted to `bounds` (the union of the scenes' bounds, frame 0, m; a 2 m cube on the
// floor when empty), with the tallest of the scenes' titles kept free at the top; options.camera
// itself when its distance is set.
Camera fit_camera_to_scenes(const Bounds& bounds, const std::vector<Scene>& scenes,
                            const RenderOptions& options);

}  // namespace robomech
