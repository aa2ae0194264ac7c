// SPDX-License-Identifier: MIT
#include "render/draw_list.hpp"

namespace robomech::render {

LineBatch& DrawList::line_batch(float width_px) {
    for (LineBatch& batch : lines)
        if (batch.width_px == width_px) return batch;
    lines.push_back(LineBatch{width_px, {}});
    return lines.back();
}

}  // namespace robomech::render
