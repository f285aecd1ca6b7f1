#include "app/viewer/models/camera_control.h"

#include "app/scene/camera.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace app::viewer {

void to_orbit(CameraSettings& camera) {
    if (!camera.look_at_eye) return;
    const glm::vec3 offset = *camera.look_at_eye - camera.target;
    camera.look_at_eye.reset();
    const float d = glm::length(offset);
    if (!(d > 0.0f)) return;  // eye on the target: keep the orbit angles
    camera.distance = d;
    camera.elevation_deg = glm::degrees(std::asin(std::clamp(offset.y / d, -1.0f, 1.0f)));
    if (std::abs(offset.x) + std::abs(offset.z) > 0.0f) camera.azimuth_deg = glm::degrees(std::atan2(offset.x, offset.z));
    clamp_camera(camera);
}

void clamp_camera(CameraSettings& camera) {
    camera.elevation_deg = std::clamp(camera.elevation_deg, -kMaxElevationDeg, kMaxElevationDeg);
    // Keep azimuth in (-180, 180] so that the panel's slider never runs off its range.
    camera.azimuth_deg = std::remainder(camera.azimuth_deg, 360.0f);
    if (camera.azimuth_deg <= -180.0f) camera.azimuth_deg += 360.0f;
    if (!std::isfinite(camera.distance)) camera.distance = 3.0f;
    camera.distance = std::clamp(camera.distance, kMinDistance, kMaxDistance);
}

void orbit(CameraSettings& camera, float dx, float dy) {
    to_orbit(camera);
    // Dragging right moves the eye to the left around the target, so the scene appears to turn right.
    camera.azimuth_deg -= dx * kOrbitDegPerPixel;
    camera.elevation_deg += dy * kOrbitDegPerPixel;
    clamp_camera(camera);
}

void pan(CameraSettings& camera, float dx, float dy, float viewport_height) {
    to_orbit(camera);
    if (!(viewport_height > 0.0f)) return;
    const float az = glm::radians(camera.azimuth_deg), el = glm::radians(camera.elevation_deg);
    const glm::vec3 to_eye(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    const glm::vec3 right(std::cos(az), 0.0f, -std::sin(az));
    const glm::vec3 up = glm::cross(to_eye, right);
    // World units per pixel at the target's depth.
    const float view_height = camera.perspective ? 2.0f * camera.distance * std::tan(glm::radians(camera.fov_deg) * 0.5f)
                                                 : camera.ortho_height;
    const float units_per_pixel = view_height / viewport_height;
    camera.target += (-dx * right + dy * up) * units_per_pixel;
}

void zoom(CameraSettings& camera, float steps) {
    to_orbit(camera);
    camera.distance *= std::pow(kZoomPerWheelStep, steps);
    if (!camera.perspective) camera.ortho_height *= std::pow(kZoomPerWheelStep, steps);
    clamp_camera(camera);
}

bool frame_model(CameraSettings& camera, const Scene& scene) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    bool any = false;
    for (const Mesh& mesh : scene.model.meshes)
        for (const glm::vec3& p : mesh.positions) {
            const glm::vec3 world(mesh.world_from_model * glm::vec4(p, 1.0f));
            if (!std::isfinite(world.x) || !std::isfinite(world.y) || !std::isfinite(world.z)) continue;
            lo = glm::min(lo, world);
            hi = glm::max(hi, world);
            any = true;
        }
    if (!any) return false;
    to_orbit(camera);
    camera.target = 0.5f * (lo + hi);
    const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
    // The sphere touches the narrower (vertical) field of view, with a 10 % margin.
    const float half_fov = glm::radians(std::clamp(camera.fov_deg, 1.0f, 179.0f)) * 0.5f;
    camera.distance = 1.1f * radius / std::sin(half_fov);
    camera.ortho_height = 2.2f * radius;
    camera.far_plane = std::max(camera.far_plane, camera.distance + 2.0f * radius);
    clamp_camera(camera);
    return true;
}

float ndc_z_from_depth(float depth) { return 2.0f * depth - 1.0f; }

float view_distance_from_depth(float depth, const CameraSettings& camera) {
    return app::view_distance_from_depth(depth, camera, DepthMode::Standard);
}

}  // namespace app::viewer
