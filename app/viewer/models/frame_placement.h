// Where the CPU frame sits in the window: the rectangle it is drawn into, in window coordinates (ImGui's and GLFW's
// cursor coordinates, y down), and the map between window positions and frame pixels. Used by the presenter and the
// overlays so that both agree on which pixel is under the cursor.
#pragma once

#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

namespace app::viewer {

struct FramePlacement {
    glm::vec2 origin{0.0f};   // top-left corner of the frame in the window
    glm::vec2 size{0.0f};     // its displayed size
    glm::ivec2 frame{0};      // its size in pixels

    // The frame pixel under a window position, nullopt outside the frame.
    std::optional<glm::ivec2> pixel_at(const glm::vec2& window) const {
        if (frame.x <= 0 || frame.y <= 0 || size.x <= 0.0f || size.y <= 0.0f) return std::nullopt;
        const glm::vec2 f = (window - origin) / size * glm::vec2(frame);
        const glm::ivec2 p(static_cast<int>(std::floor(f.x)), static_cast<int>(std::floor(f.y)));
        if (p.x < 0 || p.y < 0 || p.x >= frame.x || p.y >= frame.y) return std::nullopt;
        return p;
    }
    // Window position of a point in frame pixel units ((0, 0) the frame's top-left corner, (x + 0.5, y + 0.5) a centre).
    glm::vec2 to_window(const glm::vec2& frame_position) const {
        return origin + frame_position / glm::vec2(glm::max(frame, glm::ivec2(1))) * size;
    }
    float pixel_size() const { return frame.x > 0 ? size.x / static_cast<float>(frame.x) : 0.0f; }
};

// A frame of `frame` pixels shown whole in a window of `window` units, centred: at a whole zoom factor when it fits
// at least once (so that every pixel shows as a square of equal size), else shrunk to fit.
inline FramePlacement fit_frame(const glm::ivec2& frame, const glm::vec2& window) {
    FramePlacement p;
    p.frame = frame;
    if (frame.x <= 0 || frame.y <= 0 || window.x <= 0.0f || window.y <= 0.0f) return p;
    const float fit = std::min(window.x / static_cast<float>(frame.x), window.y / static_cast<float>(frame.y));
    const float zoom = fit >= 1.0f ? std::floor(fit) : fit;
    p.size = glm::vec2(frame) * zoom;
    p.origin = glm::floor((window - p.size) * 0.5f);
    return p;
}

// A panel's rectangle in window coordinates.
struct PanelRect {
    glm::vec2 min{0.0f}, max{0.0f};
};

// fit_frame in the part of the window that the panels standing along its sides leave free: a panel at least half
// the window tall is a column, on the left or the right by its centre, and the frame fits between the columns (a
// short panel, such as the stats, floats over the frame as before). When the columns leave less than a quarter of the
// width, the frame fits the whole window.
inline FramePlacement fit_frame_beside(const glm::ivec2& frame, const glm::vec2& window, const PanelRect* panels, std::size_t count) {
    float left = 0.0f, right = window.x;
    for (std::size_t i = 0; i < count; ++i) {
        const PanelRect& r = panels[i];
        if (r.max.y - r.min.y < 0.5f * window.y) continue;
        if (r.min.x + r.max.x < window.x) left = std::max(left, std::min(r.max.x, window.x));
        else right = std::min(right, std::max(r.min.x, 0.0f));
    }
    if (right - left < 0.25f * window.x) return fit_frame(frame, window);
    FramePlacement p = fit_frame(frame, {right - left, window.y});
    p.origin.x += left;
    return p;
}

// A frame that fills the window exactly (it was rendered at the window's size, or a scale of it).
inline FramePlacement fill_window(const glm::ivec2& frame, const glm::vec2& window) {
    return {glm::vec2(0.0f), window, frame};
}

}  // namespace app::viewer
