#include "app/render/renderer.h"

#include "app/render/render_2d.h"
#include "app/render/render_3d.h"
#include "app/scene/camera.h"

#include "raster/texture.h"

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>

namespace app {
namespace {

// --srgb: the frame holds linear colour; a screen expects sRGB. Done on the 8-bit frame by a table (the darkest
// linear steps land 13 sRGB levels apart); the data views (depth, normals, overdraw) are left as they are.
void encode_srgb(raster::Framebuffer& frame) {
    static const std::array<std::uint8_t, 256> table = [] {
        std::array<std::uint8_t, 256> t{};
        for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = raster::to_rgba8(raster::Color(raster::linear_to_srgb(static_cast<float>(i) / 255.0f))).r;
        return t;
    }();
    for (std::size_t i = 0; i < frame.color.size(); ++i) {
        raster::Rgba8& p = frame.color.data()[i];
        p = {table[p.r], table[p.g], table[p.b], p.a};
    }
}

}  // namespace

FrameStats render_frame(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                        raster::Framebuffer& frame, bool keep_size) {
    const auto start = std::chrono::steady_clock::now();
    if (!keep_size) frame.resize(scene.width, scene.height);
    // Overdraw counts fragments in the red channel, so it starts from black.
    const raster::DepthMode depth_mode = raster_depth_mode(settings.depth);
    const raster::Color background = settings.view == ViewMode::Overdraw ? raster::Color(0.0f) : scene.background;
    // A frame of 3D alone is cleared by render_3d, which can clear it a tile at a time as its draws reach the tiles.
    const bool only_3d = scene.draws.empty() && scene.has_3d();
    if (!only_3d) frame.clear(background, settings.thread_count(), depth_mode);
    FrameStats stats;
    if (!scene.draws.empty()) {
        const Frame2D flat = render_2d(scene, frame.width(), frame.height());
        for (std::size_t i = 0; i < flat.color.size(); ++i) {
            frame.color.data()[i] = raster::to_rgba8(flat.color.data()[i]);
            // NDC z to window depth, as the 3D pipeline keeps it: (z + 1) / 2, or reversed, minus (1 - z) / 2.
            const float z = flat.depth.data()[i];
            frame.depth.data()[i] = depth_mode == raster::DepthMode::Reversed ? (z - 1.0f) * 0.5f : z * 0.5f + 0.5f;
        }
    }
    if (scene.has_3d()) stats = render_3d(scene, camera, settings, frame, only_3d ? std::optional(background) : std::nullopt);
    const bool shaded = settings.view == ViewMode::Shaded || settings.view == ViewMode::Wireframe || settings.view == ViewMode::ShadedWireframe;
    if (settings.srgb && shaded) encode_srgb(frame);
    stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

}  // namespace app
