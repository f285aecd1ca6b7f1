// Mouse and keyboard camera control for the viewer, as plain functions over CameraSettings: orbit (azimuth/elevation
// about the target), pan (the target moves in the view plane), zoom (distance), frame the model. Orbit camera of
// docs/conventions.md, "Orbit camera": eye = target + d (cos(el) sin(az), sin(el), cos(el) cos(az)). No window,
// no GL: unit-tested.
#pragma once

#include "app/scene/camera.h"  // eye_position
#include "app/scene/render_settings.h"
#include "app/scene/scene.h"

#include <glm/vec3.hpp>

namespace app::viewer {

// Elevation stops short of the poles, where the view's up vector (+Y) would be parallel to the view direction.
inline constexpr float kMaxElevationDeg = 89.9f;
inline constexpr float kOrbitDegPerPixel = 0.4f;
inline constexpr float kZoomPerWheelStep = 0.9f;  // distance factor per wheel notch towards the target
inline constexpr float kMinDistance = 1e-3f, kMaxDistance = 1e6f;

// A look-at camera (look_at_eye set) becomes the equivalent orbit, so that the mouse can move it.
void to_orbit(CameraSettings& camera);

// dx, dy: cursor motion in window pixels (y down). Dragging right turns the scene right, dragging down tilts it down.
void orbit(CameraSettings& camera, float dx, float dy);
// Moves the target so that the point under the cursor follows it (exactly at the target's depth);
// viewport_height: window height in pixels.
void pan(CameraSettings& camera, float dx, float dy, float viewport_height);
// steps > 0 moves towards the target.
void zoom(CameraSettings& camera, float steps);
void clamp_camera(CameraSettings& camera);

// Aims at the centre of the 3D model's bounding box from a distance at which its bounding sphere fills the view,
// keeping the direction. Returns false (camera untouched) when the scene has no 3D vertices.
bool frame_model(CameraSettings& camera, const Scene& scene);

// Window depth d in [0, 1] (d = NDC z / 2 + 1 / 2, cleared to 1) back to NDC z, and to the distance in front of the
// eye along the view axis for the camera's projection.
float ndc_z_from_depth(float depth);
float view_distance_from_depth(float depth, const CameraSettings& camera);

}  // namespace app::viewer
