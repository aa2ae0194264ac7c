// SPDX-License-Identifier: MIT
#include "render/animation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <regex>

#include "io/output_staging.hpp"
#include "math/input_error.hpp"

namespace robomech {

namespace {

// Removes FOLDER/frame_NNNNN.png left by an earlier run (and nothing else).
void remove_old_frames(const std::string& folder) {
    static const std::regex frame_name("frame_[0-9]{5}\\.png");
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
        if (std::regex_match(entry.path().filename().string(), frame_name))
            std::filesystem::remove(entry.path(), ec);
}

}  // namespace

void check_animation_budget(int width, int height, double fps, double seconds) {
    const double frames = std::floor(fps * seconds) + 1.0;
    const double pixels = static_cast<double>(width) * height * frames;
    if (pixels <= kMaxAnimationPixels) return;  // (NaN fails the check below, never passes)
    throw InputError(fmt::format(
        "--frame-size {}x{} at --fps {:g} over the motion's {:.3g} s is {:.0f} frames, {:.3g} "
        "pixels in all; an animation may draw at most {:.3g} pixels (640x480 at 25 fps for 32 "
        "s): lower --fps or --frame-size",
        width, height, fps, seconds, frames, pixels, kMaxAnimationPixels));
}

RenderOptions make_default_frame_options() {
    RenderOptions options;
    options.width = 640;
    options.height = 480;
    options.supersampling = 2;
    return options;
}

AnimationResult write_animation(const RobotRenderer& renderer, const std::vector<double>& times,
                                const std::function<Scene(double)>& scene_at,
                                const std::string& output_folder, const AnimationOptions& options) {
    if (times.empty()) throw InputError("animation: no frame times");
    if (static_cast<double>(options.render.width) * options.render.height * times.size() >
        kMaxAnimationPixels)
        check_animation_budget(options.render.width, options.render.height, options.fps,
                               (times.size() - 1) / options.fps);
    if (!(std::isfinite(options.fps) && options.fps > 0.0))
        throw InputError("animation option 'fps': expected a number > 0, got " +
                         std::to_string(options.fps));
    AnimationResult result;
    result.times = times;
    result.frames_folder = output_folder + "/frames";
    // The frames are drawn into the staged copy of the folder when the run's outputs are staged.
    const std::string frames_written_in = staged_path(result.frames_folder);
    std::error_code ec;
    std::filesystem::create_directories(frames_written_in, ec);
    if (ec || !std::filesystem::is_directory(frames_written_in))
        throw InputError("animation: cannot create the folder '" + result.frames_folder + "'");
    remove_old_frames(frames_written_in);

    // One camera for the whole motion, fitted to the union of every frame's scene.
    std::vector<Scene> scenes;
    scenes.reserve(times.size());
    Bounds all;
    for (const double t : times) {
        scenes.push_back(scene_at(t));
        all.add(renderer.compute_scene_bounds(scenes.back(), options.render));
    }
    for (Scene& scene : scenes)  // one floor under the whole motion, not one per frame
        if (scene.floor_under.empty()) scene.floor_under = all;
    RenderOptions fixed = options.render;
    fixed.camera = fit_camera_to_scenes(all, scenes, options.render);

    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < scenes.size(); ++k) {
        const RenderedImage frame = renderer.render(scenes[k], fixed);
        const std::string path = make_frame_path(result.frames_folder, static_cast<int>(k));
        frame.write_png(path);
        result.frame_files.push_back(path);
        if (k == 0) result.camera = frame.camera;
        if (options.on_frame)
            options.on_frame(static_cast<int>(k) + 1, static_cast<int>(scenes.size()));
    }
    result.render_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.render_fps = static_cast<double>(scenes.size()) / std::max(result.render_seconds, 1e-9);

    if (options.ffmpeg.empty()) {
        result.videos.message = "no video asked for; the PNG frames are in " + result.frames_folder;
        return result;
    }
    const std::string stem = output_folder + "/" + options.video_stem;
    result.videos = join_frames_into_videos(result.frames_folder, options.fps, stem + ".mp4",
                                            options.gif ? stem + ".gif" : "", options.ffmpeg);
    return result;
}

}  // namespace robomech
