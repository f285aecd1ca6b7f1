#include "app/depth_image.h"

#include <algorithm>
#include <limits>

namespace app {

raster::ColorImage depth_to_image(const raster::DepthImage& depth, DepthMapping mapping, float near_plane, float far_plane) {
    raster::ColorImage image(depth.width(), depth.height(), raster::Color(1.0f));
    if (mapping == DepthMapping::Handout) {
        for (std::size_t i = 0; i < depth.size(); ++i) image.data()[i] = raster::Color((depth.data()[i] + 1.0f) / 2.0f);
        return image;
    }
    // Inverse of the perspective depth: z_ndc = (f + n - 2 f n / d) / (f - n).
    auto distance = [&](float z) { return 2.0f * far_plane * near_plane / (far_plane + near_plane - z * (far_plane - near_plane)); };
    float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
    for (std::size_t i = 0; i < depth.size(); ++i) {
        const float z = depth.data()[i];
        if (z >= 1.0f || z < -1.0f) continue;
        lo = std::min(lo, distance(z));
        hi = std::max(hi, distance(z));
    }
    const float range = hi > lo ? hi - lo : 1.0f;
    for (std::size_t i = 0; i < depth.size(); ++i) {
        const float z = depth.data()[i];
        if (z >= 1.0f || z < -1.0f) continue;
        image.data()[i] = raster::Color((distance(z) - lo) / range);
    }
    return image;
}

}  // namespace app
