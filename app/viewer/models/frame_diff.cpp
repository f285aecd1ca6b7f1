#include "app/viewer/models/frame_diff.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace app::viewer {

namespace {

raster::Rgba8 ramp(int d) {
    if (d <= 0) return {0, 0, 0, 255};
    struct Stop {
        float t;
        std::array<float, 3> c;
    };
    // t = log2(d) / log2(255): 1 -> 0, 4 -> 0.25, 16 -> 0.5, 64 -> 0.75 (near enough), 255 -> 1.
    static constexpr std::array<Stop, 5> kStops{{{0.0f, {90, 30, 140}},
                                                 {0.25f, {40, 80, 255}},
                                                 {0.5f, {0, 230, 230}},
                                                 {0.75f, {255, 230, 0}},
                                                 {1.0f, {255, 0, 0}}}};
    const float t = std::clamp(std::log2(static_cast<float>(std::min(d, 255))) / std::log2(255.0f), 0.0f, 1.0f);
    std::size_t i = 0;
    while (i + 2 < kStops.size() && t > kStops[i + 1].t) ++i;
    const Stop& a = kStops[i];
    const Stop& b = kStops[i + 1];
    const float s = std::clamp((t - a.t) / (b.t - a.t), 0.0f, 1.0f);
    auto mix = [&](std::size_t c) { return static_cast<std::uint8_t>(std::lround(a.c[c] + s * (b.c[c] - a.c[c]))); };
    return {mix(0), mix(1), mix(2), 255};
}

}  // namespace

// Looked up, not computed: the heatmap and the overdraw view colour every pixel of every frame.
raster::Rgba8 diff_color(int d) {
    static const std::array<raster::Rgba8, 256> table = [] {
        std::array<raster::Rgba8, 256> t{};
        for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = ramp(i);
        return t;
    }();
    return table[static_cast<std::size_t>(std::clamp(d, 0, 255))];
}

void overdraw_heat(const raster::Image<raster::Rgba8>& counts, raster::Image<raster::Rgba8>& heat) {
    heat.resize(counts.width(), counts.height());
    for (std::size_t i = 0; i < counts.size(); ++i) heat.data()[i] = diff_color(std::min(255, 32 * counts.data()[i].r));
}

FrameDiff compare_frames(const raster::Image<raster::Rgba8>& cpu, const raster::Image<raster::Rgba8>& gl,
                         const raster::Image<float>* cpu_depth, const raster::Image<float>* gl_depth,
                         raster::Image<raster::Rgba8>* heatmap) {
    FrameDiff diff;
    if (cpu.width() != gl.width() || cpu.height() != gl.height() || cpu.size() == 0) return diff;
    const bool depths = cpu_depth && gl_depth && cpu_depth->size() == cpu.size() && gl_depth->size() == cpu.size();
    if (heatmap) heatmap->resize(cpu.width(), cpu.height());
    double squares = 0.0;
    for (std::size_t i = 0; i < cpu.size(); ++i) {
        const raster::Rgba8 a = cpu.data()[i], b = gl.data()[i];
        const int dr = std::abs(int{a.r} - int{b.r}), dg = std::abs(int{a.g} - int{b.g}), db = std::abs(int{a.b} - int{b.b});
        const int d = std::max({dr, dg, db});
        squares += double(dr * dr + dg * dg + db * db);
        diff.max_diff = std::max(diff.max_diff, d);
        diff.differing += d > 0;
        diff.beyond_one += d > 1;
        if (depths) diff.coverage_mismatch += (cpu_depth->data()[i] < 1.0f) != (gl_depth->data()[i] < 1.0f);
        if (heatmap) heatmap->data()[i] = diff_color(d);
    }
    diff.valid = true;
    diff.pixels = static_cast<long>(cpu.size());
    if (!depths) diff.coverage_mismatch = -1;
    diff.rmse = std::sqrt(squares / (3.0 * static_cast<double>(cpu.size())));
    diff.psnr_db = diff.rmse > 0.0 ? 20.0 * std::log10(255.0 / diff.rmse) : std::numeric_limits<double>::infinity();
    return diff;
}

}  // namespace app::viewer
