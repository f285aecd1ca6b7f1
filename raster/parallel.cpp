#include "raster/parallel.h"

#if defined(RENDU_PARALLEL_STD_THREADS)
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>
#else
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <map>
#include <memory>
#include <mutex>
#endif

namespace raster::detail {

#if defined(RENDU_PARALLEL_STD_THREADS)

// The ThreadSanitizer tree's loop. TSan sees only instrumented code, and oneTBB's scheduler is in libtbb.so: the order
// its atomics give is invisible there, so TSan reports races inside TBB's own task objects (85 on a 20-line
// parallel_for). std::thread's start and join are intercepted. This loop keeps the guarantees the pipeline relies on
// (each index once, all done before the return, the first exception rethrown on the caller, nesting cannot deadlock),
// so a race TSan reports here is one in rendu.
void parallel_for_erased(int count, int threads, IndexBody body, void* context) {
    std::atomic<int> next{0};
    std::mutex error_mutex;
    std::exception_ptr error;
    const auto work = [&] {
        for (int i; (i = next.fetch_add(1)) < count;) {
            try {
                body(context, i);
            } catch (...) {
                const std::lock_guard lock(error_mutex);
                if (!error) error = std::current_exception();
                next.store(count);
            }
        }
    };
    std::vector<std::thread> workers;
    for (int k = 1; k < std::min(threads, count); ++k) workers.emplace_back(work);
    work();
    for (std::thread& worker : workers) worker.join();
    if (error) std::rethrow_exception(error);
}

#else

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

#endif

}  // namespace raster::detail
