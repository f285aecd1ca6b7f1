// Work on a tile's pixels that is cheapest while they are in cache: a submission's back end (DrawBatch::submit,
// draw()) calls these around the draws of each tile that one of its draws reaches, on the thread drawing that tile,
// with no other thread touching the tile meanwhile. The multisampled frame's load and resolve (multisample.h) are done
// this way.
#pragma once

#include "raster/framebuffer.h"

#include <optional>

namespace raster {

class TileHooks {
public:
    virtual void begin_tile(int tile) = 0;  // tile: an index of the target's TileGrid
    virtual void end_tile(int tile) = 0;
    // Between begin_tile and end_tile: the tile's samples where the hooks hold them apart from the target's planes (a
    // buffer of one tile), one view per sample; null where they are the planes themselves.
    virtual const PlaneView* tile_planes(int /*tile*/) const { return nullptr; }
    // Between begin_tile and end_tile: a depth no stored depth of the tile's exceeds, where the hooks know one without
    // reading the tile (the depth they cleared it to, which the less-than test only lowers). The back end's coarse
    // depth starts from it.
    virtual std::optional<float> depth_bound(int /*tile*/) const { return std::nullopt; }

protected:
    ~TileHooks() = default;
};

}  // namespace raster
