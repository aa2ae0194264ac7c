// SPDX-License-Identifier: MIT
// Internal to the renderer: an OSMesa (software OpenGL, no display) context that draws a
// DrawList through a CameraView with legacy fixed-function GL — two directional lights, colour
// materials, depth test, frames faded through what hides them — anti-aliased by averaging s x s
// passes shifted on a sub-pixel grid. Labels are drawn last with the stroke font, on top of
// everything, with a light halo, moved apart where they would overlap. One context per object;
// use it from one thread at a time.
#pragma once

#include <memory>

#include "render/camera.hpp"
#include "render/draw_list.hpp"
#include "render/image.hpp"

namespace robomech::render {

class OffscreenGl {
public:
    // Throws std::runtime_error when OSMesa cannot create a context.
    OffscreenGl();
    ~OffscreenGl();
    OffscreenGl(const OffscreenGl&) = delete;
    OffscreenGl& operator=(const OffscreenGl&) = delete;

    // The largest width and height OSMesa draws, in pixels of the supersampled buffer.
    int max_size() const;

    struct Settings {
        int supersampling = 1;  // s: s x s passes, each shifted by a fraction of a pixel
        Eigen::Vector3d background = Eigen::Vector3d::Ones();
        bool detail_view = false;  // shows the labels meant for a detail and no callouts
        double label_scale = 1.0;  // label pixels per pixel of DrawText::height_px
    };

    // Draws the picture s x s times on a sub-pixel grid and averages the passes.
    Image draw(const DrawList& list, const CameraView& view, const Settings& settings);

private:
    struct Context;
    std::unique_ptr<Context> context_;
};

}  // namespace robomech::render
