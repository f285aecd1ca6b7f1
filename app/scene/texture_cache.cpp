#include "app/texture_cache.h"

#include "app/error.h"
#include "app/image_io.h"

#include <algorithm>

namespace app {
std::shared_ptr<const raster::Texture2D> TextureCache::get(const TextureImage& image, raster::TexelEncoding encoding) {
    const Key key{image.version, encoding};
    std::lock_guard lock(mutex_);
    Entry& entry = entries_[key];
    if (!entry.texture) {
        entry.texture = std::make_shared<const raster::Texture2D>(image.texels, encoding);
        ++builds_;
    }
    entry.last_used = frame_;
    return entry.texture;
}

void TextureCache::end_frame(int frames) {
    std::lock_guard lock(mutex_);
    ++frame_;
    std::erase_if(entries_, [&](const auto& kv) { return kv.second.last_used + static_cast<std::uint64_t>(frames) < frame_; });
}

std::size_t TextureCache::size() const {
    std::lock_guard lock(mutex_);
    return entries_.size();
}

std::uint64_t TextureCache::builds() const {
    std::lock_guard lock(mutex_);
    return builds_;
}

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
