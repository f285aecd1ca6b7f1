// draw(): the pipeline's one entry point. A sort-middle tiled renderer, every stage on every thread:
//   vertex shader (chunks of vertices) -> front end (chunks of triangles: assembly, clip, divide + viewport, cull,
//   setup, binning into 64x64 tiles) -> back end (tiles: rasterize by 8x8 blocks, depth, fragment shader, write).
// It is a template over the shader, so it interpolates exactly the shader's varyings. Runtime state (depth test,
// perspective correction, rasterizer) picks one instantiation per draw; nothing is decided per pixel.
// Each tile walks its triangles in submission order, so the image does not depend on the thread count.
#pragma once

#include "raster/back_end.h"
#include "raster/front_end.h"
#include "raster/isa.h"
#include "raster/parallel.h"
#include "raster/pipeline_state.h"
#include "raster/scratch.h"
#include "raster/shader_contract.h"
#include "raster/tiles.h"

#include <algorithm>
#include <new>
#include <span>
#include <vector>

namespace raster {

enum class PolygonMode { Fill, Line, FillAndLine };

struct DrawState : PipelineState {
    Rasterizer rasterizer = Rasterizer::Halfspace;
    PolygonMode polygon_mode = PolygonMode::Fill;
    Color line_color{1.0f, 1.0f, 1.0f};
};

namespace detail {

// Memory a calling thread's draws reuse (scratch.h): after the first frames, a draw allocates nothing.
struct ChunkBuffers {
    ScratchBuffer items, spans, edges, bin_offsets, bin_index;
};
struct DrawScratch {
    ScratchBuffer vertices, projected, chunk_outputs, chunk_bins, tile_fragments;
    std::vector<ChunkBuffers> chunks;
};
inline DrawScratch& draw_scratch() {
    thread_local DrawScratch scratch;
    return scratch;
}

// Enough chunks to keep every thread busy through the front end, each big enough to be worth a task.
inline int chunk_count_for(std::size_t triangles, int threads) {
    constexpr std::size_t kMinChunk = 512;
    const std::size_t by_size = (triangles + kMinChunk - 1) / kMinChunk;
    return static_cast<int>(std::clamp<std::size_t>(by_size, 1, static_cast<std::size_t>(threads) * 8));
}

// Everything a tile's back end reads.
template <class S, Rasterizer R, bool kDepth, bool kPerspective, class Item>
struct TileJob {
    const S& shader;
    Framebuffer& fb;
    const TileGrid& grid;
    const ChunkOutput<Item>* outputs;
    const TileBins* bins;
    int chunk_count;
    bool fill, lines;
    Rgba8 line_color;
    unsigned long long* tile_fragments;

    // Deferred shading needs the less-than test to decide each pixel alone, and a colour write that only replaces.
    static constexpr bool kCanDefer = R == Rasterizer::Halfspace && kDepth && color_write_of<S>() == ColorWrite::Replace;

    void run(int t) const {
        const PixelRect tile = grid.rect(t);
        unsigned long long shaded = 0;
        if (fill) {
            if constexpr (R == Rasterizer::Halfspace) {
                if constexpr (kCanDefer) shaded = overdraw_expected(t, tile) ? run_deferred(t, tile) : run_immediate(t, tile);
                else shaded = run_immediate(t, tile);
            } else {
                for_each_item(t, [&](const Item& item) { shaded += fill_scanline<S, kDepth, kPerspective>(shader, item, tile, fb); });
            }
        }
        if (lines) {
            for (int c = 0; c < chunk_count; ++c) {
                const auto [first, last] = bins[c].of(t);
                for (const std::uint32_t* i = first; i != last; ++i) draw_triangle_edges(outputs[c].edges[*i], tile, fill, line_color, fb);
            }
        }
        tile_fragments[t] = shaded;
    }

    // Calls f(item) for each triangle of tile t, in submission order.
    template <class F>
    void for_each_item(int t, F&& f) const {
        for (int c = 0; c < chunk_count; ++c) {
            const auto [first, last] = bins[c].of(t);
            for (const std::uint32_t* i = first; i != last; ++i) f(outputs[c].items[*i]);
        }
    }

    // More triangle area than 2.5 times the tile: enough hidden pixels that finding each pixel's winner first, and
    // shading it once, beats shading every pixel that passes the test on the way.
    bool overdraw_expected(int t, const PixelRect& tile) const {
        const float tile_area = static_cast<float>((tile.x1 - tile.x0) * (tile.y1 - tile.y0));
        float sum = 0.0f;
        for_each_item(t, [&](const Item& item) { sum += std::min(item.tri.area, tile_area); });
        return sum > 2.5f * tile_area;
    }

    unsigned long long run_immediate(int t, const PixelRect& tile) const {
        CoarseDepth coarse;
        TileFill<S, kDepth, kPerspective, Item> visit(shader, fb, tile, coarse);
        for_each_item(t, [&](const Item& item) {
            visit.item = &item;
            rasterize_blocks(item.tri, tile, visit);
            visit.flush();  // before the next triangle tests depth against these pixels
        });
        return visit.shaded;
    }

    // Deferred shading: a depth pass finds the triangle on top at each pixel, then each triangle on top somewhere
    // shades just those pixels. The same triangle wins each pixel as in immediate mode (the last to pass the test),
    // at the same depth, so the image is the same; the count of fragments that passed is the same too.
    unsigned long long run_deferred(int t, const PixelRect& tile) const {
        thread_local TileWinners winners;
        thread_local ScratchBuffer won_buffer;
        winners.id.fill(TileWinners::kNone);
        CoarseDepth coarse;
        DepthPass<Item> depth(fb, tile, coarse, winners);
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
        TileFill<S, false, kPerspective, Item, true> shade(shader, fb, tile, coarse);
        shade.winners = &winners;
        std::uint32_t id = 0;
        for_each_item(t, [&](const Item& item) {
            if (won[id]) {
                shade.item = &item;
                shade.id = id;
                rasterize_blocks(item.tri, tile, shade);
                shade.flush();
            }
            ++id;
        });
        return depth.passed;
    }
};

// The tile's whole back end compiled twice: flatten inlines every stage into one function, which the target
// attribute then compiles for AVX2 (8 lanes in one register) or for baseline x86-64 (8 lanes in two SSE registers).
// Inlined library code takes the caller's target; out-of-line copies stay baseline, so nothing leaks to old CPUs.
template <class Job>
__attribute__((flatten)) void run_tile_baseline(const Job& job, int t) {
    job.run(t);
}
template <class Job>
__attribute__((flatten, target("avx2,fma"))) void run_tile_avx2(const Job& job, int t) {
    job.run(t);
}

template <class S, Rasterizer R, bool kDepth, bool kPerspective>
DrawStats draw_impl(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
                    Framebuffer& fb) {
    using V = typename S::Varyings;
    using Face = typename FaceOf<S>::type;
    constexpr int N = kFloatCount<V>;
    using Item = Prepared<N, Face, R, WantsDerivatives<S>>;
    const int width = fb.width(), height = fb.height();
    DrawStats stats;
    stats.triangles_in = triangles.size();
    if (width == 0 || height == 0 || triangles.empty()) return stats;
    const int threads = std::max(1, state.threads);
    DrawScratch& scratch = draw_scratch();

    // Vertex stage, then divide and viewport: once per vertex, shared by every triangle that uses it.
    VertexOut<V>* vertices = scratch.vertices.reserve<VertexOut<V>>(vertex_count);
    ProjectedVertex<N>* projected = scratch.projected.reserve<ProjectedVertex<N>>(vertex_count);
    const PixelRect viewport{0, 0, width, height};
    constexpr std::uint32_t kVertexChunk = 4096;
    parallel_for(static_cast<int>((vertex_count + kVertexChunk - 1) / kVertexChunk), threads, [&](int c) {
        const std::uint32_t end = std::min(vertex_count, static_cast<std::uint32_t>(c + 1) * kVertexChunk);
        for (std::uint32_t i = static_cast<std::uint32_t>(c) * kVertexChunk; i < end; ++i) {
            vertices[i] = shader.vertex(i);
            projected[i] = project<kPerspective>(vertices[i], viewport);
        }
    });

    // Front end and binning, a chunk of triangles per task.
    const bool fill = state.polygon_mode != PolygonMode::Line;
    const bool lines = state.polygon_mode != PolygonMode::Fill;
    const TileGrid grid(width, height);
    const int chunk_count = chunk_count_for(triangles.size(), threads);
    if (scratch.chunks.size() < static_cast<std::size_t>(chunk_count)) scratch.chunks.resize(static_cast<std::size_t>(chunk_count));
    ChunkOutput<Item>* outputs = scratch.chunk_outputs.reserve<ChunkOutput<Item>>(static_cast<std::size_t>(chunk_count));
    TileBins* bins = scratch.chunk_bins.reserve<TileBins>(static_cast<std::size_t>(chunk_count));
    parallel_for(chunk_count, threads, [&](int c) {
        const std::size_t begin = triangles.size() * static_cast<std::size_t>(c) / static_cast<std::size_t>(chunk_count);
        const std::size_t end = triangles.size() * static_cast<std::size_t>(c + 1) / static_cast<std::size_t>(chunk_count);
        ChunkBuffers& buffers = scratch.chunks[static_cast<std::size_t>(c)];
        ChunkOutput<Item>& out = *new (&outputs[c]) ChunkOutput<Item>{ScratchVector<Item>(buffers.items, end - begin),
                                                                      ScratchVector<TileSpan>(buffers.spans, end - begin),
                                                                      ScratchVector<TriangleEdges>(buffers.edges), DrawStats{}};
        run_front_end<S, R, kPerspective>(shader, vertices, projected, vertex_count, triangles.subspan(begin, end - begin), viewport, state.cull,
                                          lines, out);
        bins[c] = bin_items(grid, out.spans.data(), out.spans.size(), buffers.bin_offsets, buffers.bin_index);
    });
    stats.triangles_in = 0;
    for (int c = 0; c < chunk_count; ++c) stats += outputs[c].stats;

    // Back end, a tile per task; each tile walks the chunks in order.
    unsigned long long* tile_fragments = scratch.tile_fragments.reserve<unsigned long long>(static_cast<std::size_t>(grid.count()));
    const TileJob<S, R, kDepth, kPerspective, Item> job{shader, fb, grid, outputs, bins, chunk_count, fill, lines, to_rgba8(state.line_color),
                                                         tile_fragments};
    // Only a shader with a lane form gains enough from the AVX2 copy to be worth compiling it twice.
    auto run_tile = &run_tile_baseline<decltype(job)>;
    if constexpr (LaneShader<S>) {
        if (active_isa() == Isa::Avx2) run_tile = &run_tile_avx2<decltype(job)>;
    }
    parallel_for(grid.count(), threads, [&](int t) { run_tile(job, t); });
    for (int t = 0; t < grid.count(); ++t) stats.fragments_shaded += tile_fragments[t];
    return stats;
}

template <class S, Rasterizer R>
DrawStats draw_with(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
                    Framebuffer& fb) {
    const bool depth = state.depth_test;
    if (depth && state.perspective_correct) return draw_impl<S, R, true, true>(shader, vertex_count, triangles, state, fb);
    if (depth) return draw_impl<S, R, true, false>(shader, vertex_count, triangles, state, fb);
    if (state.perspective_correct) return draw_impl<S, R, false, true>(shader, vertex_count, triangles, state, fb);
    return draw_impl<S, R, false, false>(shader, vertex_count, triangles, state, fb);
}

}  // namespace detail

// Draws indexed triangles (indices into the shader's vertices [0, vertex_count)) into fb.
template <ShaderProgram S>
DrawStats draw(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
               Framebuffer& fb) {
    if (state.rasterizer == Rasterizer::Scanline)
        return detail::draw_with<S, Rasterizer::Scanline>(shader, vertex_count, triangles, state, fb);
    return detail::draw_with<S, Rasterizer::Halfspace>(shader, vertex_count, triangles, state, fb);
}

}  // namespace raster
