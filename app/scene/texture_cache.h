// Textures for rendering: a cache of Texture2D objects (mip chains built once, not per frame), shared by the copies of
// a Scene. It lives with the scene, not the renderer, because the scene owns it: copies of a scene share one cache.
#pragma once

#include "app/scene/model.h"
#include "raster/texture.h"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace app {

// Keyed by the image's version (TextureImage::version: new for every image, and for an edit in place that says so) and
// the decoding, so a model replaced or edited gets new textures, and copies of a scene share theirs. Thread-safe;
// what get() returns stays valid while it is held.
class TextureCache {
public:
    std::shared_ptr<const raster::Texture2D> get(const TextureImage& image, raster::TexelEncoding encoding);
    // Drops the entries that no get() asked for in the last `frames` calls of end_frame().
    void end_frame(int frames = 8);
    std::size_t size() const;
    // How many Texture2D were built since construction (tests check that frames reuse them).
    std::uint64_t builds() const;

private:
    using Key = std::pair<std::uint64_t, raster::TexelEncoding>;
    struct Entry {
        std::shared_ptr<const raster::Texture2D> texture;
        std::uint64_t last_used = 0;
    };
    mutable std::mutex mutex_;
    std::map<Key, Entry> entries_;
    std::uint64_t frame_ = 0, builds_ = 0;
};

}  // namespace app
