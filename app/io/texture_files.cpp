#include "app/io/texture_files.h"

#include "app/io/image_io.h"
#include "app/scene/error.h"

namespace app {

TextureImage load_texture_image(const std::filesystem::path& path) {
    const Rgb8Image rgb = read_image(path);
    if (rgb.width <= 0 || rgb.height <= 0) throw InputError(path.string() + ": empty image");
    TextureImage texture;
    texture.source = path.string();
    texture.texels = raster::Image<raster::Rgba8>(rgb.width, rgb.height);
    for (std::size_t i = 0; i < texture.texels.size(); ++i)
        texture.texels.data()[i] = {rgb.rgb[3 * i], rgb.rgb[3 * i + 1], rgb.rgb[3 * i + 2], 255};
    texture.srgb = true;
    return texture;
}

}  // namespace app
