#include "raster/framebuffer.h"

#include "raster/parallel.h"

#include <algorithm>
#include <cstring>

namespace raster {

void Framebuffer::clear(const Color& background, int threads, DepthMode depth_mode) {
    const int w = width(), h = height();
    if (w == 0 || h == 0) return;
    const Rgba8 c = to_rgba8(background);
    constexpr int kBandRows = 16;
    parallel_for((h + kBandRows - 1) / kBandRows, threads, [&](int band) {
        const int y0 = band * kBandRows, y1 = std::min(h, y0 + kBandRows);
        // One row pixel by pixel, then copies of it: memcpy stores whole vectors, where a loop over 4-byte pixels
        // stores them byte by byte.
        std::fill(color.row(y0).begin(), color.row(y0).end(), c);
        std::fill(depth.row(y0).begin(), depth.row(y0).end(), far_depth(depth_mode));
        for (int y = y0 + 1; y < y1; ++y) {
            std::memcpy(static_cast<void*>(color.row(y).data()), color.row(y0).data(), sizeof(Rgba8) * static_cast<std::size_t>(w));
            std::memcpy(depth.row(y).data(), depth.row(y0).data(), sizeof(float) * static_cast<std::size_t>(w));
        }
    });
}

}  // namespace raster
