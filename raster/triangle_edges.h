// A triangle's edges for the wireframe views, drawn over a tile after its fills. Compiled once, here: the tile back
// end of every shader calls it, and none of its copies (raster/draw_job.h) needs it inlined.
#pragma once

#include "raster/color.h"
#include "raster/framebuffer.h"
#include "raster/pipeline_state.h"
#include "raster/triangle_setup.h"

namespace raster::detail {

// After all fills, so that no later triangle covers an earlier one's edges. Over shading, an edge shows where it is
// not behind the surface (a small depth tolerance, as its pixels are not the fill's pixel centres: a fraction of the
// distance to the far plane in depth, so that reversed-Z keeps it relative).
void draw_triangle_edges(const TriangleEdges& e, const PixelRect& rect, bool over_fill, Rgba8 color, DepthMode depth_mode,
                         Framebuffer& fb);

}  // namespace raster::detail
