// A z-buffer as a picture. 'handout' maps NDC z to gray = 255 (z + 1) / 2, which leaves a perspective scene almost
// white; 'linear' turns z back into view distance and stretches the covered range from black (near) to white (far).
#pragma once

#include "app/cli.h"
#include "raster/image.h"

namespace app {

raster::ColorImage depth_to_image(const raster::DepthImage& depth, DepthMapping mapping, float near_plane, float far_plane);

}  // namespace app
