#include "app/scene/model_cameras_lights.h"

#include "app/scene/mesh_bounds.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace app {
namespace {

// The model's centre and radius in world space; the origin and 1 for an empty model.
std::pair<glm::vec3, float> centre_and_radius(const Model& model) {
    const Bounds b = model_bounds(model);
    if (b.empty()) return {glm::vec3(0.0f), 1.0f};
    return {b.center(), std::max(0.5f * glm::length(b.extent()), 1e-6f)};
}


// What camera_from_file takes from the file alone: the eye, the up vector and the lens, and the unit `forward` down
// the camera's -Z (the target is left unset).
CameraSettings pose_from_file(const CameraDesc& c, glm::vec3& forward) {
    const glm::vec3 eye = glm::vec3(c.world_from_camera * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    forward = glm::vec3(c.world_from_camera * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    glm::vec3 up = glm::vec3(c.world_from_camera * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
    if (!(glm::length(forward) > 0.0f)) forward = glm::vec3(0.0f, 0.0f, -1.0f);
    if (!(glm::length(up) > 0.0f)) up = glm::vec3(0.0f, 1.0f, 0.0f);
    forward = glm::normalize(forward);

    CameraSettings s;
    s.look_at_eye = eye;
    s.up = glm::normalize(up);
    s.perspective = c.perspective;
    s.near_plane = c.znear;
    if (c.perspective) {
        s.fov_deg = std::clamp(glm::degrees(c.yfov), 0.01f, 179.0f);
        s.far_plane = c.zfar > c.znear ? c.zfar : c.znear * 1e6f;
    } else {
        s.ortho_height = 2.0f * std::abs(c.ymag);  // a negative ymag (the spec's SHOULD NOT) would turn the view over
        s.far_plane = std::max(c.zfar, c.znear * 1.001f);
    }
    return s;
}

}  // namespace

CameraSettings camera_from_file(const CameraDesc& c, const Model& model) {
    glm::vec3 forward;
    CameraSettings s = pose_from_file(c, forward);
    const glm::vec3 eye = *s.look_at_eye;
    const auto [centre, radius] = centre_and_radius(model);
    s.target = eye + std::max(glm::dot(centre - eye, forward), radius * 1e-3f) * forward;
    return s;
}

bool looks_through(const CameraSettings& camera, const CameraDesc& c) {
    glm::vec3 forward;
    const CameraSettings p = pose_from_file(c, forward);
    return camera.look_at_eye == p.look_at_eye && camera.up == p.up && camera.perspective == p.perspective &&
           camera.fov_deg == p.fov_deg && camera.ortho_height == p.ortho_height && camera.near_plane == p.near_plane &&
           camera.far_plane == p.far_plane;
}

LightSettings light_from_file(const LightDesc& l, const Model& model, std::string& note) {
    LightSettings s;
    s.headlight = false;
    s.view_space = false;
    s.color = l.color;
    const glm::vec3 position = glm::vec3(l.world_from_light * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    note.clear();
    switch (l.kind) {
        case LightDesc::Kind::Point: s.position = position; break;
        case LightDesc::Kind::Spot:
            s.position = position;
            note = "its cone is not modelled: it shines as a point light";
            break;
        case LightDesc::Kind::Directional: {
            glm::vec3 direction = glm::vec3(l.world_from_light * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
            if (!(glm::length(direction) > 0.0f)) direction = glm::vec3(0.0f, 0.0f, -1.0f);
            const auto [centre, radius] = centre_and_radius(model);
            s.position = centre - 1e5f * radius * glm::normalize(direction);
            break;
        }
    }
    return s;
}

std::string use_file_light(Model& model, LightSettings& light) {
    if (model.lights.empty()) return {};
    std::string note;
    light = light_from_file(model.lights.front(), model, note);
    const LightDesc& used = model.lights.front();
    std::string warning;
    const std::string name = "light " + (used.name.empty() ? std::string("0") : "'" + used.name + "'");
    if (!note.empty()) warning = model.source + ": " + name + ": " + note;
    if (model.lights.size() > 1)
        warning += (warning.empty() ? "" : "; ") + model.source + ": " + std::to_string(model.lights.size() - 1) +
                   " more light(s) left out: rendu shades with one light";
    return warning;
}

}  // namespace app
