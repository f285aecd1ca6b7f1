// Encodes and writes the frames of a headless run on a thread of its own, so that the next frame renders meanwhile.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace app {

// Runs jobs in the order given, one at a time, on its own thread. At most `capacity` jobs wait (each holds a frame),
// so a run's memory stays bounded whatever its length; push() blocks until there is room. The first job to throw
// stops the rest: its exception comes back once, from the next push() or from finish(), and every job pushed after
// the failure is dropped.
class FrameWriter {
public:
    explicit FrameWriter(std::size_t capacity);
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;
    // Without finish() (an error elsewhere), the jobs still waiting are dropped; the one running completes.
    ~FrameWriter();

    void push(std::function<void()> job);
    // Waits for every job; rethrows the first failure.
    void finish();

private:
    void run();
    void rethrow_failure_once();  // with the lock held

    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::function<void()>> jobs_;
    std::size_t capacity_;
    bool running_job_ = false;
    bool closing_ = false;
    std::exception_ptr failure_;  // stays set: it is what drops the jobs that follow
    bool failure_reported_ = false;
    std::thread thread_;
};

}  // namespace app
