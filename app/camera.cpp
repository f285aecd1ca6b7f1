#include "app/camera.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace app {

glm::vec3 eye_position(const CameraSettings& camera) {
    if (camera.look_at_eye) return *camera.look_at_eye;
    const float az = glm::radians(camera.azimuth_deg), el = glm::radians(camera.elevation_deg);
    return camera.target + camera.distance * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}

glm::mat4 view_from_world(const CameraSettings& camera) {
    const glm::vec3 eye = eye_position(camera);
    glm::vec3 up = camera.up;
    // Looking straight along the up vector leaves lookAt undefined: tilt the up vector instead of flipping.
    const glm::vec3 forward = camera.target - eye;
    if (glm::length(glm::cross(forward, up)) < 1e-6f * glm::length(forward)) up = glm::vec3(0.0f, 0.0f, -1.0f);
    return glm::lookAt(eye, camera.target, up);
}

glm::mat4 clip_from_view(const CameraSettings& camera, float aspect) {
    if (camera.perspective) return glm::perspective(glm::radians(camera.fov_deg), aspect, camera.near_plane, camera.far_plane);
    const float h = camera.ortho_height / 2.0f;
    return glm::ortho(-h * aspect, h * aspect, -h, h, camera.near_plane, camera.far_plane);
}

}  // namespace app
