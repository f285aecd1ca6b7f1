#include "app/scene/texture_cache.h"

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

}  // namespace app
