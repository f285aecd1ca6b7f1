#include "app/headless/aov_files.h"

#include "app/io/exr_io.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace app {
namespace fs = std::filesystem;

namespace {

using Channel = ExrChannel;

// Channel names that common readers take without a mapping: one scalar as luminance Y (OpenCV, imageio), vectors as
// R, G, B.
std::vector<Channel> channels_of(const AovBuffers& b, Aov aov) {
    constexpr auto F = Channel::Type::Float;
    constexpr auto U = Channel::Type::Uint;
    const auto vector3 = [](const raster::Image<glm::vec3>& image) {
        const float* p = &image.data()->x;
        return std::vector<Channel>{{"R", F, p, sizeof(glm::vec3)}, {"G", F, p + 1, sizeof(glm::vec3)}, {"B", F, p + 2, sizeof(glm::vec3)}};
    };
    switch (aov) {
        case Aov::Depth: return {{"Y", F, b.depth.data(), sizeof(float)}};
        case Aov::Normal: return vector3(b.normal);
        case Aov::Position: return vector3(b.position);
        case Aov::Uv: {
            const float* p = &b.uv.data()->x;
            return {{"R", F, p, sizeof(glm::vec2)}, {"G", F, p + 1, sizeof(glm::vec2)}};
        }
        case Aov::MeshId: return {{"Y", U, b.mesh_id.data(), sizeof(std::uint32_t)}};
        case Aov::TriangleId: return {{"Y", U, b.triangle_id.data(), sizeof(std::uint32_t)}};
    }
    return {};
}

std::uint16_t to_16(double v) { return static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0, 1.0) * 65535.0)); }

// What maps `value(i)` over the covered pixels onto 0..1: (lo, 1 / (hi - lo)); a single value maps to 0.
template <class Value>
std::pair<double, double> offset_and_scale_over_covered(const AovBuffers& b, Value value) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < b.covered.size(); ++i)
        if (b.covered.data()[i]) {
            lo = std::min(lo, double(value(i)));
            hi = std::max(hi, double(value(i)));
        }
    return {lo, hi > lo ? 1.0 / (hi - lo) : 0.0};
}

// A colour of its own for each id: the golden ratio's steps around the hue circle, kept away from black.
void id_color(std::uint32_t id, std::uint16_t* rgb) {
    const double hue = std::fmod(static_cast<double>(id) * 0.618033988749895, 1.0) * 6.0;
    const double shade = 0.55 + 0.45 * static_cast<double>((id * 2654435761u) >> 30) / 3.0;
    for (int c = 0; c < 3; ++c) {
        const double h = std::fmod(hue + 4.0 - 2.0 * c, 6.0);  // red, green, blue sectors 2 apart
        const double v = std::clamp(std::abs(h - 3.0) - 1.0, 0.0, 1.0);
        rgb[c] = to_16(shade * (0.25 + 0.75 * v));
    }
}

}  // namespace

fs::path aov_path(const fs::path& frame, Aov aov, const char* extension) {
    return frame.parent_path() / (frame.stem().string() + "." + std::string(aov_name(aov)) + extension);
}

Image16 aov_preview(const AovBuffers& b, Aov aov) {
    Image16 out;
    out.width = b.covered.width();
    out.height = b.covered.height();
    out.channels = aov == Aov::Depth ? 1 : 3;
    const std::size_t n = b.covered.size();
    out.samples.assign(n * static_cast<std::size_t>(out.channels), 0);
    std::uint16_t* s = out.samples.data();
    switch (aov) {
        case Aov::Depth: {
            const auto [lo, scale] = offset_and_scale_over_covered(b, [&](std::size_t i) { return b.depth.data()[i]; });
            for (std::size_t i = 0; i < n; ++i) s[i] = b.covered.data()[i] ? to_16((double(b.depth.data()[i]) - lo) * scale) : 65535;
            break;
        }
        case Aov::Normal:
            for (std::size_t i = 0; i < n; ++i)
                if (b.covered.data()[i])
                    for (int c = 0; c < 3; ++c) s[3 * i + c] = to_16(0.5 + 0.5 * double(b.normal.data()[i][c]));
            break;
        case Aov::Position:
            for (int c = 0; c < 3; ++c) {
                const auto [lo, scale] = offset_and_scale_over_covered(b, [&](std::size_t i) { return b.position.data()[i][c]; });
                for (std::size_t i = 0; i < n; ++i)
                    if (b.covered.data()[i]) s[3 * i + c] = to_16((double(b.position.data()[i][c]) - lo) * scale);
            }
            break;
        case Aov::Uv:
            for (std::size_t i = 0; i < n; ++i)
                if (b.covered.data()[i])
                    for (int c = 0; c < 2; ++c) s[3 * i + c] = to_16(double(b.uv.data()[i][c]));
            break;
        case Aov::MeshId:
        case Aov::TriangleId: {
            const raster::Image<std::uint32_t>& ids = aov == Aov::MeshId ? b.mesh_id : b.triangle_id;
            for (std::size_t i = 0; i < n; ++i)
                if (b.covered.data()[i]) id_color(ids.data()[i], s + 3 * i);
            break;
        }
    }
    return out;
}

std::vector<fs::path> write_aov_files(const fs::path& frame, const AovBuffers& b, bool previews, PngCompression png) {
    std::vector<fs::path> written;
    try {
        for (const auto& [name, aov] : kAovNames) {
            if (!b.set.has(aov)) continue;
            const fs::path exr = aov_path(frame, aov, ".exr");
            write_exr(exr, b.covered.width(), b.covered.height(), channels_of(b, aov));
            written.push_back(exr);
            if (previews) {
                const fs::path preview = aov_path(frame, aov, ".png");
                const std::vector<std::uint8_t> bytes = encode_png16(aov_preview(b, aov), png);
                write_file_atomically(preview, bytes.data(), bytes.size());
                written.push_back(preview);
            }
        }
    } catch (...) {
        // All of a frame's buffers or none: a set with a hole would pass for a whole one.
        for (const fs::path& p : written) {
            std::error_code ignored;
            fs::remove(p, ignored);
        }
        throw;
    }
    return written;
}

}  // namespace app
