// Framebuffer::clear done tile by tile, for a frame whose draws are submitted through these hooks: each tile is
// cleared when a submission first reaches it, on the thread about to draw it, so the draw finds its pixels in cache
// rather than written out to memory by a whole-frame clear and read back; and the back end knows the tile's depth
// without reading it (depth_bound). finish() clears the tiles no draw reached.
#pragma once

#include "raster/framebuffer.h"
#include "raster/multisample.h"
#include "raster/tile_hooks.h"
#include "raster/tiles.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace raster {

// Rectangle r of fb takes the cleared colour and depth.
void clear_rect(const PixelRect& r, const ClearedFrame& c, Framebuffer& fb);

// The tiles of `grid` for which pending(t) holds take the cleared colour and depth, on up to `threads` threads. A row
// of tiles is cleared by runs of such tiles side by side: tile by tile, rows of 64 pixels, a frame drawn small (most
// tiles unreached) took 3% longer than with the whole frame's clear.
void clear_tiles(const TileGrid& grid, const ClearedFrame& c, Framebuffer& fb, int threads, const std::function<bool(int)>& pending);

// Between begin() and finish(), fb is drawn only by submissions to target(): their triangles, and the edges a
// polygon mode draws with them. Nothing else reads or writes it (raster::draw_lines and draw_points included: they
// reach no tile's hooks). A begin() before finish() starts a new frame, and the tiles left of the last are not
// cleared.
class TileClear final : public TileHooks {
public:
    void begin(Framebuffer& fb, const ClearedFrame& cleared);
    // Where the draws go: begin()'s framebuffer, with these hooks.
    RenderTarget target();
    // Clears the tiles no draw reached: fb is then as Framebuffer::clear and the draws would have left it.
    void finish(int threads);

    void begin_tile(int tile) override;
    void end_tile(int tile) override;
    std::optional<float> depth_bound(int tile) const override;

private:
    // Waiting for its clear; cleared by the submission now drawing it; cleared and drawn.
    enum class TileState : std::uint8_t { Pending, Cleared, Drawn };
    Framebuffer* fb_ = nullptr;
    TileGrid grid_{0, 0};
    ClearedFrame cleared_;
    std::vector<TileState> tiles_;
};

}  // namespace raster
