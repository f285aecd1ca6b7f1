#include "raster/draw.h"

#include "raster/parallel.h"

namespace raster {

DrawStats PreparedDraw::run(int threads) const {
    parallel_for(vertex_tasks(), threads, [&](int c) { vertex_task(c); });
    parallel_for(front_tasks(), threads, [&](int c) { front_task(c); });
    parallel_for(tile_tasks(), threads, [&](int t) {
        const bool reached = reaches_tile(t);
        if (reached) target().begin_tile(t);
        tile_task(t);
        if (reached) target().end_tile(t);
    });
    return stats();
}

}  // namespace raster
