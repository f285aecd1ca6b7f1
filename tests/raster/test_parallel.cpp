// raster::parallel_for, the pipeline's one parallel loop: each index exactly once, no more threads than asked, an
// exception in a body reaching the caller, and a nested loop finishing (the hand-written pool it replaced deadlocked
// on one and terminated on the other).
#include "raster/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

TEST(ParallelFor, RunsEachIndexExactlyOnce) {
    for (const int threads : {1, 2, 3, 8}) {
        std::vector<std::atomic<int>> runs(1000);
        raster::parallel_for(1000, threads, [&](int i) { runs[static_cast<std::size_t>(i)].fetch_add(1); });
        for (std::size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), 1) << "index " << i << ", " << threads << " threads";
    }
}

TEST(ParallelFor, UsesNoMoreThreadsThanAsked) {
    for (const int threads : {1, 2, 3}) {
        std::mutex m;
        std::set<std::thread::id> ids;
        raster::parallel_for(400, threads, [&](int) {
            std::this_thread::sleep_for(std::chrono::microseconds(200));
            const std::lock_guard lock(m);
            ids.insert(std::this_thread::get_id());
        });
        EXPECT_LE(static_cast<int>(ids.size()), threads);
    }
}

TEST(ParallelFor, AnExceptionInABodyReachesTheCaller) {
    std::atomic<int> ran{0};
    EXPECT_THROW(raster::parallel_for(100, 2,
                                      [&](int i) {
                                          ran.fetch_add(1);
                                          if (i == 37) throw std::runtime_error("body 37");
                                      }),
                 std::runtime_error);
    EXPECT_GE(ran.load(), 1);
    // The loop is usable afterwards.
    std::atomic<int> after{0};
    raster::parallel_for(50, 2, [&](int) { after.fetch_add(1); });
    EXPECT_EQ(after.load(), 50);
}

TEST(ParallelFor, NestedLoopsFinish) {
    std::atomic<int> inner{0};
    raster::parallel_for(8, 2, [&](int) { raster::parallel_for(64, 2, [&](int) { inner.fetch_add(1); }); });
    EXPECT_EQ(inner.load(), 8 * 64);
}

}  // namespace
