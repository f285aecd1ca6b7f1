// Camera matrices from CameraSettings (docs/conventions.md, "Camera and projection"): right-handed view space
// looking down -Z, +Y up, OpenGL's perspective matrix with NDC z in [-1, 1]; or, for reversed-Z, clip z in [0, w] with
// near at 1 and far (or infinity) at 0.
#pragma once

#include "app/scene/render_settings.h"
#include "raster/pipeline_state.h"

#include <glm/mat4x4.hpp>

#include <string>

namespace app {

glm::vec3 eye_position(const CameraSettings& camera);
glm::mat4 view_from_world(const CameraSettings& camera);
glm::mat4 clip_from_view(const CameraSettings& camera, float aspect, DepthMode depth = DepthMode::Standard);
// The same for a frame of width x height pixels, with the camera's intrinsics when it has them: a point at OpenCV pixel
// (u, v) lands at the centre of pixel (u, v) when u and v are whole numbers.
glm::mat4 clip_from_view(const CameraSettings& camera, int width, int height, DepthMode depth = DepthMode::Standard);

// A camera-to-world pose in OpenCV's axes (x right, y down, z forward; docs/scene.md) as the camera's eye, target and
// up: view_from_world then is the pose's inverse, turned to OpenGL's axes (y up, looking down -z).
void set_pose(CameraSettings& camera, const glm::mat4& camera_to_world);
// Why `pose` is not a rigid camera-to-world transform (a rotation and a translation, its last row 0 0 0 1, each axis
// of length 1 and at right angles to within 1e-3, not a mirror), or empty when it is.
std::string pose_problem(const glm::mat4& pose);
// The view distance (along -Z) at a depth as the pipeline stores it (raster/pipeline_state.h).
float view_distance_from_depth(float stored, const CameraSettings& camera, DepthMode depth);
// Whether a stored depth is the cleared value: nothing was drawn there.
bool is_cleared_depth(float stored, DepthMode depth);
raster::DepthMode raster_depth_mode(DepthMode depth);

}  // namespace app
