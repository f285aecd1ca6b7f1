// The pipeline of raster/draw.h, defined: what a draw of shader S runs, stage by stage. Only the files that compile a
// shader's pipeline include it (shaders_cpu/CMakeLists.txt makes them, from its list of shaders; docs/build.md), with
// the macros at the end of this file; everything else includes raster/draw.h, which declares it.
#pragma once

#include "raster/back_end.h"
#include "raster/draw.h"
#include "raster/error.h"
#include "raster/front_end.h"
#include "raster/isa.h"
#include "raster/multisample.h"
#include "raster/parallel.h"
#include "raster/pipeline_state.h"
#include "raster/prefetch.h"
#include "raster/scratch.h"
#include "raster/shader_contract.h"
#include "raster/switches.h"
#include "raster/tiles.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <new>
#include <span>
#include <type_traits>
#include <vector>

namespace raster {

namespace detail {

// Memory a draw reuses (scratch.h): after the first frames, a draw allocates nothing.
struct ChunkBuffers {
    ScratchBuffer items, spans, edges, bin_offsets, bin_index;
};
struct DrawScratch {
    ScratchBuffer projected, chunk_outputs, chunk_bins, tile_fragments;
    std::vector<ChunkBuffers> chunks;
};

// The calling thread's scratch, one per draw in flight: a draw, or each draw of a batch (draw_batch.h), holds its own
// until it ends, so draws prepared side by side never share buffers.
class DrawScratchPool {
public:
    DrawScratch& acquire() {
        if (free_.empty()) return all_.emplace_back();
        DrawScratch& s = *free_.back();
        free_.pop_back();
        return s;
    }
    void release(DrawScratch& s) { free_.push_back(&s); }

private:
    std::deque<DrawScratch> all_;  // a deque: growing it moves no element
    std::vector<DrawScratch*> free_;
};
inline DrawScratchPool& draw_scratch_pool() {
    thread_local DrawScratchPool pool;
    return pool;
}

// Enough chunks to keep every thread busy through the front end, each big enough to be worth a task.
inline int chunk_count_for(std::size_t triangles, int threads) {
    constexpr std::size_t kMinChunk = 512;
    const std::size_t by_size = (triangles + kMinChunk - 1) / kMinChunk;
    return static_cast<int>(std::clamp<std::size_t>(by_size, 1, static_cast<std::size_t>(threads) * 8));
}

// Everything a tile's back end reads.
template <class S, Rasterizer R, class Sw, class Item>
struct TileJob {
    static constexpr int N = kFloatCount<typename S::Varyings>;
    const S& shader;
    [[no_unique_address]] Sw sw;
    const RenderTarget& target;
    Framebuffer* fb;  // the target's first sample, the whole target when it has one; null when the samples live by tile
    DepthMode depth_mode;
    const TileGrid& grid;
    const ChunkOutput<Item>* outputs;
    const TileBins* bins;
    int chunk_count;
    bool fill, lines;
    Rgba8 line_color;
    unsigned long long* tile_fragments;

    // Deferred shading needs the less-than test to decide each pixel alone, and a colour write that only replaces.
    // With the switches read at run time, the depth test is checked once per tile.
    static constexpr bool kCanDefer = R == Rasterizer::Halfspace && Sw::kMayTestDepth && color_write_of<S>() == ColorWrite::Replace;

    // kMultisample: the target has several samples (the halfspace back ends differ then; the scanline one does not).
    template <bool kMultisample>
    void run(int t) const {
        tile_fragments[t] = 0;
        // A tile that none of the draw's triangles reach costs the draw nothing: in a batch of many small meshes, most
        // draws miss most tiles.
        bool reached = false;
        for (int c = 0; c < chunk_count && !reached; ++c) reached = bins[c].offset[t] != bins[c].offset[t + 1];
        if (!reached) return;
        const PixelRect tile = grid.rect(t);
        unsigned long long shaded = 0;
        if (fill) {
            if constexpr (R == Rasterizer::Halfspace) {
                if constexpr (kMultisample) shaded = run_multisample(t, tile);
                else if constexpr (kCanDefer) shaded = sw.depth && overdraw_expected(t, tile) ? run_deferred(t, tile) : run_immediate(t, tile);
                else shaded = run_immediate(t, tile);
            } else {
                // The handout's rasterizer has one sample per pixel: each sample of a multisampled target gets it.
                for (Framebuffer& plane : target.planes) {
                    unsigned long long n = 0;
                    for_each_item(t, [&](const Item& item) { n += fill_scanline(shader, sw, item, tile, plane); });
                    if (&plane == fb) shaded = n;
                }
            }
        }
        if (lines) {
            // Lines have no coverage of their own to sample: a line pixel is drawn in every sample of it.
            for (Framebuffer& plane : target.planes)
                for (int c = 0; c < chunk_count; ++c) {
                    const auto [first, last] = bins[c].of(t);
                    for (const std::uint32_t* i = first; i != last; ++i)
                        draw_triangle_edges(outputs[c].edges[*i], tile, fill, line_color, depth_mode, plane);
                }
        }
        tile_fragments[t] = shaded;
    }

    // Calls f(item) for each triangle of tile t, in submission order.
    template <class F>
    void for_each_item(int t, F&& f) const {
        // A tile's triangles lie scattered through their chunk's items, long out of cache, and each one's first touch
        // stalled the walk (4% of the multisampled tile function, on one load): the triangle kAhead on in the chunk is
        // fetched while this one is drawn. Every pass over the items takes it; docs/pipeline.md has the figures.
        constexpr std::ptrdiff_t kAhead = 4;
        for (int c = 0; c < chunk_count; ++c) {
            const auto [first, last] = bins[c].of(t);
            const auto& items = outputs[c].items;
            for (const std::uint32_t* i = first; i != last; ++i) {
                if (last - i > kAhead) prefetch_lines(items[i[kAhead]]);
                f(items[*i]);
            }
        }
    }

    // Multisampling (multisample.h), triangle by triangle: one walk tests coverage and depth at every sample, then the
    // pixels with a sample won are shaded once (MultisampleFill). Part of the hot path, so flattened with it.
    unsigned long long run_multisample(int t, const PixelRect& tile) const {
        if (target.sample_shading || color_write_of<S>() != ColorWrite::Replace) return run_sample_shading(t, tile);
        std::array<CoarseDepth, kMaxSamples> coarse;
        coarse.fill(CoarseDepth(target.depth_bound(t)));
        std::array<PlaneView, kMaxSamples> storage;
        MultisampleFill<S, Sw, Item> visit(shader, sw, target.tile_planes(t, storage), *target.pattern, tile, coarse);
        for_each_item(t, [&](const Item& item) {
            visit.begin(item);
            rasterize_sample_blocks(item.tri, sample_edge_offsets(item.tri, *target.pattern), tile, visit);
            visit.end_triangle();
        });
        visit.flush();
        return visit.shaded;
    }

    // Sample shading (and counting overdraw, which must count per sample): the one-sample fill at each sample, with
    // every plane moved there. Flattened into the multisample copy with the rest (out of line it ran as baseline code,
    // 2.8 times slower, for 3 s more on the slowest pipeline file).
    unsigned long long run_sample_shading(int t, const PixelRect& tile) const {
        std::array<PlaneView, kMaxSamples> storage;
        const std::span<const PlaneView> planes = target.tile_planes(t, storage);
        const int samples = target.samples();
        std::array<CoarseDepth, kMaxSamples> coarse;
        coarse.fill(CoarseDepth(target.depth_bound(t)));
        unsigned long long shaded = 0;
        for_each_item(t, [&](const Item& item) {
            for (int s = 0; s < samples; ++s) {
                Item at = item;
                at.tri = setup_at_sample(item.tri, *target.pattern, s);
                TileFill<S, Sw, Item> visit(shader, sw, planes[static_cast<std::size_t>(s)], tile, coarse[static_cast<std::size_t>(s)]);
                visit.item = &at;
                rasterize_blocks(at.tri, tile, visit);
                visit.flush();
                shaded += visit.shaded;
            }
        });
        return shaded;
    }

    // Deferred shading (a depth pass, then a second walk of the winners) beats shading every pixel that passes the
    // test on the way once immediate shading would shade more than 2.5 times the tile. Each triangle counts for the
    // part of its box inside the tile, at most its own area: counted whole, the large triangles that only graze a tile
    // sent the viewer's scene deferred, 8% slower. A triangle wholly behind all that came before it (its nearest depth
    // at or past their farthest), once they add up to the tile, is taken to fail everywhere and counts for nothing, so
    // a scene drawn front to back stays immediate (bench_vs_llvmpipe front_layer: 0.92 to 0.95 of its time).
    bool overdraw_expected(int t, const PixelRect& tile) const {
        constexpr float kSmallArea = 32.0f;  // pixels
        const float tile_area = static_cast<float>((tile.x1 - tile.x0) * (tile.y1 - tile.y0));
        float drawn = 0.0f, shaded = 0.0f;
        float farthest = -std::numeric_limits<float>::infinity();
        for_each_item(t, [&](const Item& item) {
            // A small triangle counts its own area: the rest would cost a tile of 50,000 of them more than it saves.
            if (item.tri.area <= kSmallArea) {
                shaded += item.tri.area;
                return;
            }
            const PixelRect& b = item.tri.bounds;
            const float overlap = static_cast<float>(std::max(0, std::min(b.x1, tile.x1) - std::max(b.x0, tile.x0)) *
                                                     std::max(0, std::min(b.y1, tile.y1) - std::max(b.y0, tile.y0)));
            const float area = std::min(item.tri.area, overlap);
            if (!(drawn >= tile_area && item.tri.z.lo >= farthest)) shaded += area;
            drawn += area;
            farthest = std::max(farthest, item.tri.z.hi);
        });
        return shaded > 2.5f * tile_area;
    }

    unsigned long long run_immediate(int t, const PixelRect& tile) const {
        CoarseDepth coarse(target.depth_bound(t));
        TileFill<S, Sw, Item> visit(shader, sw, PlaneView(*fb), tile, coarse);
        for_each_item(t, [&](const Item& item) {
            visit.item = &item;
            rasterize_blocks(item.tri, tile, visit);
            visit.end_triangle();
        });
        visit.flush();
        return visit.shaded;
    }

    // Deferred shading: a depth pass finds the triangle on top at each pixel, then each triangle on top somewhere
    // shades just those pixels. The same triangle wins each pixel as in immediate mode (the last to pass the test),
    // at the same depth, so the image is the same; the count of fragments that passed is the same too.
    unsigned long long run_deferred(int t, const PixelRect& tile) const {
        // On the stack, not thread-local: in position-independent code a thread-local's address takes a register
        // through the whole flattened tile function, where the stack's costs none (the fill-bound frame ran 5% slower).
        TileWinners winners;
        thread_local ScratchBuffer won_buffer;
        winners.id.fill(TileWinners::kNone);
        CoarseDepth coarse(target.depth_bound(t));
        DepthPass<Item> depth(PlaneView(*fb), tile, coarse, winners);
        std::uint32_t count = 0;
        for_each_item(t, [&](const Item& item) {
            depth.item = &item;
            depth.id = count++;
            rasterize_blocks(item.tri, tile, depth);
        });
        std::uint8_t* won = won_buffer.reserve<std::uint8_t>(count);
        std::fill(won, won + count, std::uint8_t{0});
        for (const std::uint32_t id : winners.id)
            if (id != TileWinners::kNone) won[id] = 1;
        TileFill<S, decltype(sw.without_depth()), Item, true> shade(shader, sw.without_depth(), PlaneView(*fb), tile, coarse);
        shade.winners = &winners;
        std::uint32_t id = 0;
        for_each_item(t, [&](const Item& item) {
            if (won[id]) {
                shade.item = &item;
                shade.id = id;
                rasterize_blocks(item.tri, tile, shade);
                shade.end_triangle();
            }
            ++id;
        });
        shade.flush();
        return depth.passed;
    }
};

// The hot path's back end is compiled twice, each copy in a file of its own (docs/build.md): flatten inlines every
// stage into one function, which the target attribute compiles for AVX2 (8 lanes in one register); the baseline x86-64
// copy (8 lanes in two SSE registers), the fallback for processors without AVX2, is left to the compiler's own
// inlining, as are the other variants (the scanline rasterizer, depth off, affine varyings: the handout's teaching
// paths). Inlined library code takes the caller's target; out-of-line copies stay baseline, so nothing leaks to old CPUs.
// One sample and several are separate copies: the one-sample code, where most frames spend their time, is compiled
// as if multisampling did not exist (holding both in one function made it 6 to 13% slower).
template <class Job, bool kMultisample>
RENDU_FLATTEN_BASELINE void run_tile(const Job& job, int t) {
    job.template run<kMultisample>(t);
}
#if !defined(RENDU_NO_AVX2)
template <class Job, bool kMultisample>
RENDU_FLATTEN __attribute__((target("avx2,fma"))) void run_tile_avx2(const Job& job, int t) {
    job.template run<kMultisample>(t);
}
#endif

template <class S, Rasterizer R>
using ItemOf = Prepared<kFloatCount<typename S::Varyings>, typename FaceOf<S>::type, R, WantsDerivatives<S>>;
// The halfspace rasterizer with depth and perspective-correct varyings: what every frame but a teaching view draws.
template <class S>
using HotTiles = TileJob<S, Rasterizer::Halfspace, FixedSwitches<true, true>, ItemOf<S, Rasterizer::Halfspace>>;

template <class S, Rasterizer R, class Sw>
class DrawJob;
template <class S>
using HotJob = DrawJob<S, Rasterizer::Halfspace, FixedSwitches<true, true>>;

// The vertex stage in the AVX2 copy too (the vertex shader, the divide and the viewport), flattened as the back end
// is. The front end is not: flattened for AVX2, clipping apart or not, it made the 1.3M-triangle sphere 5 to 8% slower.
#if !defined(RENDU_NO_AVX2)
template <class Job>
RENDU_FLATTEN __attribute__((target("avx2,fma"))) void vertex_task_avx2(const Job& job, int c) {
    job.vertex_task_here(c);
}
#endif

// The AVX2 copy of a shader's hot back end, or null where there is none: it is compiled only where it pays for its
// build time, for a shader with a lane form.
template <class S>
struct Avx2Pipeline {
    using Runner = void (*)(const HotTiles<S>&, int);
    using Stage = void (*)(const HotJob<S>&, int);
    static Runner runner(bool multisample);
    static Stage vertex_stage();
};

template <class S, Rasterizer R, class Sw>
class DrawJob {
    using V = typename S::Varyings;
    using Face = typename FaceOf<S>::type;
    static constexpr int N = kFloatCount<V>;
    using Item = ItemOf<S, R>;
    static constexpr std::uint32_t kVertexChunk = 4096;

public:
    DrawJob(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
            const RenderTarget& target, int threads, DrawScratch& scratch)
        : shader_(shader),
          vertex_count_(vertex_count),
          triangles_(triangles),
          state_(state),
          target_(target),
          fb_(target.has_whole_planes() ? &target.first() : nullptr),
          sw_(switches_of<Sw>(state.depth_test, state.perspective_correct)),
          scratch_(scratch),
          viewport_{0, 0, target.width, target.height},
          grid_(target.width, target.height),
          empty_(target.width == 0 || target.height == 0 || triangles.empty()),
          chunk_count_(empty_ ? 0 : chunk_count_for(triangles.size(), threads)) {
        // Lines and the handout's rasterizer draw into whole planes (MultisampleFramebuffer::begin_tiles).
        if (!target.has_whole_planes() && (R == Rasterizer::Scanline || lines()))
            throw ContractError("lines and the scanline rasterizer need a multisampled frame's whole planes: begin() it, not begin_tiles()");
        if (empty_) return;
        projected_ = scratch.projected.reserve<ProjectedVertex<N>>(vertex_count);
        if (scratch.chunks.size() < static_cast<std::size_t>(chunk_count_)) scratch.chunks.resize(static_cast<std::size_t>(chunk_count_));
        outputs_ = scratch.chunk_outputs.reserve<ChunkOutput<Item>>(static_cast<std::size_t>(chunk_count_));
        bins_ = scratch.chunk_bins.reserve<TileBins>(static_cast<std::size_t>(chunk_count_));
        tile_fragments_ = scratch.tile_fragments.reserve<unsigned long long>(static_cast<std::size_t>(grid_.count()));
#if !defined(RENDU_NO_AVX2)
        if constexpr (kHotPath) {
            if (active_isa() == Isa::Avx2) {
                if (const auto avx2 = Avx2Pipeline<S>::runner(multisample_tiles())) run_tile_ = avx2;
                vertex_stage_ = Avx2Pipeline<S>::vertex_stage();
            }
        }
#endif
    }

    // Stage 1: the vertex shader, then divide and viewport, once per vertex and shared by every triangle using it.
    int vertex_tasks() const { return empty_ ? 0 : static_cast<int>((vertex_count_ + kVertexChunk - 1) / kVertexChunk); }
    void vertex_task(int c) const {
        if (vertex_stage_) vertex_stage_(*this, c);
        else vertex_task_here(c);
    }
    void vertex_task_here(int c) const {
        const std::uint32_t end = std::min(vertex_count_, static_cast<std::uint32_t>(c + 1) * kVertexChunk);
        std::uint32_t i = static_cast<std::uint32_t>(c) * kVertexChunk;
        if constexpr (LaneVertexShader<S>) {
            // The shader, the clip planes, the divide and the viewport on 8 vertices at once (the last three in double).
            // The last frame's front ends read these vertices on either core: their lines are taken for writing ahead.
            constexpr std::uint32_t kStoresAhead = 4 * kLanes;
            for (; i + kLanes <= end; i += kLanes) {
                if (i + kStoresAhead + kLanes <= end) prefetch_lines_for_write(&projected_[i + kStoresAhead], kLanes);
                const auto lanes = shader_.vertex_lanes(i);
                if (sw_.perspective) project_lanes<true, V>(lanes, viewport_, state_.depth_mode, &projected_[i]);
                else project_lanes<false, V>(lanes, viewport_, state_.depth_mode, &projected_[i]);
            }
        }
        for (; i < end; ++i) project_into(i, shader_.vertex(i));
    }
    void project_into(std::uint32_t i, const VertexOut<V>& out) const {
        projected_[i] = sw_.perspective ? project<true>(out, viewport_, state_.depth_mode) : project<false>(out, viewport_, state_.depth_mode);
    }

    // Stage 2: the front end and binning of a chunk of triangles.
    int front_tasks() const { return chunk_count_; }
    void front_task(int c) const {
        const std::size_t count = triangles_.size(), chunks = static_cast<std::size_t>(chunk_count_);
        const std::size_t begin = count * static_cast<std::size_t>(c) / chunks, end = count * static_cast<std::size_t>(c + 1) / chunks;
        ChunkBuffers& buffers = scratch_.chunks[static_cast<std::size_t>(c)];
        ChunkOutput<Item>& out = *new (&outputs_[c]) ChunkOutput<Item>{ScratchVector<Item>(buffers.items, end - begin),
                                                                       ScratchVector<TileSpan>(buffers.spans, end - begin),
                                                                       ScratchVector<TriangleEdges>(buffers.edges), DrawStats{}};
        // Bounds reach every sample only where triangles are filled: a wireframe alone is the same at any sample count.
        const bool multisample = R == Rasterizer::Halfspace && target_.samples() > 1 && state_.polygon_mode != PolygonMode::Line;
        const FrontEndState front{state_.cull, state_.depth_mode, lines(), multisample};
        run_front_end<S, R>(shader_, sw_, projected_, vertex_count_, triangles_.subspan(begin, end - begin),
                            static_cast<std::uint32_t>(begin), viewport_, front, out);
        bins_[c] = bin_items(grid_, out.spans.data(), out.spans.size(), buffers.bin_offsets, buffers.bin_index);
    }

    // Stage 3: the back end of one tile, which walks the chunks in submission order.
    int tile_tasks() const { return empty_ ? 0 : grid_.count(); }
    void tile_task(int t) const {
        const Tiles job{shader_, sw_, target_, fb_, state_.depth_mode, grid_, outputs_, bins_, chunk_count_, state_.polygon_mode != PolygonMode::Line,
                        lines(), to_rgba8(state_.line_color), tile_fragments_};
        run_tile_(job, t);
    }

    bool reaches_tile(int t) const {
        for (int c = 0; c < chunk_count_; ++c)
            if (bins_[c].offset[t] != bins_[c].offset[t + 1]) return true;
        return false;
    }
    const RenderTarget& target() const { return target_; }

    // After the last stage.
    DrawStats stats() const {
        DrawStats stats;
        if (empty_) stats.triangles_in = triangles_.size();
        for (int c = 0; c < chunk_count_; ++c) stats += outputs_[c].stats;
        for (int t = 0; t < tile_tasks(); ++t) stats.fragments_shaded += tile_fragments_[t];
        return stats;
    }

private:
    using Tiles = TileJob<S, R, Sw, Item>;
    bool lines() const { return state_.polygon_mode != PolygonMode::Fill; }

    const S& shader_;
    std::uint32_t vertex_count_;
    std::span<const glm::uvec3> triangles_;
    DrawState state_;
    RenderTarget target_;
    Framebuffer* fb_;  // null when the samples live tile by tile
    [[no_unique_address]] Sw sw_;
    DrawScratch& scratch_;
    PixelRect viewport_;
    TileGrid grid_;
    bool empty_;
    int chunk_count_;
    ProjectedVertex<N>* projected_ = nullptr;
    ChunkOutput<Item>* outputs_ = nullptr;
    TileBins* bins_ = nullptr;
    unsigned long long* tile_fragments_ = nullptr;
    static constexpr bool kHotPath = R == Rasterizer::Halfspace && std::is_same_v<Sw, FixedSwitches<true, true>>;
    bool multisample_tiles() const { return R == Rasterizer::Halfspace && target_.samples() > 1; }
    using TileRunner = void (*)(const Tiles&, int);
    TileRunner default_run_tile() const {
        if constexpr (R == Rasterizer::Halfspace)
            if (multisample_tiles()) return &run_tile<Tiles, true>;
        return &run_tile<Tiles, false>;
    }
    TileRunner run_tile_ = default_run_tile();
    using Stage = void (*)(const DrawJob&, int);
    Stage vertex_stage_ = nullptr;  // another ISA's copy of the vertex stage, if any
};

// Returns a scratch to the pool when the draw that held it ends, exception or not.
struct ScratchLease {
    DrawScratch& scratch = draw_scratch_pool().acquire();
    ScratchLease() = default;
    ScratchLease(const ScratchLease&) = delete;
    ScratchLease& operator=(const ScratchLease&) = delete;
    ~ScratchLease() { draw_scratch_pool().release(scratch); }
};

// A draw waiting to run: its own copy of the shader, its own scratch, its job.
template <class S, class Job>
struct Queued final : PreparedDraw {
    Queued(const S& s, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state, const RenderTarget& target,
           int threads)
        : shader(s), job(shader, vertex_count, triangles, state, target, threads, lease.scratch) {}
    S shader;
    ScratchLease lease;
    Job job;
    int vertex_tasks() const override { return job.vertex_tasks(); }
    void vertex_task(int i) const override { job.vertex_task(i); }
    int front_tasks() const override { return job.front_tasks(); }
    void front_task(int i) const override { job.front_task(i); }
    int tile_tasks() const override { return job.tile_tasks(); }
    void tile_task(int i) const override { job.tile_task(i); }
    bool reaches_tile(int t) const override { return job.reaches_tile(t); }
    const RenderTarget& target() const override { return job.target(); }
    DrawStats stats() const override { return job.stats(); }
};

template <class S, Rasterizer R, class Sw>
std::unique_ptr<PreparedDraw> queue(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
                                    const RenderTarget& target, int threads) {
    return std::make_unique<Queued<S, DrawJob<S, R, Sw>>>(shader, vertex_count, triangles, state, target, threads);
}

// A shader's pipeline in three parts, each compiled in a file of its own: the hot path, the teaching variants, and
// the hot path's AVX2 copy above. Their members are defined out of the class, so that `extern template` keeps each
// part out of the files that compile the others.
template <class S>
struct HotPipeline {
    static std::unique_ptr<PreparedDraw> prepare(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles,
                                                 const DrawState& state, const RenderTarget& target, int threads);
};
template <class S>
struct TeachingPipeline {
    static std::unique_ptr<PreparedDraw> prepare(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles,
                                                 const DrawState& state, const RenderTarget& target, int threads);
};

template <class S>
std::unique_ptr<PreparedDraw> HotPipeline<S>::prepare(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles,
                                                      const DrawState& state, const RenderTarget& target, int threads) {
    return queue<S, Rasterizer::Halfspace, FixedSwitches<true, true>>(shader, vertex_count, triangles, state, target, threads);
}

template <class S>
std::unique_ptr<PreparedDraw> TeachingPipeline<S>::prepare(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles,
                                                           const DrawState& state, const RenderTarget& target, int threads) {
    const bool both = state.depth_test && state.perspective_correct;
    if (state.rasterizer == Rasterizer::Scanline) {
        if (both) return queue<S, Rasterizer::Scanline, FixedSwitches<true, true>>(shader, vertex_count, triangles, state, target, threads);
        return queue<S, Rasterizer::Scanline, RuntimeSwitches>(shader, vertex_count, triangles, state, target, threads);
    }
    // Both on is HotPipeline's: the three other halfspace settings come here.
    return queue<S, Rasterizer::Halfspace, RuntimeSwitches>(shader, vertex_count, triangles, state, target, threads);
}

template <class S>
typename Avx2Pipeline<S>::Runner Avx2Pipeline<S>::runner([[maybe_unused]] bool multisample) {
#if !defined(RENDU_NO_AVX2)
    if constexpr (LaneShader<S>) return multisample ? &run_tile_avx2<HotTiles<S>, true> : &run_tile_avx2<HotTiles<S>, false>;
#endif
    return nullptr;
}
template <class S>
typename Avx2Pipeline<S>::Stage Avx2Pipeline<S>::vertex_stage() {
#if !defined(RENDU_NO_AVX2)
    return &vertex_task_avx2<HotJob<S>>;
#else
    return nullptr;
#endif
}

}  // namespace detail

template <ShaderProgram S>
std::unique_ptr<PreparedDraw> prepare_draw(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles,
                                           const DrawState& state, const RenderTarget& target, int threads) {
    if (state.rasterizer == Rasterizer::Halfspace && state.depth_test && state.perspective_correct)
        return detail::HotPipeline<S>::prepare(shader, vertex_count, triangles, state, target, threads);
    return detail::TeachingPipeline<S>::prepare(shader, vertex_count, triangles, state, target, threads);
}

}  // namespace raster

// The explicit instantiations that compile a shader's pipeline, one macro a part and a file (shaders_cpu/CMakeLists.txt
// writes those files from its list). RENDU_PIPELINE compiles prepare_draw and the hot path, and keeps the other two
// parts out of its file; the type may hold commas.
#define RENDU_PIPELINE(...)                                                                                                        \
    extern template struct ::raster::detail::TeachingPipeline<__VA_ARGS__>;                                                      \
    extern template struct ::raster::detail::Avx2Pipeline<__VA_ARGS__>;                                                          \
    template struct ::raster::detail::HotPipeline<__VA_ARGS__>;                                                                  \
    template std::unique_ptr<::raster::PreparedDraw> raster::prepare_draw(const __VA_ARGS__&, std::uint32_t,                     \
                                                                          std::span<const glm::uvec3>, const ::raster::DrawState&, \
                                                                          const ::raster::RenderTarget&, int);
#define RENDU_PIPELINE_TEACHING(...) template struct ::raster::detail::TeachingPipeline<__VA_ARGS__>;
#define RENDU_PIPELINE_AVX2(...) template struct ::raster::detail::Avx2Pipeline<__VA_ARGS__>;
