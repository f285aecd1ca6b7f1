// Which triangle is under a pixel, for the scanline overlay and the scanline step view. Today it knows the scene's 2D
// triangles; the 3D pipeline will supply its own picker through the viewer's hooks (viewer.h). No UI, no GL.
#pragma once

#include "app/scene.h"
#include "raster/color.h"

#include <glm/vec2.hpp>

#include <array>
#include <optional>
#include <string>

namespace app::viewer {

struct PickedTriangle {
    std::array<glm::ivec2, 3> p{};          // vertices in frame pixels
    std::array<raster::Color, 3> c{};
    std::string label;                      // "draw[17] triangle"
};

// The last-drawn 2D triangle whose scanline fill covers `pixel` (the classic fill, so that the overlay's spans are
// exactly the pixels it drew). nullopt when none does.
std::optional<PickedTriangle> pick_2d_triangle(const Scene& scene, const glm::ivec2& pixel);

}  // namespace app::viewer
