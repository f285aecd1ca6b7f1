#include "raster/multisample.h"

#include "raster/error.h"
#include "raster/parallel.h"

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

void MultisampleFramebuffer::load(const Framebuffer& single, int threads) {
    single_ = nullptr;
    const TileGrid grid(single.width(), single.height());
    parallel_for(grid.count(), threads, [&](int t) { load_rect(grid.rect(t), single); });
}

void MultisampleFramebuffer::begin(Framebuffer& single) {
    if (planes_.empty() || single.width() != planes_[0].width() || single.height() != planes_[0].height())
        throw ContractError("multisampled frame of " + std::to_string(planes_.empty() ? 0 : planes_[0].width()) + " x " +
                            std::to_string(planes_.empty() ? 0 : planes_[0].height()) + " begun on a framebuffer of " +
                            std::to_string(single.width()) + " x " + std::to_string(single.height()));
    single_ = &single;
    grid_ = TileGrid(single.width(), single.height());
    tiles_.assign(static_cast<std::size_t>(grid_.count()), TileState::Unloaded);
}

void MultisampleFramebuffer::load_rect(const PixelRect& r, const Framebuffer& from) {
    const std::size_t w = static_cast<std::size_t>(r.x1 - r.x0);
    for (int y = r.y0; y < r.y1; ++y)
        for (Framebuffer& p : planes_) {
            std::memcpy(static_cast<void*>(p.color.row(y).data() + r.x0), from.color.row(y).data() + r.x0, w * sizeof(Rgba8));
            std::memcpy(p.depth.row(y).data() + r.x0, from.depth.row(y).data() + r.x0, w * sizeof(float));
        }
}

void MultisampleFramebuffer::begin_tile(int tile) {
    if (!single_) return;
    TileState& state = tiles_[static_cast<std::size_t>(tile)];
    if (state == TileState::Unloaded) load_rect(grid_.rect(tile), *single_);
    state = TileState::Drawn;
}

void MultisampleFramebuffer::end_tile(int tile) {
    if (!single_) return;
    resolve_rect(grid_.rect(tile), *single_);
    tiles_[static_cast<std::size_t>(tile)] = TileState::Resolved;
}

void MultisampleFramebuffer::load_all(int threads) {
    if (!single_) return;
    parallel_for(grid_.count(), threads, [&](int t) {
        TileState& state = tiles_[static_cast<std::size_t>(t)];
        if (state == TileState::Unloaded) load_rect(grid_.rect(t), *single_);
        state = TileState::Drawn;  // what comes next may draw anywhere
    });
}

// The mean of n samples, rounded, channel by channel: (sum + n / 2) / n, a shift as n is a power of two. Sums of at
// most 16 bytes fit 16 bits; 16 bytes at a time in lanes, the rest of a row one by one.
void MultisampleFramebuffer::resolve_rect(const PixelRect& r, Framebuffer& single) const {
    using Bytes16 = std::uint8_t __attribute__((vector_size(16)));
    using Sums16 = std::uint16_t __attribute__((vector_size(32)));
    const unsigned n = static_cast<unsigned>(planes_.size());
    const int shift = std::countr_zero(n);
    const std::size_t bytes = static_cast<std::size_t>(r.x1 - r.x0) * sizeof(Rgba8);
    for (int y = r.y0; y < r.y1; ++y) {
        auto* out = reinterpret_cast<std::uint8_t*>(single.color.row(y).data() + r.x0);
        std::size_t i = 0;
        for (; i + 16 <= bytes; i += 16) {
            Sums16 sum = Sums16{} + static_cast<std::uint16_t>(n / 2);
            for (const Framebuffer& p : planes_) {
                Bytes16 in;
                std::memcpy(&in, reinterpret_cast<const std::uint8_t*>(p.color.row(y).data() + r.x0) + i, sizeof in);
                sum += __builtin_convertvector(in, Sums16);
            }
            const Bytes16 mean = __builtin_convertvector(sum >> shift, Bytes16);
            std::memcpy(out + i, &mean, sizeof mean);
        }
        for (; i < bytes; ++i) {
            unsigned sum = n / 2;
            for (const Framebuffer& p : planes_) sum += reinterpret_cast<const std::uint8_t*>(p.color.row(y).data() + r.x0)[i];
            out[i] = static_cast<std::uint8_t>(sum >> shift);
        }
        std::memcpy(single.depth.row(y).data() + r.x0, planes_[0].depth.row(y).data() + r.x0, static_cast<std::size_t>(r.x1 - r.x0) * sizeof(float));
    }
}

void MultisampleFramebuffer::resolve(Framebuffer& single, int threads) {
    const TileGrid grid(single.width(), single.height());
    if (single_ && single_ != &single) throw ContractError("a multisampled frame begun on one framebuffer is resolved into another");
    parallel_for(grid.count(), threads, [&](int t) {
        if (!single_ || tiles_[static_cast<std::size_t>(t)] == TileState::Drawn) resolve_rect(grid.rect(t), single);
    });
    single_ = nullptr;
}

}  // namespace raster
