// SPDX-License-Identifier: MIT
// A tiny animation: N frames of the requested size, each showing the robot, through one camera;
// older frames cleared; the MP4 and GIF from ffmpeg when it is installed, and the frames kept with
// a clear message when it is not.
#include "render/animation.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "io/robot_file.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"
#include "render/animation_timing.hpp"
#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr int kBackgroundTolerance = 12;  // 0-255 per channel, as in robot_renderer_test.cpp

const RobotRenderer& course_renderer() {
    static const RobotRenderer renderer(load_default_robot());
    return renderer;
}

// The column turning from -90° to 0° while the arm slides out, over `duration` seconds.
Scene scene_at(double t, double duration) {
    Eigen::VectorXd q(6);
    const double s = t / duration;
    q << (-90 + 90 * s) * kDeg, 0.1, 0.2 + 0.5 * s, 60 * kDeg, 50 * kDeg, 20 * kDeg;
    Scene scene;
    scene.add_robot(q);
    return scene;
}

AnimationOptions tiny_options() {
    AnimationOptions options;
    options.fps = 10.0;
    options.render.width = 96;
    options.render.height = 72;
    options.render.supersampling = 1;
    return options;
}

std::string read_start(const std::string& path, std::size_t bytes) {
    std::ifstream in(path, std::ios::binary);
    std::string text(bytes, '\0');
    in.read(&text[0], static_cast<std::streamsize>(bytes));
    return text;
}

}  // namespace

TEST_CASE("A tiny animation writes one PNG per frame, of the requested size, each not blank",
          "[animation]") {
    const std::string folder = test::make_temporary_folder("animation");
    // A stale frame of an earlier, longer run must not survive into this one.
    std::filesystem::create_directories(folder + "/frames");
    std::ofstream(folder + "/frames/frame_00042.png") << "stale";
    std::ofstream(folder + "/frames/notes.txt") << "kept";

    const double duration = 0.25;
    const std::vector<double> times = make_frame_times(duration, 10.0);  // 0, 0.1, 0.2, 0.25
    REQUIRE(times.size() == 4);
    AnimationOptions options = tiny_options();
    options.ffmpeg.clear();  // frames only here; the videos are the next test's
    std::vector<std::pair<int, int>> progress;
    options.on_frame = [&](int done, int total) { progress.emplace_back(done, total); };
    const AnimationResult result = write_animation(
        course_renderer(), times, [&](double t) { return scene_at(t, duration); }, folder, options);

    REQUIRE(result.frame_files.size() == times.size());
    CHECK(result.frames_folder == folder + "/frames");
    CHECK(result.render_fps > 0.0);
    CHECK(result.render_seconds > 0.0);
    CHECK(progress == std::vector<std::pair<int, int>>{{1, 4}, {2, 4}, {3, 4}, {4, 4}});
    CHECK_FALSE(std::filesystem::exists(folder + "/frames/frame_00042.png"));
    CHECK(std::filesystem::exists(folder + "/frames/notes.txt"));
    CHECK(result.videos.mp4.empty());
    CHECK_THAT(result.videos.message, Contains("frames are in"));

    const auto white = to_rgb8(Eigen::Vector3d::Ones());
    std::vector<Image> frames;
    for (std::size_t k = 0; k < times.size(); ++k) {
        CHECK(result.frame_files[k] == make_frame_path(folder + "/frames", static_cast<int>(k)));
        const Image frame = read_png(result.frame_files[k]);
        CHECK(frame.width == 96);
        CHECK(frame.height == 72);
        // The robot covers a good part of the picture (not blank, not all robot).
        const int drawn = count_pixels_unlike(frame, white, kBackgroundTolerance);
        CAPTURE(k, drawn);
        CHECK(drawn > 96 * 72 / 20);
        CHECK(drawn < 96 * 72);
        frames.push_back(frame);
    }
    // The robot moves between the first frame and the last.
    CHECK(frames.front().rgb != frames.back().rgb);
    std::filesystem::remove_all(folder);
}

TEST_CASE("The frames are joined into an MP4 and a GIF when ffmpeg is installed", "[animation]") {
    const std::string folder = test::make_temporary_folder("animation-video");
    const double duration = 0.3;
    const AnimationResult result = write_animation(
        course_renderer(), make_frame_times(duration, 10.0),
        [&](double t) { return scene_at(t, duration); }, folder, tiny_options());
    REQUIRE(result.frame_files.size() == 4);
    if (!result.videos.ffmpeg_found) {
        WARN("ffmpeg is not installed: the MP4 and GIF checks are skipped (" +
             result.videos.message + ")");
        CHECK_THAT(result.videos.message, Contains("not found"));
        std::filesystem::remove_all(folder);
        return;
    }
    INFO(result.videos.message);
    REQUIRE(result.videos.mp4 == folder + "/animation.mp4");
    REQUIRE(result.videos.gif == folder + "/animation.gif");
    CHECK(result.videos.message.empty());
    CHECK((result.videos.mp4_codec == "libx264" || result.videos.mp4_codec == "mpeg4"));
    CHECK(std::filesystem::file_size(result.videos.mp4) > 0);
    CHECK(std::filesystem::file_size(result.videos.gif) > 0);
    CHECK(read_start(result.videos.mp4, 8).substr(4, 4) == "ftyp");  // an ISO media file
    CHECK(read_start(result.videos.gif, 6) == "GIF89a");
    CHECK_FALSE(std::filesystem::exists(folder + "/animation.mp4.part"));
    CHECK_FALSE(std::filesystem::exists(folder + "/animation.gif.part"));
    std::filesystem::remove_all(folder);
}

TEST_CASE("Without ffmpeg the frames are kept and the message says what to install",
          "[animation]") {
    const std::string folder = test::make_temporary_folder("animation-no-ffmpeg");
    AnimationOptions options = tiny_options();
    options.ffmpeg = "robomech-no-such-ffmpeg";
    const AnimationResult result = write_animation(
        course_renderer(), {0.0, 0.1}, [](double t) { return scene_at(t, 0.1); }, folder, options);
    CHECK_FALSE(result.videos.ffmpeg_found);
    CHECK(result.videos.mp4.empty());
    CHECK(result.videos.gif.empty());
    CHECK_THAT(result.videos.message, Contains("'robomech-no-such-ffmpeg' was not found"));
    CHECK_THAT(result.videos.message, Contains("apt-get install ffmpeg"));
    CHECK_THAT(result.videos.message, Contains(folder + "/frames"));
    CHECK(std::filesystem::exists(result.frame_files.at(1)));
    CHECK_FALSE(std::filesystem::exists(folder + "/animation.mp4"));

    // Bad requests are refused before anything is drawn.
    options.fps = 0.0;
    CHECK_THROWS_AS(
        write_animation(
            course_renderer(), {0.0}, [](double t) { return scene_at(t, 1); }, folder, options),
        InputError);
    CHECK_THROWS_AS(
        write_animation(
            course_renderer(), {}, [](double t) { return scene_at(t, 1); }, folder, tiny_options()),
        InputError);
    std::filesystem::remove_all(folder);
}
