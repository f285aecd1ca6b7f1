// Work on a tile's pixels that is cheapest while they are in cache: a submission's back end (DrawBatch::submit,
// draw()) calls these around the draws of each tile that one of its draws reaches, on the thread drawing that tile,
// with no other thread touching the tile meanwhile. The multisampled frame's load and resolve (multisample.h) are done
// this way.
#pragma once

#include "raster/framebuffer.h"

namespace raster {

class TileHooks {
public:
    virtual void begin_tile(int tile) = 0;  // tile: an index of the target's TileGrid
    virtual void end_tile(int tile) = 0;
    // Between begin_tile and end_tile: the tile's samples where the hooks hold them apart from the target's planes (a
    // buffer of one tile), one view per sample; null where they are the planes themselves.
    virtual const PlaneView* tile_planes(int /*tile*/) const { return nullptr; }

protected:
    ~TileHooks() = default;
};

}  // namespace raster
