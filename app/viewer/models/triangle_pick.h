// Which triangle is under a pixel, for the scanline overlay and the scanline step view: the scene's 2D triangles, or
// its 3D meshes projected with the camera's matrices as render_3d projects them. No UI, no GL.
#pragma once

#include "app/scene/render_settings.h"
#include "app/scene/scene.h"
#include "raster/color.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace app::viewer {

struct PickedTriangle {
    std::array<glm::ivec2, 3> p{};          // vertices in frame pixels
    std::array<raster::Color, 3> c{};
    std::string label;                      // "draw[17] triangle", "mesh[0] triangle[42]"
    bool has_depth = false;                 // 3D: the window depth of each vertex is known
    std::array<float, 3> depth{};
    std::size_t mesh = 0, triangle = 0;     // 3D: which one, for its vertex pipeline (app/render/trace_3d.h)
    std::optional<std::array<float, 3>> values;  // 2D: the scene's `values`, for the scanline step view's numbers
};

// The last-drawn 2D triangle whose scanline fill covers `pixel` (the classic fill, so that the overlay's spans are
// exactly the pixels it drew). nullopt when none does.
std::optional<PickedTriangle> pick_2d_triangle(const Scene& scene, const glm::ivec2& pixel);

// The front-most 3D triangle whose projection covers the centre of `pixel` in a frame of `frame_size`: positions
// through view_from_world * world_from_model and clip_from_view (app/scene/camera.h), the divide and viewport of
// raster/draw.h, back faces skipped when settings cull them, window depth interpolated at the centre. Its vertices are
// truncated to pixels as the scanline rasterizer truncates them (raster::classic_pixel); its colours are the vertex
// albedos (material colour times vertex colour). Triangles with a vertex behind the eye (w <= 0) are not picked.
std::optional<PickedTriangle> pick_3d_triangle(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                                               const glm::ivec2& frame_size, const glm::ivec2& pixel);

// The 3D pick when the scene has meshes and it finds one, else the 2D pick: the viewer's default picker.
std::optional<PickedTriangle> pick_triangle(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                                            const glm::ivec2& frame_size, const glm::ivec2& pixel);

}  // namespace app::viewer
