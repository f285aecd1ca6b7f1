#include "raster/tile_clear.h"

#include "raster/error.h"
#include "raster/parallel.h"

namespace raster {

void clear_rect(const PixelRect& r, const ClearedFrame& c, Framebuffer& fb) {
    const std::size_t w = static_cast<std::size_t>(r.x1 - r.x0);
    fill_rows(r.y0, r.y1, w, c.color, [&](int y) { return fb.color.row(y).data() + r.x0; });
    fill_rows(r.y0, r.y1, w, c.depth, [&](int y) { return fb.depth.row(y).data() + r.x0; });
}

void clear_tiles(const TileGrid& grid, const ClearedFrame& c, Framebuffer& fb, int threads, const std::function<bool(int)>& pending) {
    parallel_for(grid.rows, threads, [&](int row) {
        const int first = row * grid.columns, last = first + grid.columns;
        for (int t = first; t < last;) {
            if (!pending(t)) {
                ++t;
                continue;
            }
            int end = t + 1;
            while (end < last && pending(end)) ++end;
            const PixelRect a = grid.rect(t), b = grid.rect(end - 1);
            clear_rect({a.x0, a.y0, b.x1, b.y1}, c, fb);
            t = end;
        }
    });
}

void TileClear::begin(Framebuffer& fb, const ClearedFrame& cleared) {
    fb_ = &fb;
    grid_ = TileGrid(fb.width(), fb.height());
    cleared_ = cleared;
    tiles_.assign(static_cast<std::size_t>(grid_.count()), TileState::Pending);
}

RenderTarget TileClear::target() {
    if (!fb_) throw ContractError("a frame cleared tile by tile has no target before it begins");
    return RenderTarget(*fb_, this);
}

void TileClear::finish(int threads) {
    if (!fb_) throw ContractError("a frame cleared tile by tile was finished before it began");
    clear_tiles(grid_, cleared_, *fb_, threads, [&](int t) { return tiles_[static_cast<std::size_t>(t)] == TileState::Pending; });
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
