// What a loader is asked to build, and the small pieces the OBJ and glTF loaders share: warning lists that stay
// short, and the loud fallback texture for images that cannot be read.
#pragma once

#include "app/scene/model.h"

#include <cstddef>
#include <string>
#include <vector>

namespace app {

struct LoadOptions {
    // Streams to keep when the file has them; dropping them saves memory for shaders that do not read them.
    bool normals = true, uvs = true, colors = true;
    // Decode the base colour images (false: materials keep their colour, base_color_texture stays -1).
    bool textures = true;
    // Per-file cap on warnings of one kind; the rest are counted in a final "and N more" line.
    std::size_t max_warnings_per_kind = 4;
};

// An 8 x 8 magenta and black checker: what a missing or undecodable texture shows, so the failure is visible.
raster::Image<raster::Rgba8> missing_texture_image();

// Collects warnings of one kind: the first few verbatim, then one line with the count of the rest (flush() writes
// it; call it before the model is returned).
class WarningLimiter {
public:
    WarningLimiter(std::vector<std::string>& sink, std::size_t limit) : sink_(&sink), limit_(limit) {}

    void add(std::string message) {
        if (count_++ < limit_) sink_->push_back(std::move(message));
    }
    std::size_t count() const { return count_; }
    void flush() {
        if (count_ > limit_ && !flushed_) sink_->push_back("... and " + std::to_string(count_ - limit_) + " more like it");
        flushed_ = true;
    }

private:
    std::vector<std::string>* sink_;
    std::size_t limit_;
    std::size_t count_ = 0;
    bool flushed_ = false;
};

}  // namespace app
