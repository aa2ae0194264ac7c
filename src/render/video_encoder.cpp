// SPDX-License-Identifier: MIT
#include "render/video_encoder.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/external_program.hpp"
#include "io/output_staging.hpp"

namespace robomech {

namespace {

// ffmpeg reads numbered frames through a printf-like pattern: a '%' in the folder is doubled.
std::string make_frame_pattern(const std::string& folder) {
    std::string escaped;
    for (const char c : folder) escaped += c == '%' ? std::string("%%") : std::string(1, c);
    return escaped + "/frame_%05d.png";
}

std::string last_line(const std::string& text) {
    std::string line, last;
    std::stringstream lines(text);
    while (std::getline(lines, line))
        if (!line.empty()) last = line;
    return last.empty() ? "no output" : last;
}

// Runs ffmpeg writing `format` to a temporary name, renamed to `path` (its staged copy in a
// staged output set) when it succeeded. Returns an empty string on success, else what went
// wrong.
std::string encode(const std::string& ffmpeg, std::vector<std::string> arguments,
                   const std::string& format, const std::string& path) {
    const std::string where = staged_path(path);
    // A temporary name unique to this process: concurrent runs never share one.
    const std::string partial = make_temporary_path(folder_of_path(where));
    arguments.insert(arguments.end(), {"-f", format, partial});
    const ProgramRun run = run_external_program(ffmpeg, arguments);
    std::error_code ec;
    if (run.exit_code != 0 || std::filesystem::file_size(partial, ec) == 0 || ec) {
        std::filesystem::remove(partial, ec);
        return run.exit_code == -1 ? "could not run " + ffmpeg
                                   : "ffmpeg failed (exit " + std::to_string(run.exit_code) +
                                         "): " + last_line(run.output);
    }
    std::filesystem::rename(partial, where, ec);
    if (ec) {
        std::filesystem::remove(partial, ec);
        return "could not rename '" + partial + "' to '" + path + "'";
    }
    return "";
}

}  // namespace

std::string make_frame_path(const std::string& folder, int index) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", index);
    return folder + "/" + name;
}

VideoFiles join_frames_into_videos(const std::string& frames_folder, double fps,
                                   const std::string& mp4_path, const std::string& gif_path,
                                   const std::string& ffmpeg) {
    VideoFiles videos;
    const std::string program = find_program(ffmpeg);
    videos.ffmpeg_found = !program.empty();
    if (!videos.ffmpeg_found) {
        videos.message = "no video: '" + ffmpeg +
                         "' was not found in PATH (install ffmpeg: apt-get install ffmpeg); the "
                         "PNG frames are in " +
                         frames_folder;
        return videos;
    }
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", fps);
    const std::vector<std::string> input = {"-nostdin",
                                            "-y",
                                            "-hide_banner",
                                            "-loglevel",
                                            "error",
                                            "-framerate",
                                            rate,
                                            "-start_number",
                                            "0",
                                            "-i",
                                            make_frame_pattern(staged_path(frames_folder))};
    std::vector<std::string> problems;
    if (!mp4_path.empty()) {
        // H.264 wants even sizes and 4:2:0 chroma for players to accept it.
        std::vector<std::string> h264 = input;
        h264.insert(h264.end(),
                    {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset",
                     "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-movflags", "+faststart"});
        std::string problem = encode(program, h264, "mp4", mp4_path);
        videos.mp4_codec = "libx264";
        if (!problem.empty()) {  // no libx264 in this ffmpeg: MPEG-4 part 2, everywhere built in
            std::vector<std::string> mpeg4 = input;
            mpeg4.insert(mpeg4.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "mpeg4",
                                       "-q:v", "3", "-pix_fmt", "yuv420p"});
            problem = encode(program, mpeg4, "mp4", mp4_path);
            videos.mp4_codec = "mpeg4";
        }
        if (problem.empty())
            videos.mp4 = mp4_path;
        else
            problems.push_back("MP4: " + problem), videos.mp4_codec.clear();
    }
    if (!gif_path.empty()) {
        std::vector<std::string> gif = input;
        gif.insert(gif.end(), {"-vf",
                               "split[a][b];[a]palettegen=stats_mode=diff[p];"
                               "[b][p]paletteuse=dither=bayer:bayer_scale=4"});
        const std::string problem = encode(program, gif, "gif", gif_path);
        if (problem.empty())
            videos.gif = gif_path;
        else
            problems.push_back("GIF: " + problem);
    }
    for (const std::string& problem : problems)
        videos.message += (videos.message.empty() ? "" : "; ") + problem;
    return videos;
}

}  // namespace robomech
