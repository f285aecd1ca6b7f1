// The half-space rasterizer, pixel by pixel: visits the pixel centres of `rect` that a set-up triangle covers, by exact
// integer edge functions. The pipeline walks blocks instead (block_raster.h); this plain walk is the reference that
// the tests hold the block walk to.
#pragma once

#include "raster/triangle_setup.h"

#include <algorithm>

namespace raster {

// Calls fragment(x, y, ox, oy) for each covered pixel, (ox, oy) being the pixel centre relative to the setup's anchor.
template <int N, class Fragment>
void rasterize_halfspace(const TriangleSetup<N>& s, const PixelRect& rect, Fragment&& fragment) {
    const int x0 = std::max(s.bounds.x0, rect.x0), x1 = std::min(s.bounds.x1, rect.x1);
    const int y0 = std::max(s.bounds.y0, rect.y0), y1 = std::min(s.bounds.y1, rect.y1);
    if (x0 >= x1 || y0 >= y1) return;
    constexpr std::int64_t half = kSubpixelScale / 2;
    const std::int64_t px0 = std::int64_t{x0} * kSubpixelScale + half;
    std::array<std::int64_t, 3> step_x;
    for (int i = 0; i < 3; ++i) step_x[i] = std::int64_t{s.edge_a[i]} * kSubpixelScale;
    for (int y = y0; y < y1; ++y) {
        const std::int64_t py = std::int64_t{y} * kSubpixelScale + half;
        std::int64_t e0 = s.edge_a[0] * px0 + s.edge_b[0] * py + s.edge_c[0];
        std::int64_t e1 = s.edge_a[1] * px0 + s.edge_b[1] * py + s.edge_c[1];
        std::int64_t e2 = s.edge_a[2] * px0 + s.edge_b[2] * py + s.edge_c[2];
        const float oy = static_cast<float>(y - s.bounds.y0);
        bool entered = false;
        for (int x = x0; x < x1; ++x, e0 += step_x[0], e1 += step_x[1], e2 += step_x[2]) {
            // The OR is negative when any sign bit is set: one test for "inside all three".
            if ((e0 | e1 | e2) >= 0) {
                entered = true;
                fragment(x, y, static_cast<float>(x - s.bounds.x0), oy);
            } else if (entered) {
                break;  // a triangle's row is one run: once out, it stays out
            }
        }
    }
}

}  // namespace raster
