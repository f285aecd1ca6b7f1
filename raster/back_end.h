// The back end of a draw, for one tile: the tile's triangles, chunk by chunk in submission order, rasterized, depth
// tested and shaded; then their wireframe edges. A tile owns its pixels, so tiles run on any thread in any order.
#pragma once

#include "raster/block_raster.h"
#include "raster/framebuffer.h"
#include "raster/front_end.h"
#include "raster/multisample.h"
#include "raster/multisample_raster.h"
#include "raster/scanline_raster.h"
#include "raster/triangle_edges.h"

#include <bit>
#include <cstring>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

namespace raster::detail {

// d(P / Q) = (dP - (P / Q) dQ) / Q for a perspective-correct varying P / Q, P = v / w and Q = 1 / w both planar.
template <class V, int N>
Derivatives<V> varying_derivatives(const std::array<Plane, N>& v_planes, const Plane& inv_w, const FloatArray<V>& value, float w,
                                   bool perspective) {
    FloatArray<V> dx, dy;
    for (int k = 0; k < N; ++k) {
        dx[k] = perspective ? (v_planes[k].dx - value[k] * inv_w.dx) * w : v_planes[k].dx;
        dy[k] = perspective ? (v_planes[k].dy - value[k] * inv_w.dy) * w : v_planes[k].dy;
    }
    return {from_floats<V>(dx), from_floats<V>(dy)};
}

// The colour write of one fragment: replace, or count one more layer (the overdraw view).
template <class S>
void write_color(Rgba8& dst, const glm::vec3& c) {
    if constexpr (color_write_of<S>() == ColorWrite::CountInRed) {
        if (dst.r < 255) ++dst.r;
    } else {
        dst = to_rgba8(c);
    }
}

// Depth test, fragment stage and colour write of one fragment.
template <class S, class Sw>
bool shade_and_write(const S& shader, Sw sw, Framebuffer& fb, int x, int y, float z, const typename S::Varyings& v, bool front,
                     const typename FaceOf<S>::type& face, const Derivatives<typename S::Varyings>* d) {
    float& stored = fb.depth.row(y)[static_cast<std::size_t>(x)];
    if (sw.depth && !(z < stored)) return false;
    write_color<S>(fb.color.row(y)[static_cast<std::size_t>(x)], shade_fragment(shader, v, FragmentInput{x, y, z, front}, face, d));
    if (sw.depth) stored = z;
    return true;
}

// A triangle's planes at 8 pixels of one column offset ox (Plane::along_column), which the rows of a block share: a
// row then adds only dy oy to each, and each value is still Plane::at's, bit for bit. The varyings' are found when
// a row of the column first needs them, so a hidden block never interpolates them.
template <int N>
struct ColumnPlanes {
    Float8 ox{}, z{}, inv_w{};
    std::array<Float8, N> v{};
    bool varyings = false;

    template <class Tri>
    void start(const Tri& s, Float8 column_ox) {
        ox = column_ox;
        z = s.z.along_column(ox);
        varyings = false;
    }
    template <class Tri>
    const ColumnPlanes& with_varyings(const Tri& s) {
        if (!varyings) {
            inv_w = s.inv_w.along_column(ox);
            for (int k = 0; k < N; ++k) v[k] = s.v[k].along_column(ox);
            varyings = true;
        }
        return *this;
    }
};

// The varyings of 8 fragments of one triangle, at offsets oy (one or per lane) down the columns of c from its bounds'
// first pixel; w is each one's clip w (1 for affine varyings). One function for every caller, so a fragment's
// varyings are the same bits however it reaches the fragment stage.
template <class S, class Sw, class Tri, class Y>
std::array<Float8, kFloatCount<typename S::Varyings>> varying_lanes8(Sw sw, const Tri& s, const ColumnPlanes<kFloatCount<typename S::Varyings>>& c,
                                                                     Y oy, Float8& w) {
    constexpr int N = kFloatCount<typename S::Varyings>;
    std::array<Float8, N> f;
    w = Float8{} + 1.0f;
    if (sw.perspective && N > 0) {
        w = 1.0f / s.inv_w.along_row(c.inv_w, oy);
        for (int k = 0; k < N; ++k) f[k] = s.v[k].along_row(c.v[k], oy) * w;
    } else {
        for (int k = 0; k < N; ++k) f[k] = s.v[k].along_row(c.v[k], oy);
    }
    return f;
}

// The fragment stage on 8 fragments of one triangle at once, their varyings f interpolated (varying_lanes8, with its
// w): their colours as RGBA8 words.
template <class S, class Sw, class Item>
Int8 shade_varyings8(const S& shader, Sw sw, const Item& item, const std::array<Float8, kFloatCount<typename S::Varyings>>& f, Float8 w,
                     Float8 z) {
    constexpr int N = kFloatCount<typename S::Varyings>;
    const auto& s = item.tri;
    LaneVaryings<S> v;
    if constexpr (N > 0) std::memcpy(&v, f.data(), sizeof v);
    const FragmentOf<Float8> fragment{z, s.front_facing};
    if constexpr (WantsDerivatives<S>) {
        // varying_derivatives, lane by lane.
        std::array<Float8, N> dx, dy;
        for (int k = 0; k < N; ++k) {
            dx[k] = sw.perspective ? (s.v[k].dx - f[k] * s.inv_w.dx) * w : Float8{} + s.v[k].dx;
            dy[k] = sw.perspective ? (s.v[k].dy - f[k] * s.inv_w.dy) * w : Float8{} + s.v[k].dy;
        }
        Derivatives<LaneVaryings<S>> d;
        std::memcpy(&d.ddx, dx.data(), sizeof d.ddx);
        std::memcpy(&d.ddy, dy.data(), sizeof d.ddy);
        return to_rgba8_words(shade_lanes(shader, v, fragment, item.face, &d));
    } else {
        return to_rgba8_words(shade_lanes(shader, v, fragment, item.face));
    }
}

// The fragment stage on 8 fragments (px, py) of one triangle at once, anywhere in its bounds.
template <class S, class Sw, class Item>
Int8 shade_lanes8(const S& shader, Sw sw, const Item& item, Int8 px, Int8 py, Float8 z) {
    const auto& s = item.tri;
    ColumnPlanes<kFloatCount<typename S::Varyings>> column;
    column.ox = to_float8(px - s.bounds.x0);
    Float8 w;
    const auto f = varying_lanes8<S>(sw, s, column.with_varyings(s), to_float8(py - s.bounds.y0), w);
    return shade_varyings8(shader, sw, item, f, w, z);
}

// The fragment stage on one fragment, for shaders without lanes.
template <class S, class Sw, class Item>
glm::vec3 shade_pixel(const S& shader, Sw sw, const Item& item, int x, int y, float z) {
    using V = typename S::Varyings;
    constexpr int N = kFloatCount<V>;
    const auto& s = item.tri;
    const float ox = static_cast<float>(x - s.bounds.x0), oy = static_cast<float>(y - s.bounds.y0);
    FloatArray<V> f;
    float w = 1.0f;
    if (sw.perspective && N > 0) {
        w = 1.0f / s.inv_w.at(ox, oy);
        for (int k = 0; k < N; ++k) f[k] = s.v[k].at(ox, oy) * w;
    } else {
        for (int k = 0; k < N; ++k) f[k] = s.v[k].at(ox, oy);
    }
    const FragmentInput in{x, y, z, s.front_facing};
    if constexpr (WantsDerivatives<S>) {
        const Derivatives<V> d = varying_derivatives<V, N>(s.v, s.inv_w, f, w, sw.perspective);
        return shade_fragment(shader, from_floats<V>(f), in, item.face, &d);
    } else {
        return shade_fragment(shader, from_floats<V>(f), in, item.face, nullptr);
    }
}

// Fragments that passed the depth test and wait for the fragment stage: it runs on full batches of 8, however a
// triangle's pixels fall in rows and blocks (a small triangle fills few lanes of any one row). With multisampling,
// each fragment carries the samples it won.
struct PendingFragments {
    alignas(32) std::int32_t x[kLanes], y[kLanes];
    alignas(32) float z[kLanes];
    std::uint16_t samples[kLanes];
    int count = 0;

    bool push(int px, int py, float pz, std::uint16_t won = 0) {
        x[count] = px;
        y[count] = py;
        z[count] = pz;
        samples[count] = won;
        return ++count == kLanes;
    }
    // Idle lanes repeat the first fragment, so that they compute nothing unusual; they are not written.
    void fill_idle_lanes() {
        for (int i = count; i < kLanes; ++i) {
            x[i] = x[0];
            y[i] = y[0];
            z[i] = z[0];
        }
    }
    Int8 lanes_x() const { return load_lanes<Int8>(x); }
    Int8 lanes_y() const { return load_lanes<Int8>(y); }
    Float8 lanes_z() const { return load_lanes<Float8>(z); }

private:
    template <class L, class T>
    static L load_lanes(const T* p) {
        L v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
};

// Fragments that passed the depth test, their varyings already interpolated, waiting for a batch of 8. A batch may
// hold the fragments of several triangles, so that small triangles fill whole batches instead of a part-empty one
// each: for shaders that get nothing else of a triangle (no face, no derivatives), and one facing per batch.
// With multisampling, each fragment carries the samples it won (kSampleMasks).
// Each attribute is two whole vectors: the batch filling ([0]) and the one after it ([1]). They are only ever written
// and read whole: a load that spans narrower or unaligned stores waits for them to retire (no store-to-load
// forwarding), and the batch's loads right after a row's stores stalled so.
template <int N, bool kSampleMasks = false>
struct FragmentQueue {
    Int8 x[2]{}, y[2]{};
    Float8 z[2]{};
    Float8 v[N > 0 ? N : 1][2]{};
    Int8 samples[kSampleMasks ? 2 : 1]{};
    int count = 0;  // below kLanes between rows: a full batch is shaded at once
    int older = 0;  // how many of the first fragments are of triangles before the current one
    bool front_facing = true;

    // The lanes of `pass`, packed after those waiting: packed (compact) and turned by `count` lanes, so that lanes
    // count.. of the filling batch take the first of them and lanes 0.. of the next the rest.
    void append(unsigned pass, Int8 px, Int8 py, Float8 pz, const std::array<Float8, N>& f, Int8 won = Int8{}) {
        Int8 packed;
        std::memcpy(&packed, kCompactIndex[pass].data(), sizeof packed);
        const Int8 index = permute(packed, (kLaneIndex - count) & (kLanes - 1));
        const Int8 waiting = kLaneIndex < count;
        if constexpr (kSampleMasks) put(samples, won, index, waiting);
        put(x, px, index, waiting);
        put(y, py, index, waiting);
        put(z, pz, index, waiting);
        for (int k = 0; k < N; ++k) put(v[k], f[k], index, waiting);
        count += std::popcount(pass);
    }
    // Idle lanes, past `count`, repeat the first fragment, so that they compute nothing unusual; they are not written.
    void fill_idle_lanes() {
        const Int8 idle = kLaneIndex >= count;
        x[0] = select(idle, Int8{} + x[0][0], x[0]);
        y[0] = select(idle, Int8{} + y[0][0], y[0]);
        z[0] = select(idle, Float8{} + z[0][0], z[0]);
        for (int k = 0; k < N; ++k) v[k][0] = select(idle, Float8{} + v[k][0][0], v[k][0]);
    }
    // After the first batch is shaded: the next one moves to the front.
    void drop_batch() {
        count = std::max(0, count - kLanes);
        older = std::max(0, older - kLanes);
        x[0] = x[1];
        y[0] = y[1];
        z[0] = z[1];
        for (int k = 0; k < N; ++k) v[k][0] = v[k][1];
        if constexpr (kSampleMasks) samples[0] = samples[1];
    }

private:
    template <class L>
    static void put(L (&lanes)[2], L row, Int8 index, Int8 waiting) {
        const L turned = permute(row, index);
        lanes[0] = select(waiting, lanes[0], turned);
        lanes[1] = turned;
    }
};

// The fragment stage on a queue's first 8 fragments: their colours as RGBA8 words, lane i for fragment i.
template <class S, class Queue>
Int8 shade_first_batch(const S& shader, Queue& queue) {
    constexpr int N = kFloatCount<typename S::Varyings>;
    if (queue.count < kLanes) queue.fill_idle_lanes();
    LaneVaryings<S> v;
    if constexpr (N > 0) {
        std::array<Float8, N> f;
        for (int k = 0; k < N; ++k) f[k] = queue.v[k][0];
        std::memcpy(&v, f.data(), sizeof v);
    }
    return to_rgba8_words(shade_lanes(shader, v, FragmentOf<Float8>{queue.z[0], queue.front_facing}, typename FaceOf<S>::type{}));
}

// Queues a row's pixels that passed (`pass`, at x .. x + 7 of row y) for a fill that batches across triangles
// (TileFill, MultisampleFill): what waits is shaded first when the facing changes, and a batch once 8 wait. `won`: each
// pixel's samples, with multisampling.
// f: the row's varyings (varying_lanes8).
template <class Fill, class Varyings>
void queue_row(Fill& fill, unsigned pass, int x, int y, const Varyings& f, Float8 z, Int8 won = Int8{}) {
    auto& queue = fill.queue;
    const bool front = fill.item->tri.front_facing;
    if (queue.count > 0 && queue.front_facing != front) fill.flush();
    queue.front_facing = front;
    queue.append(pass, Int8{} + x + kLaneIndex, Int8{} + y, z, f, won);
    if (queue.count >= kLanes) fill.shade_queued();
}

// Writes the lanes of z that `pass` selects to a depth row, of whose 8 places the first `lanes` are in the frame.
inline void store_depth_lanes(float* depth, Float8 z, unsigned pass, int lanes) {
    if (lanes < kLanes) {
        for (unsigned m = pass; m; m &= m - 1) depth[std::countr_zero(m)] = z[std::countr_zero(m)];
    } else if (pass == 0xffu) {
        std::memcpy(depth, &z, sizeof z);
    } else {
        store_selected(depth, z, pass);
    }
}

// The farthest depth stored in each 8x8 block of a tile, or kUnknown until a triangle asks. Depth only ever
// decreases under the less-than test, so a value once read stays an upper bound for the rest of the draw: a triangle
// whose nearest point in a block is behind it is skipped there whole.
struct CoarseDepth {
    static constexpr int kBlocks = kTileSize / kBlockSize;
    static constexpr float kUnknown = -std::numeric_limits<float>::infinity();
    std::array<float, kBlocks * kBlocks> zmax;
    // bound: a depth the tile's stored ones are known not to exceed (RenderTarget::depth_bound), else read as asked.
    explicit CoarseDepth(std::optional<float> bound = std::nullopt) { zmax.fill(bound.value_or(kUnknown)); }
};

// The coarse-depth bookkeeping of a walk over one tile's blocks, shared by the passes that test depth.
struct CoarseDepthWalk {
    CoarseDepthWalk(const PlaneView& f, const PixelRect& t, CoarseDepth& c) : fb(f), tile(t), coarse(c) {}
    PlaneView fb;
    const PixelRect& tile;
    CoarseDepth& coarse;
    // The block being walked: its coarse-depth slot, whether it is covered whole, and what it wrote.
    int slot = 0;
    bool whole = false;
    int written = 0;
    Float8 written_max{};  // lane by lane, across the block's rows

    // The coarse depth of the block that holds pixel (px, py), read from the depth buffer the first time.
    float& block_zmax(int px, int py) {
        slot = ((py - tile.y0) / kBlockSize) * CoarseDepth::kBlocks + (px - tile.x0) / kBlockSize;
        float& zmax = coarse.zmax[static_cast<std::size_t>(slot)];
        if (zmax == CoarseDepth::kUnknown) {
            const int x0 = block_floor(px), y0 = block_floor(py);
            const int x1 = std::min(x0 + kBlockSize, fb.width), y1 = std::min(y0 + kBlockSize, fb.height);
            // Lane-wise max over the rows, then across the lanes. NaN is never passed: leaving it out keeps the bound.
            Float8 m = Float8{} - std::numeric_limits<float>::infinity();
            for (int y = y0; y < y1; ++y) {
                const float* row = fb.depth_at(x0, y);
                const Float8 v = x1 - x0 == kLanes ? load8(row) : load_partial8(row, x1 - x0, -std::numeric_limits<float>::infinity());
                m = select(m < v, v, m);
            }
            float r = m[0];
            for (int i = 1; i < kLanes; ++i) r = std::max(r, m[i]);
            zmax = r;
        }
        return zmax;
    }

    // false when the triangle's nearest point over block b is behind everything stored there.
    template <int N>
    bool enter_block(const TriangleSetup<N>& s, const PixelRect& b, bool covered) {
        return enter_block(s.z, s.bounds, b, covered);
    }
    // z: the triangle's depth plane (moved to a sample, with multisampling), anchored at bounds' first pixel.
    bool enter_block(const DepthPlane& z, const PixelRect& bounds, const PixelRect& b, bool covered) {
        if (behind(z, bounds, b, block_zmax(b.x0, b.y0))) return false;
        const int x0 = block_floor(b.x0), y0 = block_floor(b.y0);
        whole = covered && b.x0 == x0 && b.y0 == y0 && b.x1 == std::min(x0 + kBlockSize, fb.width) &&
                b.y1 == std::min(y0 + kBlockSize, fb.height);
        written = 0;
        written_max = Float8{} - std::numeric_limits<float>::infinity();
        return true;
    }

    // As enter_block, for a small triangle's box (rasterize_small), against the blocks it meets (one to six). Such a
    // box never covers a block whole, so it leaves the blocks' bounds as they are.
    bool enter_box(const DepthPlane& z, const PixelRect& bounds, const PixelRect& box) {
        float zmax = -std::numeric_limits<float>::infinity();
        for (int y = block_floor(box.y0); y < box.y1; y += kBlockSize)
            for (int x = block_floor(box.x0); x < box.x1; x += kBlockSize) zmax = std::max(zmax, block_zmax(x, y));
        whole = false;
        return !behind(z, bounds, box, zmax);
    }

    // Whether the plane's nearest point over rect b, less a margin for the float rounding of each pixel's value, is at
    // or behind zmax.
    static bool behind(const DepthPlane& z, const PixelRect& bounds, const PixelRect& b, float zmax) {
        const float ox0 = static_cast<float>(b.x0 - bounds.x0), ox1 = static_cast<float>(b.x1 - 1 - bounds.x0);
        const float oy0 = static_cast<float>(b.y0 - bounds.y0), oy1 = static_cast<float>(b.y1 - 1 - bounds.y0);
        const float zmin = z.f0 + std::min(z.dx * ox0, z.dx * ox1) + std::min(z.dy * oy0, z.dy * oy1);
        const float magnitude = std::abs(z.f0) + std::abs(z.dx) * std::max(ox0, ox1) + std::abs(z.dy) * std::max(oy0, oy1);
        return zmin - 1e-6f * magnitude >= zmax;
    }

    void note_written(unsigned pass, Float8 z) {
        if (!whole) return;  // only a block covered whole can learn its new depth bound
        add_written(std::popcount(pass), lanes_of(pass), z);
    }
    // pass: all ones in the lanes written, as a comparison gives. Counted with a movmskps: a count kept in lanes made
    // the one-sample bunny 2 to 4% slower.
    void note_written(Int8 pass, Float8 z) {
        if (!whole) return;
        add_written(std::popcount(sign_bits(pass)), pass, z);
    }

    void leave_block() {
        // Covered whole and every pixel written: the block's depth is now exactly what this triangle wrote.
        if (whole && written == area_of_slot()) {
            float m = written_max[0];
            for (int i = 1; i < kLanes; ++i) m = std::max(m, written_max[i]);
            coarse.zmax[static_cast<std::size_t>(slot)] = m;
        }
    }

    int area_of_slot() const {
        const int bx = tile.x0 + (slot % CoarseDepth::kBlocks) * kBlockSize, by = tile.y0 + (slot / CoarseDepth::kBlocks) * kBlockSize;
        return (std::min(bx + kBlockSize, fb.width) - bx) * (std::min(by + kBlockSize, fb.height) - by);
    }

private:
    // count: how many of `lanes` (all ones where written) are set.
    void add_written(int count, Int8 lanes, Float8 z) {
        written += count;
        const Float8 z_written = select(lanes, z, Float8{} - std::numeric_limits<float>::infinity());
        written_max = select(written_max < z_written, z_written, written_max);  // a NaN is never taken, as std::max
    }
};

// Which triangle of the tile's list is on top at each pixel of a tile (deferred shading), kNone where none is.
struct TileWinners {
    static constexpr std::uint32_t kNone = 0xffffffffu;
    alignas(32) std::array<std::uint32_t, kTileSize * kTileSize> id;
    std::uint32_t* row(const PixelRect& tile, int x, int y) { return id.data() + (y - tile.y0) * kTileSize + (x - tile.x0); }
};

// Deferred shading, first pass: depth only. Each pixel keeps the depth and the triangle that the immediate pipeline
// would have left there (the last one to pass the less-than test), so shading it alone gives the same colour.
template <class Item>
struct DepthPass : CoarseDepthWalk {
    DepthPass(const PlaneView& f, const PixelRect& t, CoarseDepth& c, TileWinners& w) : CoarseDepthWalk(f, t, c), winners(w) {}
    TileWinners& winners;
    const Item* item = nullptr;
    std::uint32_t id = 0;
    unsigned long long passed = 0;

    bool enter(const PixelRect& b, bool covered) { return enter_block(item->tri, b, covered); }
    bool enter_box(const PixelRect& box, int) { return CoarseDepthWalk::enter_box(item->tri.z, item->tri.bounds, box); }
    void leave() { leave_block(); }
    void row(int x, int y, unsigned mask) {
        const auto& s = item->tri;
        const Float8 ox = to_float8(Int8{} + (x - s.bounds.x0) + kLaneIndex);
        const Float8 z = s.z.at(ox, static_cast<float>(y - s.bounds.y0));
        float* depth = fb.depth_at(x, y);
        const int lanes = tile.x1 - x;  // a row reaches past the tile only where the tile ends the frame
        const Float8 stored = lanes >= kLanes ? load8(depth) : load_partial8(depth, lanes, 0.0f);
        const unsigned pass = mask & sign_bits(z < stored);
        if (!pass) return;
        passed += static_cast<unsigned>(std::popcount(pass));
        note_written(pass, z);
        std::uint32_t* won = winners.row(tile, x, y);
        if (pass == 0xffu && lanes >= kLanes) {
            std::memcpy(depth, &z, sizeof z);
            const Int8 ids = Int8{} + static_cast<std::int32_t>(id);
            std::memcpy(won, &ids, sizeof ids);
            return;
        }
        if (lanes >= kLanes) {
            store_selected(depth, z, pass);
            store_selected(won, Int8{} + static_cast<std::int32_t>(id), pass);
            return;
        }
        for (unsigned m = pass; m; m &= m - 1) {
            const int i = std::countr_zero(m);
            depth[i] = z[i];
            won[i] = id;
        }
    }
};

// Rasterizes one set-up triangle over a tile by blocks (block_raster.h): depth first for 8 pixels at once, then the
// varyings and the fragment stage for the pixels that passed. kWinnersOnly: the second pass of deferred shading,
// which shades only the pixels this triangle won in the first (depth is final by then: no test, no write).
// end_triangle() after each triangle, flush() after the last.
template <class S, class Sw, class Item, bool kWinnersOnly = false>
struct TileFill : CoarseDepthWalk {
    using V = typename S::Varyings;
    static constexpr int N = kFloatCount<V>;
    // Batches across triangles (FragmentQueue): depth is written when a fragment passes, its colour when its batch is
    // shaded, in the order the fragments passed, so a later triangle's fragment still lands over an earlier one's.
    static constexpr bool kAcrossTriangles = LaneShader<S> && !HasFace<S> && !WantsDerivatives<S>;
    TileFill(const S& s, Sw switches, const PlaneView& f, const PixelRect& t, CoarseDepth& c) : CoarseDepthWalk(f, t, c), shader(s), sw(switches) {}
    const S& shader;
    [[no_unique_address]] Sw sw;
    const Item* item = nullptr;
    unsigned long long shaded = 0;
    const TileWinners* winners = nullptr;  // kWinnersOnly
    std::uint32_t id = 0;
    PendingFragments pending;
    FragmentQueue<N> queue;
    ColumnPlanes<N> column;  // the block's

    bool enter(const PixelRect& b, bool covered) {
        if (sw.depth && !enter_block(item->tri, b, covered)) return false;
        column.start(item->tri, to_float8(Int8{} + (block_floor(b.x0) - item->tri.bounds.x0) + kLaneIndex));
        return true;
    }
    bool enter_box(const PixelRect& box, int x) {
        if (sw.depth && !CoarseDepthWalk::enter_box(item->tri.z, item->tri.bounds, box)) return false;
        column.start(item->tri, to_float8(Int8{} + (x - item->tri.bounds.x0) + kLaneIndex));
        return true;
    }
    void leave() {
        if (sw.depth) leave_block();
    }

    void row(int x, int y, unsigned mask) {
        const auto& s = item->tri;
        const float oy = static_cast<float>(y - s.bounds.y0);
        const Float8 z = s.z.along_row(column.z, oy);
        unsigned pass = mask;
        if (sw.depth) {
            // Depth first: the varyings of a hidden pixel are never interpolated.
            float* depth = fb.depth_at(x, y);
            const int lanes = tile.x1 - x;  // a row reaches past the tile only where the tile ends the frame
            const Float8 stored = lanes >= kLanes ? load8(depth) : load_partial8(depth, lanes, 0.0f);
            pass &= sign_bits(z < stored);
            if (!pass) return;
            note_written(pass, z);
            if constexpr (kAcrossTriangles) store_depth_lanes(depth, z, pass, lanes);
        }
        if constexpr (kWinnersOnly) {
            Int8 won;
            std::memcpy(&won, winners->id.data() + (y - tile.y0) * kTileSize + (x - tile.x0), sizeof won);
            pass &= sign_bits(won == static_cast<std::int32_t>(id));
            if (!pass) return;
        }
        shaded += static_cast<unsigned>(std::popcount(pass));
        if constexpr (kAcrossTriangles) {
            if (pass == 0xffu) {
                // A full row is shaded at once, from its own lanes. Waiting fragments of an earlier triangle may lie
                // under it, and are written first.
                if (queue.older > 0) flush();
                shade_row8(x, y, oy, z, false);
                return;
            }
            Float8 w;
            queue_row(*this, pass, x, y, varying_lanes8<S>(sw, s, column.with_varyings(s), oy, w), z);
        } else if constexpr (LaneShader<S>) {
            if (pass == 0xffu && pending.count == 0) {
                shade_row8(x, y, oy, z, true);
                return;
            }
            for (unsigned m = pass; m; m &= m - 1) {
                const int i = std::countr_zero(m);
                if (pending.push(x + i, y, z[i])) flush();
            }
        } else {
            for (unsigned m = pass; m; m &= m - 1) {
                const int i = std::countr_zero(m);
                write_color<S>(*fb.color_at(x + i, y), shade_pixel(shader, sw, *item, x + i, y, z[i]));
                if (sw.depth) *fb.depth_at(x + i, y) = z[i];
            }
        }
    }

    // A batch that does not span triangles is shaded before the next triangle tests depth against its pixels.
    void end_triangle() {
        if constexpr (kAcrossTriangles) queue.older = queue.count;
        else flush();
    }

    // Shades what is pending; called when the batch is full, and after the last triangle.
    void flush() {
        if constexpr (kAcrossTriangles) {
            while (queue.count > 0) shade_queued();
        } else if constexpr (LaneShader<S>) {
            if (pending.count == 0) return;
            pending.fill_idle_lanes();
            shade_and_store8(pending.lanes_x(), pending.lanes_y(), pending.lanes_z(), pending.count);
            pending.count = 0;
        }
    }

    // The fragment stage on the queue's first 8 fragments, and their colour writes, in the order they passed.
    void shade_queued() {
        const int count = std::min(queue.count, kLanes);
        const Int8 words = shade_first_batch(shader, queue);
        store_colors(queue.x[0], queue.y[0], words, count);
        queue.drop_batch();
    }

    // The fragment stage on the 8 pixels of the block's row y from x, and their colour writes, with their depth
    // unless it is written already.
    void shade_row8(int x, int y, float oy, Float8 z, bool write_depth) {
        const auto& s = item->tri;
        Float8 w;
        const auto f = varying_lanes8<S>(sw, s, column.with_varyings(s), oy, w);
        const Int8 words = shade_varyings8(shader, sw, *item, f, w, z);
        std::memcpy(static_cast<void*>(fb.color_at(x, y)), &words, sizeof words);
        if (sw.depth && write_depth) std::memcpy(fb.depth_at(x, y), &z, sizeof z);
    }

    // The fragment stage on 8 pixels (x, y) at once, of which the first `count` are written, with their depth.
    void shade_and_store8(Int8 px, Int8 py, Float8 z, int count) {
        const Int8 words = shade_lanes8(shader, sw, *item, px, py, z);
        store_colors(px, py, words, count);
        if (!sw.depth) return;
        if (count == kLanes && one_row(px, py)) std::memcpy(fb.depth_at(px[0], py[0]), &z, sizeof z);
        else
            for (int i = 0; i < count; ++i) *fb.depth_at(px[i], py[i]) = z[i];
    }

private:
    static bool one_row(Int8 px, Int8 py) { return sign_bits((py == py[0]) & (px == px[0] + kLaneIndex)) == 0xffu; }

    // Lane i's colour to (px[i], py[i]), lane by lane in order, or in one wide store for 8 pixels side by side.
    void store_colors(Int8 px, Int8 py, Int8 words, int count) {
        if (count == kLanes && one_row(px, py)) {
            std::memcpy(static_cast<void*>(fb.color_at(px[0], py[0])), &words, sizeof words);
            return;
        }
        for (int i = 0; i < count; ++i)
            std::memcpy(static_cast<void*>(fb.color_at(px[i], py[i])), reinterpret_cast<const char*>(&words) + 4 * i, 4);
    }
};

// Multisampling in the tile back end, one triangle at a time: one walk gives each sample's coverage
// (multisample_raster.h); depth is tested and written per sample, in that sample's plane; each pixel with a sample
// passed is shaded once, at its centre (OpenGL without centroid sampling), and its colour goes to those samples.
template <class S, class Sw, class Item>
struct MultisampleFill {
    // planes: the tile's samples, as the target gives them for it (RenderTarget::tile_planes).
    MultisampleFill(const S& s, Sw switches, std::span<const PlaneView> p, const SamplePattern& sp, const PixelRect& r, std::span<CoarseDepth> coarse)
        : shader(s), sw(switches), planes(p), tile(r), samples(static_cast<int>(p.size())) {
        for (int k = 0; k < samples; ++k) {
            walks[k].emplace(planes[k], tile, coarse[k]);
            offsets[k] = glm::vec2(subpixel_offset(sp, k)) / static_cast<float>(kSubpixelScale);
        }
    }
    const S& shader;
    [[no_unique_address]] Sw sw;
    std::span<const PlaneView> planes;
    const PixelRect& tile;
    int samples;
    std::array<std::optional<CoarseDepthWalk>, kMaxSamples> walks;
    const Item* item = nullptr;
    std::array<glm::vec2, kMaxSamples> offsets;  // each sample's from the pixel centre, in pixels
    std::array<DepthPlane, kMaxSamples> z;        // the triangle's depth moved to each sample (setup_at_sample's)
    unsigned live = 0;                      // the samples the block's coarse depth lets through
    unsigned long long shaded = 0;
    static constexpr bool kAcrossTriangles = TileFill<S, Sw, Item>::kAcrossTriangles;  // as there
    PendingFragments pending;
    FragmentQueue<kFloatCount<typename S::Varyings>, true> queue;

    void begin(const Item& i) {
        item = &i;
        for (int k = 0; k < samples; ++k)
            z[k] = plane_at_offset(i.tri.z, offsets[k]);
    }
    bool enter(const PixelRect& b, bool covered) {
        if (!sw.depth) return true;
        live = 0;
        for (int k = 0; k < samples; ++k) live |= (walks[k]->enter_block(z[k], item->tri.bounds, b, covered) ? 1u : 0u) << k;
        return live != 0;
    }
    void leave() {
        if (sw.depth)
            for (unsigned m = live; m; m &= m - 1) walks[std::countr_zero(m)]->leave_block();
    }

    void row(int x, int y, const SampleRowMasks& covered) {
        const auto& s = item->tri;
        const Float8 ox = to_float8(Int8{} + (x - s.bounds.x0) + kLaneIndex);
        const float oy = static_cast<float>(y - s.bounds.y0);
        // Each sample's plane is the triangle's moved (plane_at_offset): the same gradients, so dx ox and dy oy are
        // found once for them all (Plane::from_products: at()'s bits), and the same clamp, held here where no depth
        // store can alias it (the compiler reloaded it from the planes for each sample).
        const Float8 dx_ox = s.z.dx * ox;
        const float dy_oy = s.z.dy * oy;
        const DepthPlane depth_range = s.z;
        const int lanes = planes[0].width - x;
        const std::ptrdiff_t offset = planes[0].offset(x, y);  // every sample's: they share one layout
        // In lanes, as comparisons give them: the depth test's result goes to the depth store and the colour writes as it
        // is, not through a bit mask and back (each sample's two movmskps, and a broadcast, an and and a compare a use,
        // in the AVX2 copy). The coarse bound and a row at the frame's edge still take its bits.
        std::array<Int8, kMaxSamples> won;
        Int8 lane_samples{};  // bit k of lane i: sample k of pixel x + i passed
        Int8 any{};
        for (int k = 0; k < samples; ++k) {
            Int8 pass = covered.inside[static_cast<std::size_t>(k)];
            if (sw.depth) {
                if (!(live >> k & 1u)) {
                    won[k] = Int8{};
                    continue;
                }
                const Float8 zk = depth_range.clamped(z[k].Plane::from_products(dx_ox, dy_oy));
                float* depth = planes[k].depth + offset;
                if (lanes >= kLanes) {
                    // The whole row is the tile's: what did not pass is written back as it was.
                    const Float8 stored = load8(depth);
                    pass &= zk < stored;
                    const Float8 kept = select(pass, zk, stored);
                    std::memcpy(depth, &kept, sizeof kept);
                } else {
                    pass &= zk < load_partial8(depth, lanes, 0.0f);
                    store_depth_lanes(depth, zk, sign_bits(pass), lanes);
                }
                walks[k]->note_written(pass, zk);
            }
            won[k] = pass;
            any |= pass;
            lane_samples |= pass & static_cast<std::int32_t>(1u << k);
        }
        const unsigned pixels = sign_bits(any);
        if (!pixels) return;
        shaded += static_cast<unsigned>(std::popcount(pixels));
        const Float8 zc = s.z.from_products(dx_ox, dy_oy);
        if constexpr (kAcrossTriangles) {
            if (pixels != 0xffu) {
                ColumnPlanes<kFloatCount<typename S::Varyings>> column;
                column.ox = ox;
                Float8 w;
                queue_row(*this, pixels, x, y, varying_lanes8<S>(sw, s, column.with_varyings(s), oy, w), zc, lane_samples);
                return;
            }
            if (queue.older > 0) flush();  // fragments of an earlier triangle may lie under this row
            const Int8 words = shade_lanes8(shader, sw, *item, Int8{} + x + kLaneIndex, Int8{} + y, zc);
            for (int k = 0; k < samples; ++k) write_row(k, offset, won[k], words);
        } else if constexpr (LaneShader<S>) {
            if (pixels == 0xffu && pending.count == 0) {
                const Int8 words = shade_lanes8(shader, sw, *item, Int8{} + x + kLaneIndex, Int8{} + y, zc);
                for (int k = 0; k < samples; ++k) write_row(k, offset, won[k], words);
                return;
            }
            for (unsigned m = pixels; m; m &= m - 1) {
                const int i = std::countr_zero(m);
                if (pending.push(x + i, y, zc[i], static_cast<std::uint16_t>(lane_samples[i]))) flush();
            }
        } else {
            for (unsigned m = pixels; m; m &= m - 1) {
                const int i = std::countr_zero(m);
                write_samples(x + i, y, static_cast<unsigned>(lane_samples[i]), to_rgba8(shade_pixel(shader, sw, *item, x + i, y, zc[i])));
            }
        }
    }

    // As TileFill's: after each triangle, and after the last.
    void end_triangle() {
        if constexpr (kAcrossTriangles) queue.older = queue.count;
        else flush();
    }
    void flush() {
        if constexpr (kAcrossTriangles) {
            while (queue.count > 0) shade_queued();
        } else if constexpr (LaneShader<S>) {
            if (pending.count == 0) return;
            pending.fill_idle_lanes();
            const Int8 words = shade_lanes8(shader, sw, *item, pending.lanes_x(), pending.lanes_y(), pending.lanes_z());
            for (int i = 0; i < pending.count; ++i) {
                Rgba8 c;
                std::memcpy(&c, reinterpret_cast<const char*>(&words) + 4 * i, 4);
                write_samples(pending.x[i], pending.y[i], pending.samples[i], c);
            }
            pending.count = 0;
        }
    }

    // The fragment stage on the queue's first 8 fragments; each colour goes to the samples its fragment won.
    void shade_queued() {
        const int count = std::min(queue.count, kLanes);
        const Int8 words = shade_first_batch(shader, queue);
        for (int i = 0; i < count; ++i) {
            Rgba8 c;
            std::memcpy(&c, reinterpret_cast<const char*>(&words) + 4 * i, 4);
            write_samples(queue.x[0][i], queue.y[0][i], static_cast<unsigned>(queue.samples[0][i]), c);
        }
        queue.drop_batch();
    }

private:
    void write_samples(int x, int y, unsigned bits, Rgba8 c) const {
        const std::ptrdiff_t offset = planes[0].offset(x, y);
        for (; bits; bits &= bits - 1) planes[std::countr_zero(bits)].color[offset] = c;
    }
    // A full row of 8 (the pixels the row's walk covered) at `offset` in the samples: every one of them is in the tile.
    // pass: all ones in the lanes that passed.
    void write_row(int k, std::ptrdiff_t offset, Int8 pass, Int8 words) const {
        store_selected(reinterpret_cast<std::uint32_t*>(planes[k].color + offset), words, pass);
    }
};

// One scanline triangle over a tile: the handout's rules, pixel by pixel.
template <class S, class Sw, class Item>
unsigned long long fill_scanline(const S& shader, Sw sw, const Item& item, const PixelRect& rect, Framebuffer& fb) {
    using V = typename S::Varyings;
    constexpr int N = kFloatCount<V>;
    unsigned long long shaded = 0;
    const auto& tri = item.tri;
    rasterize_scanline(tri, rect, [&](int x, int y, const ScanlineValues<N>& values) {
        FloatArray<V> f;
        const float w = sw.perspective ? 1.0f / values.v[1] : 1.0f;
        for (int k = 0; k < N; ++k) f[k] = values.v[k + 2] * w;
        bool wrote;
        if constexpr (WantsDerivatives<S>) {
            const Derivatives<V> d = varying_derivatives<V, N>(item.planes.v, item.planes.inv_w, f, w, sw.perspective);
            wrote = shade_and_write(shader, sw, fb, x, y, values.v[0], from_floats<V>(f), tri.front_facing, item.face, &d);
        } else {
            wrote = shade_and_write(shader, sw, fb, x, y, values.v[0], from_floats<V>(f), tri.front_facing, item.face, nullptr);
        }
        shaded += wrote;
    });
    return shaded;
}

}  // namespace raster::detail
