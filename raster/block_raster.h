// The half-space rasterizer by 8x8 blocks: each block of a tile is rejected or accepted whole by its corners, and only
// a block that an edge crosses evaluates that edge, for 8 pixels of a row at once. It visits exactly the pixel centres
// rasterize_halfspace visits (the tests hold it to that): same integer edge functions, same fill rule.
#pragma once

#include "raster/lanes.h"
#include "raster/triangle_setup.h"

#include <algorithm>
#include <array>
#include <bit>

namespace raster {

inline constexpr int kBlockSize = 8;
inline int block_floor(int v) { return v & ~(kBlockSize - 1); }  // blocks sit on multiples of 8 (v >= 0)

// E at the centre of pixel (px, py), in 64 bits.
inline std::int64_t edge_at(std::int32_t a, std::int32_t b, std::int64_t c, int px, int py) {
    constexpr std::int64_t half = kSubpixelScale / 2;
    return a * (std::int64_t{px} * kSubpixelScale + half) + b * (std::int64_t{py} * kSubpixelScale + half) + c;
}

// The 8x8 blocks of rect (a tile) that the triangle's bounds meet and that no edge excludes whole:
//   f(bx, block, crossing)  bx: the block's left column (a multiple of 8); block: its pixels inside rect and bounds;
//                           crossing: bit e when edge e crosses it (0: the triangle covers it whole).
// Each edge's value may be moved by an amount in [low[e], high[e]] (multisample_raster.h: the samples' offsets; 0 for
// pixel centres): a block is excluded when the edge fails there for every amount, crossed when it fails for some.
template <int N, class F>
void for_each_block(const TriangleSetup<N>& s, const PixelRect& rect, const std::array<std::int64_t, 3>& low,
                    const std::array<std::int64_t, 3>& high, F&& f) {
    const int x0 = std::max(s.bounds.x0, rect.x0), x1 = std::min(s.bounds.x1, rect.x1);
    const int y0 = std::max(s.bounds.y0, rect.y0), y1 = std::min(s.bounds.y1, rect.y1);
    if (x0 >= x1 || y0 >= y1) return;
    // E is linear: its extremes over a rectangle are at the corners its gradient points to and away from. Of `edges`,
    // the ones that fail somewhere in [cx0, cx1) x [cy0, cy1) (bit e for edge e), or kOutside when one fails all over
    // it. An edge that passes at its lowest corner there passes in every block inside.
    constexpr unsigned kOutside = 1u << 3;
    auto crossing_of = [&](unsigned edges, int cx0, int cy0, int cx1, int cy1) {
        unsigned crossing = 0;
        for (int e = 0; e < 3; ++e) {
            if (!(edges & (1u << e))) continue;
            const std::int32_t a = s.edge_a[e], b = s.edge_b[e];
            const std::int64_t highest = edge_at(a, b, s.edge_c[e], a > 0 ? cx1 - 1 : cx0, b > 0 ? cy1 - 1 : cy0) + high[e];
            if (highest < 0) return kOutside;
            const std::int64_t lowest = edge_at(a, b, s.edge_c[e], a > 0 ? cx0 : cx1 - 1, b > 0 ? cy0 : cy1 - 1) + low[e];
            if (lowest < 0) crossing |= 1u << e;
        }
        return crossing;
    };
    // A large triangle covers most of the tiles it meets whole, or is crossed there by one edge: its blocks then test
    // that edge alone, or none (on the one shaded layer, most of the walk's time went to the blocks' corners). One
    // that meets a few blocks tests them all.
    const bool large = x1 - x0 > 2 * kBlockSize && y1 - y0 > 2 * kBlockSize;
    const unsigned edges = large ? crossing_of(0b111u, x0, y0, x1, y1) : 0b111u;
    if (edges == kOutside) return;
    for (int by = block_floor(y0); by < y1; by += kBlockSize) {
        const int cy0 = std::max(by, y0), cy1 = std::min(by + kBlockSize, y1);
        for (int bx = block_floor(x0); bx < x1; bx += kBlockSize) {
            const int cx0 = std::max(bx, x0), cx1 = std::min(bx + kBlockSize, x1);
            const unsigned crossing = crossing_of(edges, cx0, cy0, cx1, cy1);
            if (crossing != kOutside) f(bx, PixelRect{cx0, cy0, cx1, cy1}, crossing);
        }
    }
}

// A triangle whose bounds span at most 8 columns and 16 rows, its vertices within 18 pixels of each other across and
// down (|a| and |b| are its edges' spans in sub-pixel steps; the bounds alone may be a huge triangle's corner of the
// viewport). Its edges then stay within +-2^26 over 8 pixels of any of its rows: 32-bit lanes hold them.
template <int N>
bool is_small(const TriangleSetup<N>& s) {
    constexpr std::int32_t kSpan = 18 * kSubpixelScale;
    for (int e = 0; e < 3; ++e)
        if (s.edge_a[e] > kSpan || s.edge_a[e] < -kSpan || s.edge_b[e] > kSpan || s.edge_b[e] < -kSpan) return false;
    return s.bounds.x1 - s.bounds.x0 <= kLanes && s.bounds.y1 - s.bounds.y0 <= 2 * kBlockSize;
}

// The rows [y0, y1) of 8 pixels from column x, at most 16 of them, in 32-bit lanes: each edge that `edges` names (bit
// e for edge e) starts at (x, y0) and steps down a row at a time; the others count as passed.
template <int N, class Visit>
void walk_rows(const TriangleSetup<N>& s, unsigned edges, int x, int y0, int y1, unsigned columns, Visit& visit) {
    constexpr int kMaxRows = 2 * kBlockSize;  // a small triangle's box (is_small) or a block
    constexpr std::int32_t step = kSubpixelScale;
    auto start = [&](int k) -> Int8 {
        if (!(edges & (1u << k))) return Int8{};
        return static_cast<std::int32_t>(edge_at(s.edge_a[k], s.edge_b[k], s.edge_c[k], x, y0)) + kLaneIndex * (s.edge_a[k] * step);
    };
    auto down = [&](int k) -> Int8 { return Int8{} + ((edges & (1u << k)) ? s.edge_b[k] * step : 0); };
    Int8 e0 = start(0), e1 = start(1), e2 = start(2);
    const Int8 d0 = down(0), d1 = down(1), d2 = down(2);
    // Every row's mask first, in a loop of its own, then the rows with a pixel: with the fill inlined into the one loop,
    // the edges and the row number lived on the stack across it.
    std::array<std::uint8_t, kMaxRows> masks;
    unsigned rows = 0;  // bit r: row y0 + r has a pixel
    const int count = std::min(y1 - y0, kMaxRows);  // the callers never pass more; the min keeps masks in bounds
    for (int r = 0; r < count; ++r, e0 += d0, e1 += d1, e2 += d2) {
        const unsigned mask = columns & ~sign_bits(e0 | e1 | e2);
        masks[static_cast<std::size_t>(r)] = static_cast<std::uint8_t>(mask);
        rows |= (mask != 0 ? 1u : 0u) << r;
    }
    for (; rows; rows &= rows - 1) {
        const int r = std::countr_zero(rows);
        visit.row(x, y0 + r, masks[static_cast<std::size_t>(r)]);
    }
}

// A small triangle's rows in rect, one vector of 8 pixels a row over its own columns: the block walk would cut each of
// its rows at the blocks' columns (most bunny triangles meet two to six blocks) and test every block's corners.
//   visit.enter_box(box, x)  box: the triangle's pixels inside rect; x: the rows' first column. false skips it.
//   visit.row(x, y, mask)    as rasterize_blocks'.
//   visit.leave()            after the rows.
template <int N, class Visit>
void rasterize_small(const TriangleSetup<N>& s, const PixelRect& box, const PixelRect& rect, Visit& visit) {
    // The box's first column, moved left where the 8 pixels would pass rect's right side: a row never reaches into
    // another tile's pixels, which another thread may be drawing.
    const int x = std::max(rect.x0, std::min(box.x0, rect.x1 - kLanes));
    if (!visit.enter_box(box, x)) return;
    const unsigned columns = first_lanes(box.x1 - x) & ~first_lanes(box.x0 - x);
    walk_rows(s, 0b111u, x, box.y0, box.y1, columns, visit);  // every edge: is_small keeps them all within 32 bits
    visit.leave();
}

// Walks the blocks of rect (a tile, clipped here to the triangle's bounds) that the triangle may cover. For each:
//   visit.enter(block, covered)  block: its pixels inside rect and bounds; covered: no edge crosses it. false skips it.
//   visit.row(x, y, mask)        bit i of mask: pixel (x + i, y) is covered; x is the block's left column (a multiple
//                                of 8), called only for rows with a covered pixel.
//   visit.leave()                after the block's rows.
// A small triangle (is_small) takes rasterize_small's walk instead, whose rows start at any column of rect; a row's 8
// pixels pass rect's right side only where rect is narrower than 8.
template <int N, class Visit>
void rasterize_blocks(const TriangleSetup<N>& s, const PixelRect& rect, Visit& visit) {
    if (is_small(s)) {
        const PixelRect box{std::max(s.bounds.x0, rect.x0), std::max(s.bounds.y0, rect.y0), std::min(s.bounds.x1, rect.x1),
                            std::min(s.bounds.y1, rect.y1)};
        if (!box.empty()) rasterize_small(s, box, rect, visit);
        return;
    }
    for_each_block(s, rect, {}, {}, [&](int bx, const PixelRect& block, unsigned crossing) {
        const int cx0 = block.x0, cx1 = block.x1, cy0 = block.y0, cy1 = block.y1;
        if (!visit.enter(block, crossing == 0)) return;
        const unsigned columns = first_lanes(cx1 - bx) & ~first_lanes(cx0 - bx);
        if (crossing == 0) {
            for (int y = cy0; y < cy1; ++y) visit.row(bx, y, columns);
        } else if (s.narrow) {
            walk_rows(s, crossing, bx, cy0, cy1, columns, visit);  // the crossing edges stay within +-2^31 over it
        } else {
            for (int y = cy0; y < cy1; ++y) {
                unsigned mask = 0;
                for (int i = 0; i < kLanes; ++i) {
                    bool inside = true;
                    for (int k = 0; k < 3; ++k)
                        if (crossing & (1u << k)) inside = inside && edge_at(s.edge_a[k], s.edge_b[k], s.edge_c[k], bx + i, y) >= 0;
                    mask |= (inside ? 1u : 0u) << i;
                }
                mask &= columns;
                if (mask) visit.row(bx, y, mask);
            }
        }
        visit.leave();
    });
}

}  // namespace raster
