#include "app/render/depth_image.h"

#include "app/scene/camera.h"

#include <algorithm>
#include <limits>

namespace app {

raster::ColorImage depth_to_image(const raster::DepthImage& stored, DepthView mapping, const CameraSettings& camera, DepthMode mode) {
    raster::ColorImage image(stored.width(), stored.height(), raster::Color(1.0f));
    if (mapping == DepthView::Handout) {
        // gray = (z + 1) / 2 is the stored window depth; reversed, 1 - d shows the same near-dark, far-white picture.
        for (std::size_t i = 0; i < stored.size(); ++i)
            image.data()[i] = raster::Color(mode == DepthMode::Reversed ? 1.0f + stored.data()[i] : stored.data()[i]);
        return image;
    }
    float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
    for (std::size_t i = 0; i < stored.size(); ++i) {
        const float d = stored.data()[i];
        if (is_cleared_depth(d, mode)) continue;
        lo = std::min(lo, view_distance_from_depth(d, camera, mode));
        hi = std::max(hi, view_distance_from_depth(d, camera, mode));
    }
    const float range = hi > lo ? hi - lo : 1.0f;
    for (std::size_t i = 0; i < stored.size(); ++i) {
        const float d = stored.data()[i];
        if (is_cleared_depth(d, mode)) continue;
        image.data()[i] = raster::Color((view_distance_from_depth(d, camera, mode) - lo) / range);
    }
    return image;
}

}  // namespace app
