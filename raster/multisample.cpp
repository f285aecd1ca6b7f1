#include "raster/multisample.h"

#include "raster/parallel.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

namespace raster {
namespace {

SamplePattern make_pattern(std::initializer_list<glm::ivec2> offsets) {
    SamplePattern p;
    p.count = static_cast<int>(offsets.size());
    std::copy(offsets.begin(), offsets.end(), p.offset.begin());
    return p;
}

constexpr int kBandRows = 16;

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
    const int h = single.height();
    const std::size_t w = static_cast<std::size_t>(single.width());
    parallel_for((h + kBandRows - 1) / kBandRows, threads, [&](int band) {
        for (int y = band * kBandRows; y < std::min(h, (band + 1) * kBandRows); ++y)
            for (Framebuffer& p : planes_) {
                std::memcpy(static_cast<void*>(p.color.row(y).data()), single.color.row(y).data(), w * sizeof(Rgba8));
                std::memcpy(p.depth.row(y).data(), single.depth.row(y).data(), w * sizeof(float));
            }
    });
}

void MultisampleFramebuffer::resolve(Framebuffer& single, int threads) const {
    const int h = single.height();
    const std::size_t w = static_cast<std::size_t>(single.width());
    // The mean of n samples, rounded, channel by channel: (sum + n / 2) / n, a shift as n is a power of two. Sums of
    // at most 16 bytes fit 16 bits; a run of bytes at a time, so that the loops are plain lane arithmetic.
    const unsigned n = static_cast<unsigned>(planes_.size());
    const int shift = std::countr_zero(n);
    constexpr std::size_t kRun = 256;
    parallel_for((h + kBandRows - 1) / kBandRows, threads, [&](int band) {
        for (int y = band * kBandRows; y < std::min(h, (band + 1) * kBandRows); ++y) {
            auto* out = reinterpret_cast<std::uint8_t*>(single.color.row(y).data());
            const std::size_t bytes = w * sizeof(Rgba8);
            for (std::size_t begin = 0; begin < bytes; begin += kRun) {
                const std::size_t count = std::min(kRun, bytes - begin);
                std::uint16_t sum[kRun];
                std::fill(sum, sum + count, static_cast<std::uint16_t>(n / 2));
                for (const Framebuffer& p : planes_) {
                    const auto* in = reinterpret_cast<const std::uint8_t*>(p.color.row(y).data()) + begin;
                    for (std::size_t i = 0; i < count; ++i) sum[i] = static_cast<std::uint16_t>(sum[i] + in[i]);
                }
                for (std::size_t i = 0; i < count; ++i) out[begin + i] = static_cast<std::uint8_t>(sum[i] >> shift);
            }
            std::memcpy(single.depth.row(y).data(), planes_[0].depth.row(y).data(), w * sizeof(float));
        }
    });
}

}  // namespace raster
