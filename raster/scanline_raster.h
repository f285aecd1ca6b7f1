// The classic rasterizer: the handout's scanline over Bresenham edges, on vertices snapped to pixels by truncation,
// with every value interpolated along edges and spans by the handout's line weights (screen-space, i.e. affine,
// unless the values were divided by w beforehand). Edge pixels belong to both triangles that share them, as in the
// handout: it is not watertight, and is not meant to be.
#pragma once

#include "raster/line_interpolation.h"
#include "raster/triangle_scanline.h"
#include "raster/triangle_setup.h"
#include "raster/varyings.h"

#include <algorithm>

namespace raster {

// Values carried per vertex: [0] window depth, [1] 1/w, then the varyings (divided by w when perspective-correct).
template <int N>
using ScanlineValues = FloatVec<N + 2>;

template <int N>
struct ScanlineTriangle {
    std::array<glm::ivec2, 3> p;
    std::array<ScanlineValues<N>, 3> values;
    bool front_facing = true;
    unsigned edge_mask = 7;
};

// NDC to pixel as the handout does, int((x_ndc + 1) / 2 * W), with y flipped so that +y is up as on the fast path.
inline glm::ivec2 classic_pixel(double x_window, double y_window) {
    return {static_cast<int>(x_window), static_cast<int>(y_window)};
}

// Calls fragment(x, y, values) for each pixel of the triangle's scanline table inside `rect`.
template <int N, class Fragment>
void rasterize_scanline(const ScanlineTriangle<N>& t, const PixelRect& rect, Fragment&& fragment) {
    const TriangleScanline<ScanlineValues<N>> table(t.p[0], t.p[1], t.p[2], t.values[0], t.values[1], t.values[2], rect.y0, rect.y1 - 1);
    for (const auto& row : table) {
        const LineAlpha alpha(row.left.coordinate, row.right.coordinate);
        const int x_begin = std::max(row.left.coordinate.x, rect.x0), x_end = std::min(row.right.coordinate.x, rect.x1 - 1);
        for (int x = x_begin; x <= x_end; ++x)
            fragment(x, row.y, interpolate(row.left.parameter, row.right.parameter, alpha({x, row.y})));
    }
}

}  // namespace raster
