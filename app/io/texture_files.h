// Texture files: an image file read as the colour map a model's material samples.
#pragma once

#include "app/scene/model.h"

#include <filesystem>

namespace app {

// Reads an image file (PPM, PNG, JPEG) as an sRGB colour map. Throws InputError naming the file.
TextureImage load_texture_image(const std::filesystem::path& path);

}  // namespace app
