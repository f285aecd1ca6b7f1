// Camera matrices from CameraSettings (docs/conventions.md, "Camera and projection"): right-handed view space
// looking down -Z, +Y up, OpenGL's perspective matrix with NDC z in [-1, 1].
#pragma once

#include "app/render_settings.h"

#include <glm/mat4x4.hpp>

namespace app {

glm::vec3 eye_position(const CameraSettings& camera);
glm::mat4 view_from_world(const CameraSettings& camera);
glm::mat4 clip_from_view(const CameraSettings& camera, float aspect);

}  // namespace app
