// A frame's draws as one submission: the vertex stage of every draw runs as one parallel loop, then the front end and
// binning of every draw, then each tile runs every draw's back end in submission order. A frame of many meshes thus
// waits at three barriers, not three per mesh, and a tile with a heavy mesh in it balances against the rest of the
// frame instead of against that mesh alone. The image is the one that drawing them one by one gives: a tile sees the
// same triangles in the same order either way.
#pragma once

#include "raster/draw.h"
#include "raster/parallel.h"
#include "raster/tiles.h"

#include <algorithm>
#include <memory>
#include <vector>

namespace raster {

class DrawBatch {
public:
    // Draws go into the target (a framebuffer, or the samples of a multisampled one) on up to `threads` threads when
    // submitted. The target's planes must outlive the batch.
    DrawBatch(const RenderTarget& target, int threads) : target_(target), threads_(std::max(1, threads)) {}
    DrawBatch(const DrawBatch&) = delete;
    DrawBatch& operator=(const DrawBatch&) = delete;
    ~DrawBatch() { clear(); }

    // Queues a draw, as raster::draw would draw it. The shader is copied; the triangles and whatever the shader points
    // to (its mesh, its texture) must stay alive until submit().
    template <ShaderProgram S>
    void add(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state) {
        draws_.push_back(prepare_draw(shader, vertex_count, triangles, state, target_, threads_));
    }

    // Runs every queued draw and empties the batch. Call it before drawing anything else into fb.
    DrawStats submit() {
        run_together(&Draw::vertex_tasks, &Draw::vertex_task);
        run_together(&Draw::front_tasks, &Draw::front_task);
        // Every draw has the same tiles, those of fb: a tile goes through the draws in order.
        const int tiles = draws_.empty() ? 0 : TileGrid(target_.width, target_.height).count();
        parallel_for(tiles, threads_, [&](int t) {
            bool reached = false;
            for (const auto& d : draws_) reached = reached || (t < d->tile_tasks() && d->reaches_tile(t));
            if (reached) target_.begin_tile(t);
            for (const auto& d : draws_)
                if (t < d->tile_tasks()) d->tile_task(t);
            if (reached) target_.end_tile(t);
        });
        DrawStats stats;
        for (const auto& d : draws_) stats += d->stats();
        clear();
        return stats;
    }

    bool empty() const { return draws_.empty(); }

private:
    using Draw = PreparedDraw;

    // One stage of every draw as one parallel loop over all their tasks.
    void run_together(int (Draw::*tasks)() const, void (Draw::*task)(int) const) {
        first_task_.clear();
        int total = 0;
        for (const auto& d : draws_) {
            first_task_.push_back(total);
            total += ((*d).*tasks)();
        }
        parallel_for(total, threads_, [&](int i) {
            // The draw owning task i: the last one starting at or before i (a draw with no task shares its start).
            const auto d = static_cast<std::size_t>(std::upper_bound(first_task_.begin(), first_task_.end(), i) - first_task_.begin() - 1);
            ((*draws_[d]).*task)(i - first_task_[d]);
        });
    }

    // Newest first, so that the pool hands the next frame's first draw the scratch this frame's first draw grew.
    void clear() {
        while (!draws_.empty()) draws_.pop_back();
    }

    RenderTarget target_;
    int threads_;
    std::vector<std::unique_ptr<Draw>> draws_;
    std::vector<int> first_task_;
};

}  // namespace raster
