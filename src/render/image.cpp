// SPDX-License-Identifier: MIT
#include "render/image.hpp"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/output_staging.hpp"
#include "math/input_error.hpp"

namespace robomech {

Image::Image(int w, int h, const Eigen::Vector3d& colour) : width(w), height(h) {
    if (w < 0 || h < 0) throw std::invalid_argument("image size must not be negative");
    const auto c = to_rgb8(colour);
    rgb.resize(static_cast<std::size_t>(w) * h * 3);
    for (std::size_t i = 0; i < rgb.size(); i += 3) std::copy(c.begin(), c.end(), &rgb[i]);
}

std::array<std::uint8_t, 3> Image::pixel(int column, int row) const {
    if (column < 0 || column >= width || row < 0 || row >= height)
        throw std::out_of_range("pixel outside the image");
    const std::size_t i = (static_cast<std::size_t>(row) * width + column) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image::set_pixel(int column, int row, const std::array<std::uint8_t, 3>& value) {
    if (column < 0 || column >= width || row < 0 || row >= height)
        throw std::out_of_range("pixel outside the image");
    const std::size_t i = (static_cast<std::size_t>(row) * width + column) * 3;
    std::copy(value.begin(), value.end(), &rgb[i]);
}

std::array<std::uint8_t, 3> to_rgb8(const Eigen::Vector3d& colour) {
    std::array<std::uint8_t, 3> out{};
    for (int k = 0; k < 3; ++k)
        out[k] = static_cast<std::uint8_t>(std::lround(std::clamp(colour[k], 0.0, 1.0) * 255.0));
    return out;
}

void write_png(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0)
        throw InputError("PNG '" + path + "': the image is empty");
    // In a staged output set the picture goes to its staged copy; messages name `path`.
    const std::string where = staged_path(path);
    const std::string folder = folder_of_path(where);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw InputError("PNG '" + path + "': folder '" + folder + "' does not exist");

    // A short name unique to the process, removed by the SIGINT / SIGTERM handler.
    const std::string temporary = make_temporary_path(folder);
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_RGB;
    const int ok = png_image_write_to_file(&png, temporary.c_str(), 0, image.rgb.data(),
                                           image.width * 3, nullptr);
    if (!ok) {
        const std::string why = png.message;
        png_image_free(&png);
        std::remove(temporary.c_str());
        throw InputError("PNG '" + path + "': cannot write (" + why + ")");
    }
    if (std::rename(temporary.c_str(), where.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(temporary.c_str());
        throw InputError("PNG '" + path + "': cannot replace the file (" + why + ")");
    }
}

Image read_png(const std::string& path) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        throw InputError("PNG '" + path + "': cannot read (" + png.message + ")");
    png.format = PNG_FORMAT_RGB;
    Image image(static_cast<int>(png.width), static_cast<int>(png.height));
    if (!png_image_finish_read(&png, nullptr, image.rgb.data(), image.width * 3, nullptr)) {
        const std::string why = png.message;
        png_image_free(&png);
        throw InputError("PNG '" + path + "': cannot read (" + why + ")");
    }
    return image;
}

Image make_tiled_image(const std::vector<Image>& images, int columns, int gap,
                       const Eigen::Vector3d& background) {
    if (images.empty()) throw std::invalid_argument("no images to tile");
    if (columns <= 0 || gap < 0) throw std::invalid_argument("columns > 0 and gap >= 0 needed");
    int cell_w = 0, cell_h = 0;
    for (const Image& image : images) {
        cell_w = std::max(cell_w, image.width);
        cell_h = std::max(cell_h, image.height);
    }
    const int n = static_cast<int>(images.size());
    const int used_columns = std::min(columns, n);
    const int rows = (n + columns - 1) / columns;
    Image out(used_columns * cell_w + (used_columns + 1) * gap, rows * cell_h + (rows + 1) * gap,
              background);
    for (int k = 0; k < n; ++k) {
        const int x0 = gap + (k % columns) * (cell_w + gap);
        const int y0 = gap + (k / columns) * (cell_h + gap);
        for (int r = 0; r < images[k].height; ++r)
            std::copy_n(&images[k].rgb[static_cast<std::size_t>(r) * images[k].width * 3],
                        images[k].width * 3,
                        &out.rgb[(static_cast<std::size_t>(y0 + r) * out.width + x0) * 3]);
    }
    return out;
}

int count_pixels_unlike(const Image& image, const std::array<std::uint8_t, 3>& colour,
                        int tolerance) {
    int count = 0;
    for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
        int gap = 0;
        for (int k = 0; k < 3; ++k) gap = std::max(gap, std::abs(image.rgb[i + k] - colour[k]));
        if (gap > tolerance) ++count;
    }
    return count;
}

}  // namespace robomech
