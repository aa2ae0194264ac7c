// SPDX-License-Identifier: MIT
// An animation of the robot: one Scene per frame time (animation_timing.hpp), all drawn through
// one camera fitted once to every frame and one floor under all of them (so the view stays still
// while the robot moves), written as numbered PNGs in a frames folder and joined into an MP4 and
// a GIF with ffmpeg where it is installed (video_encoder.hpp). The caller chooses what each frame
// shows and is told of each frame rendered (for a progress bar). Eigen only: lessons built with
// -DNDEBUG include it. Usage in docs/rendering.md; tested in tests/render/animation_test.cpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/robot_renderer.hpp"
#include "render/scene.hpp"
#include "render/video_encoder.hpp"

namespace robomech {

// 640 x 480 with 2 x 2 supersampling: tens of milliseconds a frame here, so a few seconds of
// motion at 25 fps renders in a few seconds and the videos stay small.
RenderOptions make_default_frame_options();

struct AnimationOptions {
    double fps = 25.0;  // frames per second the video plays at (and the frames are taken at)
    RenderOptions render = make_default_frame_options();  // size, anti-aliasing, camera
    std::string ffmpeg = "ffmpeg";         // program name or path; empty: keep the frames, no video
    std::string video_stem = "animation";  // OUTPUT/animation.mp4 and OUTPUT/animation.gif
    bool gif = true;
    // Called after each frame is written with (frames written, frames in all): a progress bar.
    std::function<void(int, int)> on_frame;
};

struct AnimationResult {
    std::vector<double> times;  // s, one per frame
    std::string frames_folder;  // OUTPUT/frames
    std::vector<std::string> frame_files;
    double render_seconds = 0.0;  // wall time for drawing and writing the frames (not ffmpeg)
    double render_fps = 0.0;      // frames drawn and written per second of that
    VideoFiles videos;
    CameraView camera;  // the one camera every frame was seen through
};

// The most pixels an animation may draw, width x height x frames (before supersampling):
// 2.5e8 is 640x480 at 25 fps for 32 s, or 1920x1080 at 25 fps for 4.8 s. Rendering runs at tens
// of megapixels a second here, so an animation within it takes well under a minute and its
// frames a few hundred megabytes at most; the limits on --fps and --frame-size alone allow
// 3840x3840 at 120 fps, over 1.7e9 pixels a second of motion.
constexpr double kMaxAnimationPixels = 2.5e8;

// InputError naming --frame-size, --fps and the motion's duration when an animation of
// `seconds` at `fps` frames per second of width x height pixels would pass kMaxAnimationPixels.
void check_animation_budget(int width, int height, double fps, double seconds);

// Draws scene_at(t) for each time into OUTPUT/frames/frame_00000.png, ... (frames of an earlier
// run there are removed first, so ffmpeg never picks up a stale one), then joins them into
// OUTPUT/<video_stem>.mp4 and .gif at options.fps. Throws InputError for options outside their
// ranges, an empty list of times, or a folder that cannot be written.
AnimationResult write_animation(const RobotRenderer& renderer, const std::vector<double>& times,
                                const std::function<Scene(double)>& scene_at,
                                const std::string& output_folder, const AnimationOptions& options);

}  // namespace robomech
