#include "raster/thread_pool.h"

namespace raster {

ThreadPool& ThreadPool::shared(int threads) {
    static ThreadPool pool;
    pool.grow(threads - 1);
    return pool;
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void ThreadPool::grow(int workers) {
    std::lock_guard lock(mutex_);
    while (static_cast<int>(workers_.size()) < workers) {
        const int id = static_cast<int>(workers_.size());
        workers_.emplace_back([this, id] { work(id); });
    }
}

void ThreadPool::work(int id) {
    unsigned long long seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stopping_ || (generation_ != seen && id < wanted_); });
        if (stopping_) return;
        seen = generation_;
        ++active_;
        while (next_ < count_) {
            const int i = next_++;
            lock.unlock();
            (*body_)(i);
            lock.lock();
        }
        if (--active_ == 0) done_.notify_all();
    }
}

void ThreadPool::run(int count, int threads, const std::function<void(int)>& body) {
    if (count <= 0) return;
    if (threads <= 1 || count == 1) {
        for (int i = 0; i < count; ++i) body(i);
        return;
    }
    std::lock_guard job(run_mutex_);
    std::unique_lock lock(mutex_);
    body_ = &body;
    count_ = count;
    next_ = 0;
    wanted_ = threads - 1;
    ++generation_;
    wake_.notify_all();
    // The caller works too, then waits for the workers to finish their last items.
    while (next_ < count_) {
        const int i = next_++;
        lock.unlock();
        body(i);
        lock.lock();
    }
    done_.wait(lock, [&] { return active_ == 0; });
    body_ = nullptr;
}

}  // namespace raster
