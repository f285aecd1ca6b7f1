#include "app/headless/frame_writer.h"

namespace app {

FrameWriter::FrameWriter(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity), thread_([this] { run(); }) {}

FrameWriter::~FrameWriter() {
    {
        const std::lock_guard lock(mutex_);
        closing_ = true;
        jobs_.clear();
    }
    changed_.notify_all();
    thread_.join();
}

void FrameWriter::rethrow_failure_once() {
    if (!failure_ || failure_reported_) return;
    failure_reported_ = true;
    std::rethrow_exception(failure_);
}

void FrameWriter::push(std::function<void()> job) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return jobs_.size() < capacity_ || failure_; });
    if (failure_) {
        rethrow_failure_once();
        return;  // the caller has had the failure: what it pushes later is not written
    }
    jobs_.push_back(std::move(job));
    lock.unlock();
    changed_.notify_all();
}

void FrameWriter::finish() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (jobs_.empty() && !running_job_) || failure_; });
    rethrow_failure_once();
}

void FrameWriter::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return !jobs_.empty() || closing_; });
        if (jobs_.empty()) return;  // closing
        std::function<void()> job = std::move(jobs_.front());
        jobs_.pop_front();
        running_job_ = true;
        lock.unlock();
        changed_.notify_all();  // a push() may wait for the room just made
        std::exception_ptr failure;
        try {
            job();
        } catch (...) {
            failure = std::current_exception();
        }
        lock.lock();
        running_job_ = false;
        if (failure) {
            failure_ = failure;
            jobs_.clear();  // what follows a failed frame is not written
        }
        changed_.notify_all();
    }
}

}  // namespace app
