// SPDX-License-Identifier: MIT
// Collecting a lesson's figures (src/report/report_media): from its JSON and its folder, one
// entry per figure, the animation shown as a video, leftovers of an earlier run left out.
#include "report/report_media.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "support/run_program.hpp"

using namespace robomech;
namespace fs = std::filesystem;

namespace {
void touch(const fs::path& path) { std::ofstream(path) << "x"; }
}  // namespace

TEST_CASE("report media: the JSON's figures first, then the folder's, one entry per stem") {
    const fs::path folder = test::make_temporary_folder("media");
    for (const char* name : {"b_plot.png", "b_plot.svg", "b_plot.csv", "a_extra.png", "anim.gif",
                             "anim.mp4", "notes.txt"})
        touch(folder / name);
    nlohmann::json lesson = {{"figures",
                              {(folder / "b_plot.svg").string(), (folder / "b_plot.png").string(),
                               (folder / "missing.png").string()}}};
    lesson["figures"].push_back({{"animation", (folder / "anim.mp4").string()}});
    const auto figures = collect_lesson_figures(&lesson, folder.string(), "lesson09_demo");
    REQUIRE(figures.size() == 3);
    CHECK(figures[0].stem == "b_plot");
    REQUIRE(figures[0].formats.size() == 2);
    CHECK(figures[0].formats[0].extension == "png");  // raster shown, SVG linked
    CHECK(figures[0].formats[1].extension == "svg");
    CHECK(figures[0].formats[0].report_path == "media/lesson09_demo/b_plot.png");
    CHECK(figures[1].stem == "anim");
    CHECK(figures[1].is_video());
    CHECK(figures[1].formats[1].extension == "gif");
    CHECK(figures[2].stem == "a_extra");
    CHECK_FALSE(figures[2].is_video());

    const fs::path report = folder / "report";
    copy_figures(figures, report.string());
    CHECK(fs::exists(report / "media/lesson09_demo/anim.gif"));
    CHECK(fs::exists(report / "media/lesson09_demo/b_plot.svg"));
    fs::remove_all(folder);
}

TEST_CASE("report media: files older than the run are left out") {
    const fs::path folder = test::make_temporary_folder("media-old");
    touch(folder / "old.png");
    fs::last_write_time(folder / "old.png",
                        fs::file_time_type::clock::now() - std::chrono::hours(1));
    touch(folder / "new.png");
    const auto figures =
        collect_lesson_figures(nullptr, folder.string(), "lesson01_x",
                               fs::file_time_type::clock::now() - std::chrono::minutes(1));
    REQUIRE(figures.size() == 1);
    CHECK(figures[0].stem == "new");
    CHECK(collect_lesson_figures(nullptr, (folder / "nothing").string(), "lesson01_x").empty());
    fs::remove_all(folder);
}

TEST_CASE("report media: captions from file names") {
    CHECK(caption_from_stem("robot_dh_frames") == "Robot DH frames");
    CHECK(caption_from_stem("tcp_path") == "TCP path");
    CHECK(caption_from_stem("ik_solutions") == "IK solutions");
    CHECK(caption_from_stem("energy") == "Energy");
}
