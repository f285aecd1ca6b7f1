// The loaders' shared fallback texture.
#include "app/io/load_options.h"

namespace app {

raster::Image<raster::Rgba8> missing_texture_image() {
    raster::Image<raster::Rgba8> image(8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            image(x, y) = (x + y) % 2 == 0 ? raster::Rgba8{255, 0, 255, 255} : raster::Rgba8{0, 0, 0, 255};
    return image;
}

}  // namespace app
