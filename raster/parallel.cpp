#include "raster/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <map>
#include <memory>
#include <mutex>

namespace raster::detail {

namespace {

// Arenas live for the process: making one per draw would cost more than a small draw.
tbb::task_arena& arena_for(int threads) {
    static std::mutex mutex;
    static std::map<int, std::unique_ptr<tbb::task_arena>> arenas;
    std::lock_guard lock(mutex);
    std::unique_ptr<tbb::task_arena>& arena = arenas[threads];
    if (!arena) arena = std::make_unique<tbb::task_arena>(threads);
    return *arena;
}

}  // namespace

void parallel_for_erased(int count, int threads, IndexBody body, void* context) {
    arena_for(threads).execute([&] {
        // One index per task: the items (chunks of triangles, tiles) are already sized to be worth a task, and their
        // costs differ too much for static ranges.
        tbb::parallel_for(tbb::blocked_range<int>(0, count, 1),
                          [&](const tbb::blocked_range<int>& r) {
                              for (int i = r.begin(); i < r.end(); ++i) body(context, i);
                          },
                          tbb::simple_partitioner());
    });
}

}  // namespace raster::detail
