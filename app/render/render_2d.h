// Draws a scene's 2D primitives in list order with the classic algorithms. One z-buffer, cleared to +1 (far), is
// shared by the depth-tested primitives; the others ignore it.
#pragma once

#include "app/scene/scene.h"
#include "raster/image.h"

namespace app {

struct Frame2D {
    raster::ColorImage color;
    raster::DepthImage depth;
};

Frame2D render_2d(const Scene& scene);
// The same on a width x height canvas instead of the scene's own size.
Frame2D render_2d(const Scene& scene, int width, int height);

}  // namespace app
