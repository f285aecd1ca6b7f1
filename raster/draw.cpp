#include "raster/draw.h"

#include "raster/parallel.h"

namespace raster {

DrawStats PreparedDraw::run(int threads) const {
    parallel_for(vertex_tasks(), threads, [&](int c) { vertex_task(c); });
    parallel_for(front_tasks(), threads, [&](int c) { front_task(c); });
    parallel_for(tile_tasks(), threads, [&](int t) { tile_task(t); });
    return stats();
}

}  // namespace raster
