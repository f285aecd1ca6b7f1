#include "raster/framebuffer.h"

#include "raster/parallel.h"

#include <algorithm>

namespace raster {

void Framebuffer::clear(const Color& background, int threads, DepthMode depth_mode) {
    const int w = width(), h = height();
    if (w == 0 || h == 0) return;
    const Rgba8 c = to_rgba8(background);
    constexpr int kBandRows = 16;
    parallel_for((h + kBandRows - 1) / kBandRows, threads, [&](int band) {
        const int y0 = band * kBandRows, y1 = std::min(h, y0 + kBandRows);
        const std::size_t row_pixels = static_cast<std::size_t>(w);
        fill_rows(y0, y1, row_pixels, c, [&](int y) { return color.row(y).data(); });
        fill_rows(y0, y1, row_pixels, far_depth(depth_mode), [&](int y) { return depth.row(y).data(); });
    });
}

}  // namespace raster
