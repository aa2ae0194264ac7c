// SPDX-License-Identifier: MIT
// Images and PNG files: a round trip, atomic writes, errors naming the path, tiling.
#include "render/image.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "math/input_error.hpp"
#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

TEST_CASE("A PNG written and read back is the same image, and no temporary file remains",
          "[image]") {
    const std::string folder = test::make_temporary_folder("png");
    Image image(7, 5, Eigen::Vector3d(0.2, 0.4, 0.6));
    image.set_pixel(3, 2, {255, 0, 10});
    const std::string path = folder + "/small.png";
    write_png(path, image);
    const Image back = read_png(path);
    CHECK(back.width == 7);
    CHECK(back.height == 5);
    const bool same = back.rgb == image.rgb;
    CHECK(same);
    CHECK(back.pixel(3, 2) == std::array<std::uint8_t, 3>{255, 0, 10});
    CHECK(back.pixel(0, 0) == to_rgb8(Eigen::Vector3d(0.2, 0.4, 0.6)));
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        (void)entry;
        ++files;
    }
    CHECK(files == 1);
    std::filesystem::remove_all(folder);
}

TEST_CASE("PNG errors name the path, a failed write leaves the old file", "[image]") {
    const std::string folder = test::make_temporary_folder("png-errors");
    const std::string missing_folder = folder + "/no/such/folder/picture.png";
    CHECK_THROWS_WITH(write_png(missing_folder, Image(2, 2)), Contains(missing_folder));
    CHECK_THROWS_AS(write_png(folder + "/empty.png", Image()), InputError);
    const std::string not_png = folder + "/text.png";
    std::ofstream(not_png) << "not a png";
    CHECK_THROWS_WITH(read_png(not_png), Contains(not_png));
    CHECK_THROWS_WITH(read_png(folder + "/missing.png"), Contains("missing.png"));
    // A folder where the file should go: the write fails and nothing is left behind.
    std::filesystem::create_directory(folder + "/taken.png");
    CHECK_THROWS_AS(write_png(folder + "/taken.png", Image(2, 2)), InputError);
    CHECK(std::filesystem::is_directory(folder + "/taken.png"));
    std::filesystem::remove_all(folder);
}

TEST_CASE("Tiled images: a grid of cells with gaps", "[image]") {
    const Image a(10, 6, Eigen::Vector3d(1, 0, 0)), b(8, 4, Eigen::Vector3d(0, 0, 1));
    const Image tiled = make_tiled_image({a, b, a}, 2, 2, Eigen::Vector3d::Zero());
    CHECK(tiled.width == 2 * 10 + 3 * 2);
    CHECK(tiled.height == 2 * 6 + 3 * 2);
    CHECK(tiled.pixel(2, 2) == std::array<std::uint8_t, 3>{255, 0, 0});     // a, top left
    CHECK(tiled.pixel(14, 2) == std::array<std::uint8_t, 3>{0, 0, 255});    // b, top right
    CHECK(tiled.pixel(14 + 8, 2) == std::array<std::uint8_t, 3>{0, 0, 0});  // beyond b
    CHECK(tiled.pixel(2, 10) == std::array<std::uint8_t, 3>{255, 0, 0});    // a, second row
    CHECK(count_pixels_unlike(tiled, {0, 0, 0}, 0) == 2 * 60 + 32);
    CHECK_THROWS_AS(make_tiled_image({}, 2, 0), std::invalid_argument);
}
