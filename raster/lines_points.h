// Lines and points (glTF LINES and POINTS, OBJ `l` and `p`), one pixel wide: clipped in homogeneous space (so that
// nothing behind the eye is drawn and no coordinate overflows), then the handout's Bresenham between the pixels that
// hold the two ends (snapped as triangle vertices are), colour and depth interpolated by its line weights in screen
// space; a point is the pixel that holds it. Both pass the less-than depth test and write depth.
#pragma once

#include "raster/color.h"
#include "raster/framebuffer.h"
#include "raster/pipeline_state.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>

namespace raster {

struct ColoredClipVertex {
    glm::vec4 clip;  // clip-space position
    Color color;
};

// fragments_shaded counts the pixels written; the triangle counters stay 0.
DrawStats draw_lines(std::span<const ColoredClipVertex> vertices, std::span<const glm::uvec2> lines, bool depth_test,
                     Framebuffer& fb, DepthMode depth_mode = DepthMode::Standard);
DrawStats draw_points(std::span<const ColoredClipVertex> vertices, std::span<const std::uint32_t> points, bool depth_test,
                      Framebuffer& fb, DepthMode depth_mode = DepthMode::Standard);

}  // namespace raster
