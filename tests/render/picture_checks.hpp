// SPDX-License-Identifier: MIT
// Checks on a picture a program wrote, shared by the render and the lesson tests: the PNG exists,
// has the size asked for, and is not blank (a good part of it is not the white background, and
// not all of it is).
#pragma once

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.hpp"

namespace robomech::test {

constexpr int kBackgroundTolerance = 12;  // 0-255 per channel: what counts as "not background"

// The pixels of `image` that are not the white background.
inline int count_drawn_pixels(const Image& image) {
    return count_pixels_unlike(image, to_rgb8(Eigen::Vector3d::Ones()), kBackgroundTolerance);
}

// The pixels whose hue is that of `colour` (chromaticity r, g, b / (r + g + b) within 0.06, so
// the lit and the shaded sides of an arrow both count): how much of a coloured arrow is seen.
inline int count_pixels_of_hue(const Image& image, const Eigen::Vector3d& colour) {
    const Eigen::Vector3d hue = colour / colour.sum();
    int count = 0;
    for (int row = 0; row < image.height; ++row)
        for (int column = 0; column < image.width; ++column) {
            const auto p = image.pixel(column, row);
            const Eigen::Vector3d rgb(p[0], p[1], p[2]);
            if (rgb.sum() >= 60.0 && (rgb / rgb.sum() - hue).cwiseAbs().maxCoeff() < 0.06) ++count;
        }
    return count;
}

// The width x height pixels of `image` from (x0, y0): one tile of a tiled picture.
inline Image crop_image(const Image& image, int x0, int y0, int width, int height) {
    Image tile(width, height);
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < width; ++column)
            tile.set_pixel(column, row, image.pixel(x0 + column, y0 + row));
    return tile;
}

// The pixels where two pictures of the same size differ by more than the background tolerance
// in some channel: 0 for the same picture.
inline int count_differing_pixels(const Image& a, const Image& b) {
    int differing = 0;
    for (int row = 0; row < a.height; ++row)
        for (int column = 0; column < a.width; ++column) {
            const auto p = a.pixel(column, row), q = b.pixel(column, row);
            for (int c = 0; c < 3; ++c)
                if (std::abs(p[c] - q[c]) > kBackgroundTolerance) {
                    ++differing;
                    break;
                }
        }
    return differing;
}

// Reads the PNG at `path` after checking it exists, its size and that at least `min_drawn` (a
// fraction) of it is drawn; returns it for further checks.
inline Image check_picture(const std::string& path, int width, int height,
                           double min_drawn = 0.05) {
    INFO("picture " << path);
    REQUIRE(std::filesystem::exists(path));
    const Image image = read_png(path);
    CHECK(image.width == width);
    CHECK(image.height == height);
    const int drawn = count_drawn_pixels(image);
    CAPTURE(drawn);
    CHECK(drawn > min_drawn * image.width * image.height);
    CHECK(drawn < image.width * image.height);
    return image;
}

}  // namespace robomech::test
