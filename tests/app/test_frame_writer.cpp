// The headless run's writer thread (app/headless/frame_writer.h): jobs run in order, at most `capacity` wait, and the first
// failure stops the rest and comes back to the caller.
#include "app/headless/frame_writer.h"
#include "app/scene/error.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

namespace {

TEST(FrameWriter, RunsEveryJobInOrder) {
    std::vector<int> done;
    {
        app::FrameWriter writer(2);
        for (int i = 0; i < 50; ++i) writer.push([&done, i] { done.push_back(i); });
        writer.finish();
    }
    ASSERT_EQ(done.size(), 50u);
    for (int i = 0; i < 50; ++i) EXPECT_EQ(done[static_cast<std::size_t>(i)], i);
}

TEST(FrameWriter, PushWaitsWhileCapacityJobsWait) {
    std::atomic<bool> release{false};
    std::atomic<int> pushed{0};
    app::FrameWriter writer(2);
    std::thread producer([&] {
        // One job runs (blocked), two wait: the fourth push must block until the first job ends.
        for (int i = 0; i < 4; ++i) {
            writer.push([&] {
                while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            });
            ++pushed;
        }
    });
    // However slowly the producer is scheduled, it gets to 3 and no further while the first job runs.
    for (int i = 0; i < 10000 && pushed < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_EQ(pushed.load(), 3);
    release = true;
    producer.join();
    EXPECT_EQ(pushed.load(), 4);
    writer.finish();
}

TEST(FrameWriter, FirstFailureStopsTheRestAndIsRethrownOnce) {
    std::atomic<int> ran{0};
    int reported = 0;
    {
        app::FrameWriter writer(8);
        writer.push([&] { ++ran; });
        writer.push([] { throw app::InputError("out/frame_0001.png: cannot write: No space left on device"); });
        // Jobs after the failed one never run: queued before it ran, they are dropped; pushed after, push() throws.
        for (int i = 0; i < 5; ++i) {
            try {
                writer.push([&] { ++ran; });
            } catch (const app::InputError& e) {
                EXPECT_STREQ(e.what(), "out/frame_0001.png: cannot write: No space left on device");
                ++reported;
            }
        }
        try {
            writer.finish();
        } catch (const app::InputError&) {
            ++reported;
        }
    }
    EXPECT_EQ(ran.load(), 1);
    EXPECT_EQ(reported, 1);
}

TEST(FrameWriter, JobsPushedAfterTheReportedFailureAreDropped) {
    std::atomic<int> ran{0};
    app::FrameWriter writer(1);
    writer.push([] { throw app::InputError("out/frame_0001.png: cannot write: No space left on device"); });
    // Push until the failure comes back: from then on, the writer is done.
    bool reported = false;
    for (int i = 0; i < 1000 && !reported; ++i) {
        try {
            writer.push([] {});
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        } catch (const app::InputError&) {
            reported = true;
        }
    }
    ASSERT_TRUE(reported);
    for (int i = 0; i < 5; ++i) EXPECT_NO_THROW(writer.push([&] { ++ran; }));
    EXPECT_NO_THROW(writer.finish());
    EXPECT_EQ(ran.load(), 0);
}

TEST(FrameWriter, DestroyedWithoutFinishDropsWaitingJobs) {
    // The waiting jobs share one token; its destructor runs once all three are gone, which, while the first job
    // blocks the writer, only dropping them can do. The first job is released then, so no timing decides the test.
    struct Dropped {
        explicit Dropped(std::atomic<bool>& f) : flag(f) {}
        Dropped(const Dropped&) = delete;
        Dropped& operator=(const Dropped&) = delete;
        ~Dropped() { flag = true; }
        std::atomic<bool>& flag;
    };
    std::atomic<bool> started{false}, release{false}, dropped{false};
    std::atomic<int> ran{0};
    std::thread releaser;
    {
        app::FrameWriter writer(4);
        writer.push([&] {
            started = true;
            while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            ++ran;
        });
        {
            const auto token = std::make_shared<Dropped>(dropped);
            for (int i = 0; i < 3; ++i) writer.push([&ran, token] { ++ran; });
        }
        while (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        releaser = std::thread([&] {
            for (int i = 0; i < 10000 && !dropped; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            release = true;
        });
    }  // an error elsewhere: the writer goes out of scope without finish(), while its first job runs
    releaser.join();
    EXPECT_TRUE(dropped.load());
    EXPECT_EQ(ran.load(), 1);
}

}  // namespace
