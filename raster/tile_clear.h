// Framebuffer::clear done tile by tile, for a frame whose draws are submitted through these hooks: each tile is
// cleared when a submission first reaches it, on the thread about to draw it, so the draw finds its pixels in cache
// rather than written out to memory by a whole-frame clear and read back; and the back end knows the tile's depth
// without reading it (depth_bound). finish() clears the tiles no draw reached.
#pragma once

#include "raster/framebuffer.h"
#include "raster/tile_hooks.h"
#include "raster/tiles.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace raster {

// A frame's start as Framebuffer::clear leaves it: the colour, and the depth as stored (pipeline_state.h).
struct ClearedFrame {
    Rgba8 color;
    float depth = 1.0f;
};

// Rectangle r of fb takes the cleared colour and depth.
void clear_rect(const PixelRect& r, const ClearedFrame& c, Framebuffer& fb);

// Between begin() and finish(), fb is drawn only by submissions to RenderTarget(fb, &hooks) (filled triangles, lines
// drawn with them included); a pixel of it is not to be read or written otherwise.
class TileClear final : public TileHooks {
public:
    void begin(Framebuffer& fb, const ClearedFrame& cleared);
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
