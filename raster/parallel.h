// The pipeline's parallel loop, on oneTBB (on std::threads in the ThreadSanitizer tree: parallel.cpp says why): one task arena per thread count, so a draw asked to run on N threads uses
// at most N, nested loops do not deadlock, and an exception in a body reaches the caller instead of terminating.
// Nothing the pipeline draws depends on which thread runs which index.
#pragma once

#include <algorithm>
#include <utility>

namespace raster {

namespace detail {
using IndexBody = void (*)(void* context, int index);
void parallel_for_erased(int count, int threads, IndexBody body, void* context);
}  // namespace detail

// Runs body(i) for every i in [0, count) on up to `threads` threads, each index exactly once, and returns when all are
// done. With one thread (or one index) it is a plain loop on the caller.
template <class Body>
void parallel_for(int count, int threads, Body&& body) {
    if (count <= 0) return;
    if (std::min(threads, count) <= 1) {
        for (int i = 0; i < count; ++i) body(i);
        return;
    }
    using B = std::remove_reference_t<Body>;
    detail::parallel_for_erased(
        count, threads, [](void* context, int i) { (*static_cast<B*>(context))(i); },
        const_cast<void*>(static_cast<const void*>(&body)));
}

}  // namespace raster
