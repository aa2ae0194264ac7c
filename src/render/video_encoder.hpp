// SPDX-License-Identifier: MIT
// An animation's PNG frames joined into videos with ffmpeg, run without a shell: an MP4 (H.264
// through libx264 where ffmpeg has it, else MPEG-4 part 2) and a GIF (one palette made for the
// whole animation, so colours stay steady). Each is written to a temporary name beside the
// target and renamed once ffmpeg has finished it, so no half-written video is ever left. Without
// ffmpeg the frames are kept and the message says so. Tested in tests/render/animation_test.cpp.
#pragma once

#include <string>

namespace robomech {

// The frames an animation writes: FOLDER/frame_00000.png, FOLDER/frame_00001.png, ...
std::string make_frame_path(const std::string& folder, int index);

struct VideoFiles {
    bool ffmpeg_found = false;
    std::string mp4, gif;   // the files written; empty when one was not made
    std::string mp4_codec;  // "libx264" or "mpeg4"
    std::string message;    // why a video is missing (ffmpeg absent or failing); empty when none is
};

// Joins the frames 0, 1, ... of `frames_folder` (make_frame_path), played at `fps` frames per
// second, into `mp4_path` and `gif_path` (either may be empty: not wanted). `ffmpeg` is a program
// name looked up in PATH, or a path. Never throws for a missing or failing ffmpeg: the result
// says what happened.
VideoFiles join_frames_into_videos(const std::string& frames_folder, double fps,
                                   const std::string& mp4_path, const std::string& gif_path,
                                   const std::string& ffmpeg = "ffmpeg");

}  // namespace robomech
