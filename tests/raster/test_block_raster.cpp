// The block rasterizer (8x8 blocks, whole-block accept and reject, 32-bit lanes) against the plain pixel walk: the
// very same pixel centres for every tile, on random triangles from sub-pixel to far larger than the screen. The
// multisample one against the block rasterizer run once per sample: the very same samples.
#include "raster/block_raster.h"
#include "raster/halfspace.h"
#include "raster/multisample_raster.h"
#include "raster/tiles.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace {

using Pixels = std::set<std::pair<int, int>>;

struct Collect {
    Pixels pixels;
    int blocks_covered = 0;
    int small = 0;  // triangles walked by rasterize_small
    bool in_box = false;
    int box_x = 0;
    bool enter(const raster::PixelRect&, bool covered) {
        blocks_covered += covered;
        in_box = false;
        return true;
    }
    bool enter_box(const raster::PixelRect& box, int x) {
        EXPECT_LE(x, box.x0);
        EXPECT_LE(box.x1, x + raster::kLanes);
        ++small;
        in_box = true;
        box_x = x;
        return true;
    }
    void row(int x, int y, unsigned mask) {
        if (in_box) EXPECT_EQ(x, box_x);
        else EXPECT_EQ(x % raster::kBlockSize, 0);
        for (int i = 0; i < raster::kLanes; ++i)
            if (mask & (1u << i)) {
                EXPECT_TRUE(pixels.insert({x + i, y}).second) << "pixel visited twice";
            }
    }
    void leave() {}
};

// Sets up a triangle, turned clockwise on screen as the pipeline hands it over; false when it covers nothing.
bool set_up(std::array<raster::WindowVertex, 3> w, const raster::PixelRect& viewport, raster::TriangleSetup<0>& s) {
    std::array<std::int64_t, 3> X, Y;
    for (int i = 0; i < 3; ++i) { X[i] = raster::snap(w[i].x); Y[i] = raster::snap(w[i].y); }
    if (raster::doubled_area(X, Y) < 0) std::swap(w[1], w[2]);
    return raster::setup_triangle<0>(w, {}, viewport, s);
}

// Returns how many tiles took rasterize_small's walk.
int expect_same_pixels(const raster::TriangleSetup<0>& s, const raster::TileGrid& grid, bool& any_covered_block) {
    int small = 0;
    for (int t = 0; t < grid.count(); ++t) {
        const raster::PixelRect tile = grid.rect(t);
        Pixels want;
        raster::rasterize_halfspace(s, tile, [&](int x, int y, float, float) { want.insert({x, y}); });
        Collect got;
        raster::rasterize_blocks(s, tile, got);
        EXPECT_EQ(got.pixels, want) << "tile " << t;
        any_covered_block = any_covered_block || got.blocks_covered > 0;
        small += got.small;
    }
    return small;
}

TEST(BlockRaster, SamePixelsAsThePixelWalkOnRandomTriangles) {
    const raster::PixelRect viewport{0, 0, 301, 203};  // tiles and blocks cut at odd places
    const raster::TileGrid grid(viewport.x1, viewport.y1);
    std::mt19937 rng(7);
    int drawn = 0, wide = 0, small = 0;
    bool any_covered_block = false;
    for (int n = 0; n < 600; ++n) {
        // Scales from a pixel to 40x the screen: the large ones take the 64-bit path (TriangleSetup::narrow).
        const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-0.5, 4.1)(rng));
        std::uniform_real_distribution<double> centre(-20.0, 320.0), offset(-scale, scale);
        const double cx = centre(rng), cy = centre(rng);
        std::array<raster::WindowVertex, 3> w;
        for (auto& v : w) v = {cx + offset(rng), cy + offset(rng), 0.5f, 1.0f};
        if (n % 5 == 0) w[1].y = w[0].y;  // a horizontal edge: the fill rule's other case
        if (n % 7 == 0) { w[0].x = std::round(w[0].x) + 0.5; w[1].x = w[0].x; }  // a vertical edge through centres
        raster::TriangleSetup<0> s;
        if (!set_up(w, viewport, s)) continue;
        ++drawn;
        wide += !s.narrow;
        small += expect_same_pixels(s, grid, any_covered_block);
        if (HasFailure()) return;
    }
    EXPECT_GT(drawn, 300);
    EXPECT_GT(wide, 20);    // the 64-bit path ran
    EXPECT_GT(small, 40);   // and the small triangles' walk
    EXPECT_TRUE(any_covered_block);
}

// A frame narrower than a row of lanes, and huge triangles whose bounds there are as small as a small triangle's:
// their edges take the block walk's 64-bit or per-edge steps, the small ones rows that pass the frame's right side.
TEST(BlockRaster, SamePixelsInAFrameNarrowerThanEightPixels) {
    const raster::PixelRect viewport{0, 0, 6, 5};
    const raster::TileGrid grid(viewport.x1, viewport.y1);
    std::mt19937 rng(5);
    int drawn = 0, small = 0;
    bool any_covered_block = false;
    for (int n = 0; n < 400; ++n) {
        const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-0.5, 5.0)(rng));
        std::uniform_real_distribution<double> centre(-4.0, 10.0), offset(-scale, scale);
        const double cx = centre(rng), cy = centre(rng);
        std::array<raster::WindowVertex, 3> w;
        for (auto& v : w) v = {cx + offset(rng), cy + offset(rng), 0.5f, 1.0f};
        raster::TriangleSetup<0> s;
        if (!set_up(w, viewport, s)) continue;
        ++drawn;
        small += expect_same_pixels(s, grid, any_covered_block);
        if (HasFailure()) return;
    }
    EXPECT_GT(drawn, 100);
    EXPECT_GT(small, 20);
    EXPECT_LT(small, drawn - 20);  // the huge ones walked by blocks
}

// (x, y, sample) triples.
using Samples = std::set<std::tuple<int, int, int>>;

struct CollectSamples {
    int count = 0;
    Samples samples;
    int blocks_covered = 0;
    bool enter(const raster::PixelRect&, bool covered) {
        blocks_covered += covered;
        return true;
    }
    void row(int x, int y, const raster::SampleRowMasks& m) {
        EXPECT_EQ(x % raster::kBlockSize, 0);
        for (int k = 0; k < count; ++k)
            for (int i = 0; i < raster::kLanes; ++i) {
                const std::int32_t lane = m.inside[static_cast<std::size_t>(k)][i];
                EXPECT_TRUE(lane == 0 || lane == -1) << "a lane of a mask is all ones or none, so sign_bits and select read it alike";
                if (lane != 0) {
                    EXPECT_TRUE(samples.insert({x + i, y, k}).second) << "sample visited twice";
                }
            }
    }
    void leave() {}
};

TEST(SampleBlockRaster, SameSamplesAsTheBlockRasterizerAtEachSample) {
    const raster::PixelRect viewport{0, 0, 301, 203};
    const raster::TileGrid grid(viewport.x1, viewport.y1);
    std::mt19937 rng(11);
    int drawn = 0, wide = 0;
    bool any_covered_block = false;
    for (int n = 0; n < 300; ++n) {
        const int count = 2 << (n % 4);  // 2, 4, 8, 16
        const raster::SamplePattern& pattern = raster::standard_pattern(count);
        const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-0.5, 4.1)(rng));
        std::uniform_real_distribution<double> centre(-20.0, 320.0), offset(-scale, scale);
        const double cx = centre(rng), cy = centre(rng);
        std::array<raster::WindowVertex, 3> w;
        for (auto& v : w) v = {cx + offset(rng), cy + offset(rng), 0.5f, 1.0f};
        if (n % 5 == 0) w[1].y = w[0].y;
        std::array<std::int64_t, 3> X, Y;
        for (int i = 0; i < 3; ++i) { X[i] = raster::snap(w[i].x); Y[i] = raster::snap(w[i].y); }
        if (raster::doubled_area(X, Y) < 0) std::swap(w[1], w[2]);
        raster::TriangleSetup<0> s;
        if (!raster::setup_triangle<0>(w, {}, viewport, s, true)) continue;
        ++drawn;
        wide += !s.narrow;
        const raster::SampleEdgeOffsets offsets = raster::sample_edge_offsets(s, pattern);
        for (int t = 0; t < grid.count(); ++t) {
            const raster::PixelRect tile = grid.rect(t);
            Samples want;
            for (int k = 0; k < count; ++k) {
                Collect one;
                raster::rasterize_blocks(raster::setup_at_sample(s, pattern, k), tile, one);
                for (const auto& [x, y] : one.pixels) want.insert({x, y, k});
            }
            CollectSamples got;
            got.count = count;
            raster::rasterize_sample_blocks(s, offsets, tile, got);
            ASSERT_EQ(got.samples, want) << "triangle " << n << ", tile " << t << ", " << count << " samples";
            any_covered_block = any_covered_block || got.blocks_covered > 0;
        }
    }
    EXPECT_GT(drawn, 150);
    EXPECT_GT(wide, 10);  // the 64-bit path ran
    EXPECT_TRUE(any_covered_block);
}

TEST(BlockRaster, SharedEdgesCoverEachPixelOnce) {
    // A fan of triangles around one centre: every pixel of their union belongs to exactly one of them.
    const raster::PixelRect viewport{0, 0, 160, 128};
    const raster::TileGrid grid(viewport.x1, viewport.y1);
    const double cx = 80.3, cy = 63.7;
    std::map<std::pair<int, int>, int> count;
    constexpr int kSlices = 13;
    for (int k = 0; k < kSlices; ++k) {
        const double a0 = 2 * 3.14159265358979 * k / kSlices, a1 = 2 * 3.14159265358979 * (k + 1) / kSlices;
        std::array<raster::WindowVertex, 3> w = {raster::WindowVertex{cx, cy, 0.5f, 1.0f},
                                                  {cx + 70 * std::cos(a0), cy + 60 * std::sin(a0), 0.5f, 1.0f},
                                                  {cx + 70 * std::cos(a1), cy + 60 * std::sin(a1), 0.5f, 1.0f}};
        raster::TriangleSetup<0> s;
        if (!set_up(w, viewport, s)) continue;
        for (int t = 0; t < grid.count(); ++t) {
            Collect got;
            raster::rasterize_blocks(s, grid.rect(t), got);
            for (const auto& p : got.pixels) ++count[p];
        }
    }
    EXPECT_GT(count.size(), 10000u);
    for (const auto& [p, c] : count) ASSERT_EQ(c, 1) << "pixel " << p.first << "," << p.second;
}

}  // namespace
