// Putting an image on a model: --texture, a scene mesh's "texture", and the checker the scenes make in code.
#pragma once

#include "app/scene/model.h"
#include "raster/color.h"

#include <string>

namespace app {

// A cells x cells checker of two colours (bytes as given, linear), `size` pixels square.
TextureImage make_checker_image(int cells, int size, raster::Color a, raster::Color b);

// Makes `image` the base colour texture of every triangle mesh of the model that has uvs (a mesh without a material
// gets a white one). Throws InputError naming `what` when no triangle mesh has uvs.
void set_albedo_texture(Model& model, TextureImage image, const std::string& what);

}  // namespace app
