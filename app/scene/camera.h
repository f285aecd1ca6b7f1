// Camera matrices from CameraSettings (docs/conventions.md, "Camera and projection"): right-handed view space
// looking down -Z, +Y up, OpenGL's perspective matrix with NDC z in [-1, 1]; or, for reversed-Z, clip z in [0, w] with
// near at 1 and far (or infinity) at 0.
#pragma once

#include "app/scene/render_settings.h"
#include "raster/pipeline_state.h"

#include <glm/mat4x4.hpp>

namespace app {

glm::vec3 eye_position(const CameraSettings& camera);
glm::mat4 view_from_world(const CameraSettings& camera);
glm::mat4 clip_from_view(const CameraSettings& camera, float aspect, DepthMode depth = DepthMode::Standard);
// The view distance (along -Z) at a depth as the pipeline stores it (raster/pipeline_state.h).
float view_distance_from_depth(float stored, const CameraSettings& camera, DepthMode depth);
// Whether a stored depth is the cleared value: nothing was drawn there.
bool is_cleared_depth(float stored, DepthMode depth);
raster::DepthMode raster_depth_mode(DepthMode depth);

}  // namespace app
