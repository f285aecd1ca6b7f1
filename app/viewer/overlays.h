// Overlays drawn with ImGui over the CPU frame: the depth probe (depth under the cursor, raw and linearised), the
// scanline overlay (the spans of the triangle under the cursor) and the world axes seen from the camera.
#pragma once

#include "app/scene/render_settings.h"
#include "app/scene/scene.h"
#include "app/viewer/models/frame_placement.h"
#include "app/viewer/models/triangle_pick.h"
#include "raster/framebuffer.h"

#include <glm/vec2.hpp>

namespace app::viewer {

// A tooltip at the cursor with the pixel, its colour and its depth; with `view_distance` (3D scenes: the camera's
// near and far planes mean nothing to 2D primitives) also the distance along the view axis.
void depth_probe(const raster::Framebuffer& frame, const FramePlacement& placement, const CameraSettings& camera, DepthMode depth,
                 const glm::ivec2& pixel, bool view_distance);
// Beside the scanline overlay, for a 3D triangle: its vertices through model, view, clip and NDC space to pixels and
// depth, and their Phong terms, as --trace prints them (app/render/trace_3d.h).
void triangle_pipeline_window(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                              const glm::ivec2& frame_size, const PickedTriangle& triangle);
// Draws the triangle's scanline table over the frame: one bar per row from its left to its right end, the ends
// marked, the row under the cursor highlighted and described in a tooltip.
void scanline_overlay(const PickedTriangle& triangle, const FramePlacement& placement, const glm::ivec2& pixel);
// X (red), Y (green), Z (blue) as the camera sees them, centred at `centre` (window coordinates).
void axes_overlay(const CameraSettings& camera, const glm::vec2& centre, float length);

}  // namespace app::viewer
