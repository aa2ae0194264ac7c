// SPDX-License-Identifier: MIT
// The pictures, figures and animations a lesson wrote: every PNG, SVG, GIF, MP4 or WebM file
// its JSON names (anywhere in the document) or that lies in its output folder, so a picture a
// lesson starts writing shows up in the report without a change here. Files of one figure in
// several formats (plot.png and plot.svg, anim.mp4 and anim.gif) become one entry: one shown,
// the others linked. The report copies them next to index.html so the page is self-contained.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace robomech {

struct MediaFormat {
    std::string source_path;  // where the lesson wrote it
    std::string report_path;  // relative to the report folder: media/<lesson>/<file>
    std::string extension;    // "png", "svg", "gif", "mp4", "webm"
};

struct LessonFigure {
    std::string stem;                  // file name without extension
    std::vector<MediaFormat> formats;  // the shown one first
    bool is_video() const;             // the shown format is MP4 or WebM
};

// The figures of one lesson: those named in `lesson_json` first (in its order), then the other
// media files of `figures_folder` (sorted by name) written at or after `written_since`, so
// leftovers of an earlier run (another robot, other options) are not shown. Only existing files
// are listed.
std::vector<LessonFigure> collect_lesson_figures(
    const nlohmann::json* lesson_json, const std::string& figures_folder,
    const std::string& lesson_name,
    std::filesystem::file_time_type written_since = std::filesystem::file_time_type::min());

// Copies every format of every figure into report_folder/<report_path>. Throws InputError
// naming the file when a copy fails.
void copy_figures(const std::vector<LessonFigure>& figures, const std::string& report_folder);

// "robot_dh_frames" -> "Robot DH frames": a caption from a file stem.
std::string caption_from_stem(const std::string& stem);

}  // namespace robomech
