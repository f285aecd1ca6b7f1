#include "app/viewer/models/mouse_camera.h"

#include "app/viewer/models/camera_control.h"

namespace app::viewer {

namespace {
constexpr int kLeft = 0, kMiddle = 2;
}

void MouseCamera::button(int button, bool pressed, bool ui_wants_mouse) {
    if (button < kLeft || button > kMiddle) return;
    if (pressed) {
        if (drag_button_ >= 0 || ui_wants_mouse) return;
        drag_button_ = button;
        drag_last_ = cursor_;
    } else if (button == drag_button_) {
        drag_button_ = -1;
    }
}

bool MouseCamera::move(const glm::vec2& position, CameraSettings& camera, float window_height) {
    cursor_ = position;
    if (drag_button_ < 0) return false;
    const glm::vec2 delta = position - drag_last_;
    drag_last_ = position;
    if (drag_button_ == kLeft) orbit(camera, delta.x, delta.y);
    else pan(camera, delta.x, delta.y, window_height);
    return true;
}

bool MouseCamera::scroll(float steps, bool ui_wants_mouse, CameraSettings& camera) const {
    if (ui_wants_mouse) return false;
    zoom(camera, steps);
    return true;
}

}  // namespace app::viewer
