#include "raster/multisample.h"

#include "raster/error.h"
#include "raster/parallel.h"
#include "raster/tile_clear.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

namespace raster {
namespace {

SamplePattern make_pattern(std::initializer_list<glm::ivec2> offsets) {
    SamplePattern p;
    p.count = static_cast<int>(offsets.size());
    std::copy(offsets.begin(), offsets.end(), p.offset.begin());
    return p;
}

}  // namespace

bool is_valid_sample_count(int count) { return count == 1 || count == 2 || count == 4 || count == 8 || count == 16; }

const SamplePattern& standard_pattern(int count) {
    static const SamplePattern one = make_pattern({{0, 0}});
    static const SamplePattern two = make_pattern({{4, 4}, {-4, -4}});
    // llvmpipe's (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875), y up.
    static const SamplePattern four = make_pattern({{-2, 6}, {6, 2}, {-6, -2}, {2, -6}});
    static const SamplePattern eight = make_pattern({{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}});
    static const SamplePattern sixteen = make_pattern({{1, 1}, {-1, -3}, {-3, 2}, {4, -1}, {-5, -2}, {2, 5}, {5, 3}, {3, -5},
                                                       {-2, 6}, {0, -7}, {-4, -6}, {-6, 4}, {-8, 0}, {7, -4}, {6, 7}, {-7, -8}});
    switch (count) {
        case 2: return two;
        case 4: return four;
        case 8: return eight;
        case 16: return sixteen;
        default: return one;
    }
}

void MultisampleFramebuffer::resize(int width, int height, int count) {
    // Kept as they are when nothing changed: the frames that reuse them load every sample anyway.
    const std::size_t n = static_cast<std::size_t>(std::max(1, count));
    if (planes_.size() == n && planes_[0].width() == width && planes_[0].height() == height) return;
    planes_.resize(n);
    for (Framebuffer& p : planes_) p.resize(width, height);
}

namespace {

// A thread's samples of the tile it draws, for begin_tiles(): sample after sample, kTileSize pixels a row. A thread
// draws one tile at a time from begin_tile to end_tile, so one buffer a thread suffices.
struct TileSamples {
    std::vector<Rgba8> color;
    std::vector<float> depth;
    std::array<PlaneView, kMaxSamples> views;

    void place(const PixelRect& r, int count, int frame_width, int frame_height) {
        constexpr std::size_t kPixels = static_cast<std::size_t>(kTileSize) * kTileSize;
        const std::size_t n = kPixels * static_cast<std::size_t>(count);
        if (color.size() < n) {
            color.resize(n);
            depth.resize(n);
        }
        for (int k = 0; k < count; ++k) {
            const std::size_t first = kPixels * static_cast<std::size_t>(k);
            views[static_cast<std::size_t>(k)] = PlaneView(color.data() + first, depth.data() + first, kTileSize, r.x0, r.y0, frame_width, frame_height);
        }
    }
};

TileSamples& thread_tile_samples() {
    thread_local TileSamples samples;
    return samples;
}

// Every sample of rectangle r takes the pixel's colour and depth from `from`.
void load_rect(const PixelRect& r, const Framebuffer& from, std::span<const PlaneView> to) {
    const std::size_t w = static_cast<std::size_t>(r.x1 - r.x0);
    for (int y = r.y0; y < r.y1; ++y)
        for (const PlaneView& p : to) {
            std::memcpy(static_cast<void*>(p.color_at(r.x0, y)), from.color.row(y).data() + r.x0, w * sizeof(Rgba8));
            std::memcpy(p.depth_at(r.x0, y), from.depth.row(y).data() + r.x0, w * sizeof(float));
        }
}

// Every sample of rectangle r takes the cleared colour and depth.
void fill_rect(const PixelRect& r, const ClearedFrame& c, std::span<const PlaneView> to) {
    const std::size_t w = static_cast<std::size_t>(r.x1 - r.x0);
    for (const PlaneView& p : to) {
        fill_rows(r.y0, r.y1, w, c.color, [&](int y) { return p.color_at(r.x0, y); });
        fill_rows(r.y0, r.y1, w, c.depth, [&](int y) { return p.depth_at(r.x0, y); });
    }
}

// The mean of n samples, rounded, channel by channel: (sum + n / 2) / n, a shift as n is a power of two. Sums of at
// most 16 bytes fit 16 bits; 16 bytes at a time in lanes, the rest of a row one by one. The count is a template
// parameter, so that each row's sample pointers are found once and the sums stay in registers: over a span of planes,
// the resolve was 9% of a multisampled frame, and is 2.8% so.
template <int kSamples>
void resolve_rect_of(const PixelRect& r, const PlaneView* samples, Framebuffer& single) {
    using Bytes16 = std::uint8_t __attribute__((vector_size(16)));
    using Sums16 = std::uint16_t __attribute__((vector_size(32)));
    constexpr int kShift = std::countr_zero(static_cast<unsigned>(kSamples));
    const std::size_t bytes = static_cast<std::size_t>(r.x1 - r.x0) * sizeof(Rgba8);
    for (int y = r.y0; y < r.y1; ++y) {
        std::array<const std::uint8_t*, kSamples> in;
        for (int k = 0; k < kSamples; ++k) in[static_cast<std::size_t>(k)] = reinterpret_cast<const std::uint8_t*>(samples[k].color_at(r.x0, y));
        auto* out = reinterpret_cast<std::uint8_t*>(single.color.row(y).data() + r.x0);
        std::size_t i = 0;
        for (; i + 16 <= bytes; i += 16) {
            Sums16 sum = Sums16{} + static_cast<std::uint16_t>(kSamples / 2);
            for (const std::uint8_t* p : in) {
                Bytes16 v;
                std::memcpy(&v, p + i, sizeof v);
                sum += __builtin_convertvector(v, Sums16);
            }
            const Bytes16 mean = __builtin_convertvector(sum >> kShift, Bytes16);
            std::memcpy(out + i, &mean, sizeof mean);
        }
        for (; i < bytes; ++i) {
            unsigned sum = kSamples / 2;
            for (const std::uint8_t* p : in) sum += p[i];
            out[i] = static_cast<std::uint8_t>(sum >> kShift);
        }
        std::memcpy(single.depth.row(y).data() + r.x0, samples[0].depth_at(r.x0, y), static_cast<std::size_t>(r.x1 - r.x0) * sizeof(float));
    }
}

void resolve_rect(const PixelRect& r, std::span<const PlaneView> samples, Framebuffer& single) {
    switch (samples.size()) {
        case 1: return resolve_rect_of<1>(r, samples.data(), single);
        case 2: return resolve_rect_of<2>(r, samples.data(), single);
        case 4: return resolve_rect_of<4>(r, samples.data(), single);
        case 8: return resolve_rect_of<8>(r, samples.data(), single);
        default: return resolve_rect_of<16>(r, samples.data(), single);
    }
}

}  // namespace

std::array<PlaneView, kMaxSamples> MultisampleFramebuffer::plane_views() {
    std::array<PlaneView, kMaxSamples> views;
    for (std::size_t k = 0; k < planes_.size(); ++k) views[k] = PlaneView(planes_[k]);
    return views;
}

void MultisampleFramebuffer::load(const Framebuffer& single, int threads) {
    single_ = nullptr;
    tile_local_ = false;
    const TileGrid grid(single.width(), single.height());
    const auto views = plane_views();
    parallel_for(grid.count(), threads, [&](int t) { load_rect(grid.rect(t), single, {views.data(), planes_.size()}); });
}

void MultisampleFramebuffer::start(Framebuffer& single, int width, int height) {
    if (single.width() != width || single.height() != height)
        throw ContractError("multisampled frame of " + std::to_string(width) + " x " + std::to_string(height) +
                            " begun on a framebuffer of " + std::to_string(single.width()) + " x " + std::to_string(single.height()));
    single_ = &single;
    grid_ = TileGrid(single.width(), single.height());
    tiles_.assign(static_cast<std::size_t>(grid_.count()), TileState::Unloaded);
}

void MultisampleFramebuffer::begin(Framebuffer& single) {
    tile_local_ = false;
    start(single, planes_.empty() ? 0 : planes_[0].width(), planes_.empty() ? 0 : planes_[0].height());
}

void MultisampleFramebuffer::begin_tiles(Framebuffer& single, int count, std::optional<ClearedFrame> cleared) {
    if (count == 1 || !is_valid_sample_count(count))
        throw ContractError("a frame begun tile by tile has 2, 4, 8 or 16 samples per pixel, not " + std::to_string(count));
    tile_local_ = true;
    count_ = count;
    start(single, single.width(), single.height());
    held_.assign(tiles_.size(), nullptr);
    cleared_ = cleared;
}

RenderTarget MultisampleFramebuffer::target(bool sample_shading) {
    if (tile_local_ && single_) return {single_->width(), single_->height(), standard_pattern(count_), sample_shading, *this};
    return {planes_, standard_pattern(samples()), sample_shading, this};
}

const Framebuffer& MultisampleFramebuffer::plane(int s) const {
    if (tile_local_) throw ContractError("a multisampled frame begun tile by tile keeps no plane to read");
    return planes_[static_cast<std::size_t>(s)];
}

void MultisampleFramebuffer::begin_tile(int tile) {
    if (!single_) return;
    TileState& state = tiles_[static_cast<std::size_t>(tile)];
    if (tile_local_) {
        if (state != TileState::Unloaded)
            throw ContractError("a multisampled frame begun tile by tile reached tile " + std::to_string(tile) +
                                " again after its resolve: draw it in one submission, or begin() it");
        TileSamples& buffer = thread_tile_samples();
        const PixelRect r = grid_.rect(tile);
        buffer.place(r, count_, grid_.width, grid_.height);
        const std::span<const PlaneView> views{buffer.views.data(), static_cast<std::size_t>(count_)};
        if (cleared_) fill_rect(r, *cleared_, views);
        else load_rect(r, *single_, views);
        held_[static_cast<std::size_t>(tile)] = buffer.views.data();
    } else if (state == TileState::Unloaded) {
        const auto views = plane_views();
        load_rect(grid_.rect(tile), *single_, {views.data(), planes_.size()});
    }
    state = TileState::Drawn;
}

void MultisampleFramebuffer::end_tile(int tile) {
    if (!single_) return;
    const std::size_t t = static_cast<std::size_t>(tile);
    if (tile_local_) {
        resolve_rect(grid_.rect(tile), {held_[t], static_cast<std::size_t>(count_)}, *single_);
        held_[t] = nullptr;
    } else {
        const auto views = plane_views();
        resolve_rect(grid_.rect(tile), {views.data(), planes_.size()}, *single_);
    }
    tiles_[t] = TileState::Resolved;
}

const PlaneView* MultisampleFramebuffer::tile_planes(int tile) const {
    return tile_local_ && single_ ? held_[static_cast<std::size_t>(tile)] : nullptr;
}

std::optional<float> MultisampleFramebuffer::depth_bound(int /*tile*/) const {
    // Held by tiles, a tile is drawn by one submission, from the cleared start: no depth it stores exceeds the clear's.
    return tile_local_ && single_ && cleared_ ? std::optional(cleared_->depth) : std::nullopt;
}

void MultisampleFramebuffer::load_all(int threads) {
    if (!single_) return;
    if (tile_local_) throw ContractError("a multisampled frame begun tile by tile has no planes to load: begin() it to draw lines or points");
    const auto views = plane_views();
    parallel_for(grid_.count(), threads, [&](int t) {
        TileState& state = tiles_[static_cast<std::size_t>(t)];
        if (state == TileState::Unloaded) load_rect(grid_.rect(t), *single_, {views.data(), planes_.size()});
        state = TileState::Drawn;  // what comes next may draw anywhere
    });
}

void MultisampleFramebuffer::resolve(Framebuffer& single, int threads) {
    const TileGrid grid(single.width(), single.height());
    if (single_ && single_ != &single) throw ContractError("a multisampled frame begun on one framebuffer is resolved into another");
    // Begun tile by tile, every tile drawn was resolved when its submission was done with it; a cleared frame's
    // others are cleared now.
    if (tile_local_ && cleared_ && single_) {
        clear_tiles(grid, *cleared_, single, threads, [&](int t) { return tiles_[static_cast<std::size_t>(t)] == TileState::Unloaded; });
        cleared_.reset();
    }
    if (!tile_local_) {
        const auto views = plane_views();
        parallel_for(grid.count(), threads, [&](int t) {
            if (!single_ || tiles_[static_cast<std::size_t>(t)] == TileState::Drawn)
                resolve_rect(grid.rect(t), {views.data(), planes_.size()}, single);
        });
    }
    single_ = nullptr;
}

}  // namespace raster
