// SPDX-License-Identifier: MIT
// An 8-bit RGB image, top row first, and PNG files (libpng). PNGs are written atomically: to a
// temporary file in the same folder, renamed over the target once complete. Tested in
// tests/render/image_test.cpp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace robomech {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row by row from the top

    Image() = default;
    // Filled with one colour (components in [0, 1]).
    Image(int width, int height, const Eigen::Vector3d& colour = Eigen::Vector3d::Ones());

    std::array<std::uint8_t, 3> pixel(int column, int row) const;
    void set_pixel(int column, int row, const std::array<std::uint8_t, 3>& value);
};

// The colour in [0, 1] as 8-bit components (rounded, clamped).
std::array<std::uint8_t, 3> to_rgb8(const Eigen::Vector3d& colour);

// Throws InputError naming the path when the folder does not exist or the file cannot be
// written; a previous file at `path` is then left as it was.
void write_png(const std::string& path, const Image& image);
// Throws InputError naming the path when the file is missing or not a PNG.
Image read_png(const std::string& path);

// Images laid out in a grid of `columns` (row by row), each cell as large as the largest image,
// with `gap` pixels of `background` between and around them.
Image make_tiled_image(const std::vector<Image>& images, int columns, int gap,
                       const Eigen::Vector3d& background = Eigen::Vector3d::Ones());

// The number of pixels farther than `tolerance` (max over R, G, B, 0-255) from `colour`.
int count_pixels_unlike(const Image& image, const std::array<std::uint8_t, 3>& colour,
                        int tolerance);

}  // namespace robomech
