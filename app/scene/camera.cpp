#include "app/scene/camera.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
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

glm::mat4 clip_from_view(const CameraSettings& camera, float aspect, DepthMode depth) {
    // In double: n / (f - n) loses every digit in float once f / n nears 2^24.
    const double n = camera.near_plane, f = camera.far_plane;
    const bool infinite = camera.perspective && camera.infinite_far;
    glm::mat4 m;
    if (camera.perspective) {
        m = infinite ? glm::infinitePerspective(glm::radians(camera.fov_deg), aspect, camera.near_plane)
                     : glm::perspective(glm::radians(camera.fov_deg), aspect, camera.near_plane, camera.far_plane);
    } else {
        const float h = camera.ortho_height / 2.0f;
        m = glm::ortho(-h * aspect, h * aspect, -h, h, camera.near_plane, camera.far_plane);
    }
    if (depth == DepthMode::Standard) return m;
    // Reversed-Z changes z's row alone: z / w becomes 1 at the near plane and 0 at the far one (or at infinity).
    if (infinite) {  // z / w = n / distance
        m[2][2] = 0.0f;
        m[3][2] = static_cast<float>(n);
    } else if (camera.perspective) {  // z / w = (n f / distance - n) / (f - n)
        m[2][2] = static_cast<float>(n / (f - n));
        m[3][2] = static_cast<float>(n * f / (f - n));
    } else {  // z = (f - distance) / (f - n)
        m[2][2] = static_cast<float>(1.0 / (f - n));
        m[3][2] = static_cast<float>(f / (f - n));
    }
    return m;
}

glm::mat4 clip_from_view(const CameraSettings& camera, int width, int height, DepthMode depth) {
    glm::mat4 m = clip_from_view(camera, static_cast<float>(width) / static_cast<float>(height), depth);
    if (!camera.intrinsics || !camera.perspective) return m;
    // OpenCV's u = fx x / z + cx (z forward) is window x = u + 1/2 (pixel centres at halves), and NDC x = 2 x / width - 1;
    // y is flipped twice (y down in the image, up in NDC; z forward there, -z in view space). The depth row stays.
    const Intrinsics& k = *camera.intrinsics;
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    m[0][0] = 2.0f * k.fx / w;
    m[1][1] = 2.0f * k.fy / h;
    m[2][0] = 1.0f - 2.0f * (k.cx + 0.5f) / w;
    m[2][1] = 2.0f * (k.cy + 0.5f) / h - 1.0f;
    return m;
}

void set_pose(CameraSettings& camera, const glm::mat4& camera_to_world) {
    const glm::vec3 eye(camera_to_world[3]), down(camera_to_world[1]), forward(camera_to_world[2]);
    camera.look_at_eye = eye;
    camera.target = eye + forward;
    camera.up = -down;
}

std::string pose_problem(const glm::mat4& pose) {
    if (pose[0][3] != 0.0f || pose[1][3] != 0.0f || pose[2][3] != 0.0f || pose[3][3] != 1.0f) return "its last row is not 0 0 0 1";
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(pose[i][j])) return "it holds a value that is not a number";
    const glm::mat3 r(pose);
    for (int i = 0; i < 3; ++i) {
        const float length = glm::length(r[i]);
        if (std::abs(length - 1.0f) > 1e-3f) return "axis " + std::to_string(i) + " has length " + std::to_string(length) + ", not 1: it scales";
        for (int j = i + 1; j < 3; ++j)
            if (std::abs(glm::dot(r[i], r[j])) > 1e-3f) return "axes " + std::to_string(i) + " and " + std::to_string(j) + " are not at right angles";
    }
    if (glm::determinant(r) < 0.0f) return "it mirrors (its rotation's determinant is -1)";
    return {};
}

float view_distance_from_depth(float stored, const CameraSettings& camera, DepthMode depth) {
    const double n = camera.near_plane, f = camera.far_plane;
    const bool infinite = camera.perspective && camera.infinite_far;
    const double depth_value = stored;
    double distance;
    if (depth == DepthMode::Reversed) {
        const double d = -depth_value;
        distance = !camera.perspective ? f - d * (f - n) : infinite ? n / d : n * f / (d * (f - n) + n);
    } else {
        const double z = 2.0 * depth_value - 1.0;  // NDC z
        distance = !camera.perspective ? n + depth_value * (f - n) : infinite ? 2.0 * n / (1.0 - z) : 2.0 * f * n / ((f + n) - z * (f - n));
    }
    return static_cast<float>(distance);
}

bool is_cleared_depth(float stored, DepthMode depth) { return depth == DepthMode::Reversed ? stored >= 0.0f : stored >= 1.0f; }

raster::DepthMode raster_depth_mode(DepthMode depth) {
    return depth == DepthMode::Reversed ? raster::DepthMode::Reversed : raster::DepthMode::Standard;
}

}  // namespace app
