// SPDX-License-Identifier: MIT
#include "report/report_media.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

#include "io/output_staging.hpp"
#include "math/input_error.hpp"

namespace robomech {
namespace {

namespace fs = std::filesystem;

// In the order a figure is preferably shown: a moving picture first (the animation), then
// raster images, which every browser shows the same, then SVG.
const std::vector<std::string>& media_extensions() {
    static const std::vector<std::string> kExtensions = {"mp4", "webm", "gif", "png", "svg"};
    return kExtensions;
}

std::string lower_extension(const fs::path& path) {
    std::string extension = path.extension().string();
    if (!extension.empty() && extension[0] == '.') extension.erase(0, 1);
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

bool is_media(const fs::path& path) {
    const auto& known = media_extensions();
    return std::find(known.begin(), known.end(), lower_extension(path)) != known.end();
}

void collect_strings(const nlohmann::json& value, std::vector<std::string>* into) {
    if (value.is_string()) {
        into->push_back(value.get<std::string>());
    } else if (value.is_array() || value.is_object()) {
        for (const auto& item : value) collect_strings(item, into);
    }
}

int preference(const std::string& extension) {
    const auto& known = media_extensions();
    return static_cast<int>(std::find(known.begin(), known.end(), extension) - known.begin());
}

}  // namespace

bool LessonFigure::is_video() const {
    return !formats.empty() && (formats[0].extension == "mp4" || formats[0].extension == "webm");
}

std::vector<LessonFigure> collect_lesson_figures(const nlohmann::json* lesson_json,
                                                 const std::string& figures_folder,
                                                 const std::string& lesson_name,
                                                 fs::file_time_type written_since) {
    std::vector<fs::path> files;
    std::error_code error;
    if (lesson_json) {
        std::vector<std::string> named;
        collect_strings(*lesson_json, &named);
        for (const std::string& text : named) {
            // The JSON names final paths; while the report's set is staged they are read there.
            const fs::path path(staged_path(text));
            if (is_media(path) && fs::is_regular_file(path, error)) files.push_back(path);
        }
    }
    std::vector<fs::path> in_folder;
    for (const fs::directory_entry& entry :
         fs::directory_iterator(staged_path(figures_folder), error))
        if (is_media(entry.path()) && entry.is_regular_file(error) &&
            entry.last_write_time(error) >= written_since)
            in_folder.push_back(entry.path());
    std::sort(in_folder.begin(), in_folder.end());
    files.insert(files.end(), in_folder.begin(), in_folder.end());

    // One figure per stem, in the order its first file appeared; formats without repeats.
    std::vector<LessonFigure> figures;
    std::map<std::string, std::size_t> index_of_stem;
    for (const fs::path& file : files) {
        const std::string stem = file.stem().string();
        const std::string extension = lower_extension(file);
        auto [it, inserted] = index_of_stem.emplace(stem, figures.size());
        if (inserted) figures.push_back(LessonFigure{stem, {}});
        LessonFigure& figure = figures[it->second];
        const bool known =
            std::any_of(figure.formats.begin(), figure.formats.end(),
                        [&](const MediaFormat& f) { return f.extension == extension; });
        if (known) continue;
        figure.formats.push_back(MediaFormat{
            file.string(), "media/" + lesson_name + "/" + file.filename().string(), extension});
    }
    for (LessonFigure& figure : figures)
        std::stable_sort(figure.formats.begin(), figure.formats.end(),
                         [](const MediaFormat& a, const MediaFormat& b) {
                             return preference(a.extension) < preference(b.extension);
                         });
    return figures;
}

void copy_figures(const std::vector<LessonFigure>& figures, const std::string& report_folder) {
    for (const LessonFigure& figure : figures) {
        for (const MediaFormat& format : figure.formats) {
            const fs::path target =
                staged_path((fs::path(report_folder) / format.report_path).string());
            std::error_code error;
            fs::create_directories(target.parent_path(), error);
            if (!error)
                fs::copy_file(format.source_path, target, fs::copy_options::overwrite_existing,
                              error);
            if (error)
                throw InputError("cannot copy " + format.source_path + " to " + target.string() +
                                 ": " + error.message());
        }
    }
}

std::string caption_from_stem(const std::string& stem) {
    std::string caption;
    for (const char c : stem) caption += (c == '_' || c == '-') ? ' ' : c;
    // Course abbreviations read better in capitals.
    for (const std::string word : {"dh", "ik", "tcp", "csv"}) {
        std::string upper = word;
        std::transform(upper.begin(), upper.end(), upper.begin(),
                       [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
        std::size_t at = 0;
        const std::string padded = " " + word + " ";
        caption = " " + caption + " ";
        while ((at = caption.find(padded, at)) != std::string::npos) {
            caption.replace(at + 1, word.size(), upper);
            at += word.size() + 1;
        }
        caption = caption.substr(1, caption.size() - 2);
    }
    if (!caption.empty())
        caption[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(caption[0])));
    return caption;
}

}  // namespace robomech
