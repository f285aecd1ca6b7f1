// A small pool of persistent worker threads for the pipeline's parallel loops. Starting threads for every draw costs
// more than a small draw itself; the pool's workers sleep between jobs instead.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace raster {

class ThreadPool {
public:
    // The process-wide pool, grown on demand to at least `threads - 1` workers (the caller is the last thread).
    static ThreadPool& shared(int threads);

    ~ThreadPool();
    // Runs body(i) for every i in [0, count), spread over up to `threads` threads, and returns when all are done.
    void run(int count, int threads, const std::function<void(int)>& body);

private:
    void grow(int workers);
    void work(int id);

    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::vector<std::thread> workers_;
    const std::function<void(int)>* body_ = nullptr;
    int count_ = 0, next_ = 0, active_ = 0, wanted_ = 0;
    unsigned long long generation_ = 0;
    bool stopping_ = false;
    std::mutex run_mutex_;  // one job at a time
};

}  // namespace raster
