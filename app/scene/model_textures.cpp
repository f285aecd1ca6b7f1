#include "app/scene/model_textures.h"

#include "app/scene/error.h"

#include <algorithm>
#include <utility>

namespace app {

TextureImage make_checker_image(int cells, int size, raster::Color a, raster::Color b) {
    TextureImage texture;
    texture.source = "checker";
    texture.srgb = false;  // the scene's colours are linear, like every other colour it gives
    texture.texels = raster::Image<raster::Rgba8>(size, size);
    const raster::Rgba8 ca = raster::to_rgba8(a), cb = raster::to_rgba8(b);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const int cx = x * cells / size, cy = y * cells / size;
            texture.texels(x, y) = (cx + cy) % 2 == 0 ? ca : cb;
        }
    return texture;
}

void set_albedo_texture(Model& model, TextureImage image, const std::string& what) {
    const auto has_uvs = [](const Mesh& m) { return !m.triangles.empty() && m.uvs.size() == m.positions.size(); };
    if (std::none_of(model.meshes.begin(), model.meshes.end(), has_uvs))
        throw InputError(what + ": no texture coordinates to map " + image.source + " with");
    const std::string source = image.source;
    model.textures.push_back(std::move(image));
    const int texture = static_cast<int>(model.textures.size()) - 1;
    int white = -1;  // one new material for the meshes that had none
    for (Mesh& mesh : model.meshes) {
        if (mesh.triangles.empty()) continue;
        if (!has_uvs(mesh)) {
            model.warnings.push_back(what + ": mesh '" + mesh.name + "' has no texture coordinates; " + source + " is not mapped on it");
            continue;
        }
        if (mesh.material < 0 || mesh.material >= static_cast<int>(model.materials.size())) {
            if (white < 0) {
                Material m;
                m.name = "texture";
                model.materials.push_back(m);
                white = static_cast<int>(model.materials.size()) - 1;
            }
            mesh.material = white;
        }
        model.materials[static_cast<std::size_t>(mesh.material)].base_color_texture = texture;
    }
}

}  // namespace app
