// A z-buffer as a picture. 'handout' maps NDC z to gray = 255 (z + 1) / 2, which leaves a perspective scene almost
// white; 'linear' turns the depth back into view distance and stretches the covered range from black (near) to white
// (far). `stored` holds the depth as the pipeline stores it (raster/pipeline_state.h), in `mode`.
#pragma once

#include "app/scene/render_settings.h"
#include "raster/image.h"

namespace app {

raster::ColorImage depth_to_image(const raster::DepthImage& stored, DepthView mapping, const CameraSettings& camera, DepthMode mode);

}  // namespace app
