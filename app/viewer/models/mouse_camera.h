// What the mouse does to the camera in the viewer's frame: a left drag orbits, a right or middle drag pans, the wheel
// zooms. A press that the panels take (ImGui wants the mouse) starts no drag; a drag keeps its button until that
// button is released. GL-free, so that tests drive it.
#pragma once

#include "app/scene/render_settings.h"

#include <glm/vec2.hpp>

namespace app::viewer {

class MouseCamera {
public:
    // Buttons as GLFW numbers them: 0 left, 1 right, 2 middle; others are ignored.
    void button(int button, bool pressed, bool ui_wants_mouse);
    // Returns true when the camera moved.
    bool move(const glm::vec2& position, CameraSettings& camera, float window_height);
    bool scroll(float steps, bool ui_wants_mouse, CameraSettings& camera) const;

    bool dragging() const { return drag_button_ >= 0; }
    const glm::vec2& cursor() const { return cursor_; }

private:
    glm::vec2 cursor_{0.0f}, drag_last_{0.0f};
    int drag_button_ = -1;
};

}  // namespace app::viewer
