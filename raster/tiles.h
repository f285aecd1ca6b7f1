// Screen tiles and the bins that sort triangles into them. The framebuffer is cut into 64x64 tiles; each chunk of
// triangles lists, per tile, the triangles that may touch it, in submission order. A tile then walks the chunks in
// order, so every pixel sees the triangles in the order they were submitted whatever thread ran what.
#pragma once

#include "raster/scratch.h"
#include "raster/triangle_setup.h"

#include <cstdint>

namespace raster {

inline constexpr int kTileShift = 6;
inline constexpr int kTileSize = 1 << kTileShift;

struct TileGrid {
    int width = 0, height = 0, columns = 0, rows = 0;
    TileGrid(int w, int h) : width(w), height(h), columns((w + kTileSize - 1) >> kTileShift), rows((h + kTileSize - 1) >> kTileShift) {}
    int count() const { return columns * rows; }
    PixelRect rect(int tile) const {
        const int x = (tile % columns) << kTileShift, y = (tile / columns) << kTileShift;
        return {x, y, std::min(width, x + kTileSize), std::min(height, y + kTileSize)};
    }
};

// The tiles a pixel rect (inside the framebuffer, non-empty) overlaps, as inclusive tile columns and rows.
struct TileSpan {
    std::uint16_t x0, y0, x1, y1;
};
inline TileSpan tile_span(const PixelRect& r) {
    return {static_cast<std::uint16_t>(r.x0 >> kTileShift), static_cast<std::uint16_t>(r.y0 >> kTileShift),
            static_cast<std::uint16_t>((r.x1 - 1) >> kTileShift), static_cast<std::uint16_t>((r.y1 - 1) >> kTileShift)};
}

// One chunk's bins as a counting sort: the items of tile t are index[offset[t]] .. index[offset[t + 1] - 1], in
// submission order.
struct TileBins {
    const std::uint32_t* offset = nullptr;
    const std::uint32_t* index = nullptr;

    std::pair<const std::uint32_t*, const std::uint32_t*> of(int tile) const { return {index + offset[tile], index + offset[tile + 1]}; }
};

inline TileBins bin_items(const TileGrid& grid, const TileSpan* spans, std::size_t count, ScratchBuffer& offsets_buffer,
                          ScratchBuffer& index_buffer) {
    const int tiles = grid.count();
    std::uint32_t* offset = offsets_buffer.reserve<std::uint32_t>(static_cast<std::size_t>(tiles) + 1);
    std::fill(offset, offset + tiles + 1, 0u);
    std::size_t total = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const TileSpan& s = spans[i];
        for (int ty = s.y0; ty <= s.y1; ++ty)
            for (int tx = s.x0; tx <= s.x1; ++tx) ++offset[ty * grid.columns + tx + 1];
        total += std::size_t{s.x1 - s.x0 + 1u} * (s.y1 - s.y0 + 1u);
    }
    for (int t = 0; t < tiles; ++t) offset[t + 1] += offset[t];
    std::uint32_t* index = index_buffer.reserve<std::uint32_t>(total);
    // Fill with a running cursor per tile (the offsets shifted by one), then shift back.
    for (std::size_t i = 0; i < count; ++i) {
        const TileSpan& s = spans[i];
        for (int ty = s.y0; ty <= s.y1; ++ty)
            for (int tx = s.x0; tx <= s.x1; ++tx) index[offset[ty * grid.columns + tx]++] = static_cast<std::uint32_t>(i);
    }
    for (int t = tiles; t > 0; --t) offset[t] = offset[t - 1];
    offset[0] = 0;
    return {offset, index};
}

}  // namespace raster
