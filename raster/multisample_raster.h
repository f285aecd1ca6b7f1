// The block rasterizer of block_raster.h over every sample of a pixel at once: one walk over a tile's 8x8 blocks, and
// each row gives one coverage mask per sample. A sample's edge function is the pixel centre's plus a constant,
// a dx + b dy, exact in the integers (multisample.h), so a sample costs three adds and a sign test per row of 8
// pixels, not a walk of its own. It covers exactly the samples that rasterize_blocks covers on setup_at_sample.
#pragma once

#include "raster/block_raster.h"
#include "raster/multisample.h"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>

namespace raster {

// Where each sample's edge functions stand from the pixel centre's: E_s(P) = E(P) + offset[e][s], for s < count.
// Found for each triangle in each tile it reaches, so nothing past count is written: zeroing all 16 samples' worth,
// here and in the walk's 32-bit copy, was 2% of the 4-sample bunny's tile function (perf).
struct SampleEdgeOffsets {
    int count = 1;
    std::array<std::array<std::int64_t, kMaxSamples>, 3> offset;
    std::array<std::int64_t, 3> low, high;  // the least and the greatest offset of each edge over the samples
};

template <int N>
SampleEdgeOffsets sample_edge_offsets(const TriangleSetup<N>& s, const SamplePattern& pattern) {
    SampleEdgeOffsets r;
    r.count = pattern.count;
    for (int e = 0; e < 3; ++e) {
        std::int64_t low = std::numeric_limits<std::int64_t>::max(), high = std::numeric_limits<std::int64_t>::min();
        for (int k = 0; k < pattern.count; ++k) {
            const glm::ivec2 d = subpixel_offset(pattern, k);
            const std::int64_t o = std::int64_t{s.edge_a[e]} * d.x + std::int64_t{s.edge_b[e]} * d.y;
            r.offset[e][k] = o;
            low = std::min(low, o);
            high = std::max(high, o);
        }
        r.low[e] = low;
        r.high[e] = high;
    }
    return r;
}

// Lane i of inside[s] is all ones when sample s of pixel (x + i, y) is covered, as a comparison gives: the fill
// tests and writes each sample's depth in lanes from it, with no mask to turn into lanes and back.
struct SampleRowMasks {
    std::array<Int8, kMaxSamples> inside;
};

// As rasterize_blocks, with visit.row(x, y, const SampleRowMasks&) called for the rows with a sample covered; a block
// is `covered` when every sample of every pixel in it is.
template <int N, class Visit>
void rasterize_sample_blocks(const TriangleSetup<N>& s, const SampleEdgeOffsets& samples, const PixelRect& rect, Visit& visit) {
    constexpr std::int32_t step = kSubpixelScale;
    const int n = samples.count;
    SampleRowMasks row;
    std::array<SampleRowMasks, kBlockSize> rows;  // a crossed block's, each row's written before any is visited
    // Each sample's offset over the least one, >= 0 and below 2^28 when narrow: an edge that does not cross a block
    // starts at 0 there and stays >= 0 with it.
    std::array<std::array<std::int32_t, kMaxSamples>, 3> offset;  // set and read when narrow, the first n of each
    if (s.narrow)
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < n; ++i) offset[k][i] = static_cast<std::int32_t>(samples.offset[k][i] - samples.low[k]);
    for_each_block(s, rect, samples.low, samples.high, [&](int bx, const PixelRect& block, unsigned crossing) {
        const int cx0 = block.x0, cx1 = block.x1, cy0 = block.y0, cy1 = block.y1;
        if (!visit.enter(block, crossing == 0)) return;
        const unsigned columns = first_lanes(cx1 - bx) & ~first_lanes(cx0 - bx);
        const Int8 column_lanes = lanes_of(columns);
        if (crossing == 0) {
            std::fill(row.inside.begin(), row.inside.begin() + n, column_lanes);
            for (int y = cy0; y < cy1; ++y) visit.row(bx, y, row);
        } else if (s.narrow) {
            // An edge crossing the block spans less than 2^31 over its pixels and samples (TriangleSetup::narrow) and
            // takes both signs there: 32-bit lanes hold it. Each starts at its least sample so no sum leaves that range.
            auto start = [&](int k) -> Int8 {
                if (!(crossing & (1u << k))) return Int8{};
                const std::int64_t e = edge_at(s.edge_a[k], s.edge_b[k], s.edge_c[k], bx, cy0) + samples.low[k];
                return static_cast<std::int32_t>(e) + kLaneIndex * (s.edge_a[k] * step);
            };
            auto down = [&](int k) -> Int8 { return Int8{} + ((crossing & (1u << k)) ? s.edge_b[k] * step : 0); };
            Int8 e0 = start(0), e1 = start(1), e2 = start(2);
            const Int8 d0 = down(0), d1 = down(1), d2 = down(2);
            // Every row's masks first, then the rows with a sample covered, as walk_rows does.
            unsigned covered_rows = 0;  // bit r: row cy0 + r
            for (int r = 0; r < cy1 - cy0; ++r, e0 += d0, e1 += d1, e2 += d2) {
                Int8 any{};
                SampleRowMasks& masks = rows[static_cast<std::size_t>(r)];
                for (int i = 0; i < n; ++i) {
                    masks.inside[i] = column_lanes & (((e0 + offset[0][i]) | (e1 + offset[1][i]) | (e2 + offset[2][i])) >= 0);
                    any |= masks.inside[i];
                }
                covered_rows |= (sign_bits(any) != 0 ? 1u : 0u) << r;
            }
            for (; covered_rows; covered_rows &= covered_rows - 1) {
                const int r = std::countr_zero(covered_rows);
                visit.row(bx, cy0 + r, rows[static_cast<std::size_t>(r)]);
            }
        } else {
            for (int y = cy0; y < cy1; ++y) {
                unsigned any = 0;
                for (int i = 0; i < n; ++i) {
                    unsigned mask = 0;
                    for (int lane = 0; lane < kLanes; ++lane) {
                        bool inside = true;
                        for (int k = 0; k < 3; ++k)
                            if (crossing & (1u << k))
                                inside = inside && edge_at(s.edge_a[k], s.edge_b[k], s.edge_c[k], bx + lane, y) + samples.offset[k][i] >= 0;
                        mask |= (inside ? 1u : 0u) << lane;
                    }
                    mask &= columns;
                    row.inside[i] = lanes_of(mask);
                    any |= mask;
                }
                if (any) visit.row(bx, y, row);
            }
        }
        visit.leave();
    });
}

}  // namespace raster
