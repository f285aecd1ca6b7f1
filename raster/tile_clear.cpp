#include "raster/tile_clear.h"

#include "raster/error.h"
#include "raster/parallel.h"

namespace raster {

void TileClear::begin(Framebuffer& fb, const ClearedFrame& cleared) {
    fb_ = &fb;
    grid_ = TileGrid(fb.width(), fb.height());
    cleared_ = cleared;
    tiles_.assign(static_cast<std::size_t>(grid_.count()), TileState::Pending);
}

void clear_rect(const PixelRect& r, const ClearedFrame& c, Framebuffer& fb) {
    const std::size_t w = static_cast<std::size_t>(r.x1 - r.x0);
    fill_rows(r.y0, r.y1, w, c.color, [&](int y) { return fb.color.row(y).data() + r.x0; });
    fill_rows(r.y0, r.y1, w, c.depth, [&](int y) { return fb.depth.row(y).data() + r.x0; });
}

RenderTarget TileClear::target() {
    if (!fb_) throw ContractError("a frame cleared tile by tile has no target before it begins");
    return RenderTarget(*fb_, this);
}

void TileClear::finish(int threads) {
    if (!fb_) throw ContractError("a frame cleared tile by tile was finished before it began");
    parallel_for(grid_.count(), threads, [&](int t) {
        if (tiles_[static_cast<std::size_t>(t)] == TileState::Pending) clear_rect(grid_.rect(t), cleared_, *fb_);
    });
    fb_ = nullptr;
}

void TileClear::begin_tile(int tile) {
    if (!fb_) return;
    TileState& state = tiles_[static_cast<std::size_t>(tile)];
    if (state != TileState::Pending) return;
    clear_rect(grid_.rect(tile), cleared_, *fb_);
    state = TileState::Cleared;
}

void TileClear::end_tile(int tile) {
    if (fb_) tiles_[static_cast<std::size_t>(tile)] = TileState::Drawn;
}

std::optional<float> TileClear::depth_bound(int tile) const {
    // A later submission finds the tile as earlier ones left it: a bound read from it may be tighter.
    if (fb_ && tiles_[static_cast<std::size_t>(tile)] == TileState::Cleared) return cleared_.depth;
    return std::nullopt;
}

}  // namespace raster
