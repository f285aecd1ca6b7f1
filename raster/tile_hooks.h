// Work on a tile's pixels that is cheapest while they are in cache: a submission's back end (DrawBatch::submit,
// draw()) calls these around the draws of each tile that one of its draws reaches, on the thread drawing that tile,
// with no other thread touching the tile meanwhile. The multisampled frame's load and resolve (multisample.h) are done
// this way.
#pragma once

namespace raster {

class TileHooks {
public:
    virtual void begin_tile(int tile) = 0;  // tile: an index of the target's TileGrid
    virtual void end_tile(int tile) = 0;

protected:
    ~TileHooks() = default;
};

}  // namespace raster
