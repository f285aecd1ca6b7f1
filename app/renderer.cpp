#include "app/renderer.h"

#include "app/render_2d.h"
#include "app/render_3d.h"

#include <chrono>

namespace app {

FrameStats render_frame(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                        raster::Framebuffer& frame, bool keep_size) {
    const auto start = std::chrono::steady_clock::now();
    if (!keep_size) frame.resize(scene.width, scene.height);
    // Overdraw counts fragments in the red channel, so it starts from black.
    frame.clear(settings.view == ViewMode::Overdraw ? raster::Color(0.0f) : scene.background);
    FrameStats stats;
    if (!scene.draws.empty()) {
        Scene sized = scene;
        sized.width = frame.width();
        sized.height = frame.height();
        const Frame2D flat = render_2d(sized);
        for (std::size_t i = 0; i < flat.color.size(); ++i) {
            frame.color.data()[i] = raster::to_rgba8(flat.color.data()[i]);
            frame.depth.data()[i] = flat.depth.data()[i] * 0.5f + 0.5f;  // NDC z to window depth, as the 3D pipeline keeps it
        }
    }
    if (scene.has_3d()) stats = render_3d(scene, camera, settings, frame);
    stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

}  // namespace app
