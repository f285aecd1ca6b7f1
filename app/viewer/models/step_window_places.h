// Where the two step windows first open: side by side right of the settings panel when the window is wide enough
// for two grids, else one above the other, so that neither covers the other. ImGui's ini file keeps where the
// user moves them afterwards.
#pragma once

#include <glm/vec2.hpp>

#include <algorithm>

namespace app::viewer {

struct WindowPlace {
    glm::vec2 position{0.0f}, size{0.0f};
};

enum class StepWindow { Bresenham = 0, Scanline = 1 };

// `viewport`: the window's size; `left`: the first free column, right of the settings panel.
inline WindowPlace step_window_place(StepWindow which, const glm::vec2& viewport, float left) {
    constexpr float kMargin = 8.0f, kTop = 30.0f, kMinWidth = 380.0f;
    const float width = std::max(viewport.x - left - kMargin, kMinWidth);
    const float height = std::max(viewport.y - kTop - kMargin, 200.0f);
    const float index = static_cast<float>(which);
    if (width >= 2.0f * kMinWidth + kMargin) {
        const float column = (width - kMargin) / 2.0f;
        return {{left + index * (column + kMargin), kTop}, {column, height}};
    }
    const float row = (height - kMargin) / 2.0f;
    return {{left, kTop + index * (row + kMargin)}, {width, row}};
}

}  // namespace app::viewer
