// Cache hints at the pipeline's hand-offs between stages. A stage's output is read by threads on every core, and the
// next frame refills it on whichever thread gets the chunk: a line it writes is then often held by another core.
#pragma once

#include <cstddef>
#include <cstdint>

namespace raster {

inline constexpr std::size_t kCacheLine = 64;

namespace detail {

// PREFETCHW by hand, as GCC emits it for __builtin_prefetch(p, 1) only where the target names the PRFCHW extension
// (AMD since K6, Intel since Broadwell; the opcode is a hint that earlier Intel cores take as a no-op).
inline void prefetch_line(const char* line, bool for_write) {
    if (!for_write) {
        __builtin_prefetch(line);
        return;
    }
#if defined(__x86_64__)
    __asm__ __volatile__("prefetchw (%0)" : : "r"(line));
#else
    __builtin_prefetch(line, 1);
#endif
}

// Every cache line of first[0, count), the count known at compile time where it matters, so that the loop unrolls.
template <class T>
void prefetch_objects(const T* first, std::size_t count, bool for_write) {
    if (count == 0) return;
    const char* c = reinterpret_cast<const char*>(first);
    const std::size_t bytes = count * sizeof(T);
    for (std::size_t b = 0; b < bytes; b += kCacheLine) prefetch_line(c + b, for_write);
    if constexpr (alignof(T) < kCacheLine) prefetch_line(c + bytes - 1, for_write);  // first need not start a line
}

}  // namespace detail

// Every cache line of t, fetched for reading.
template <class T>
void prefetch_lines(const T& t) {
    detail::prefetch_objects(&t, 1, false);
}

// Every cache line of first[0, count), fetched to be written: the core takes each line for itself ahead of the
// stores, which would otherwise each wait for the core holding the line to give it up.
template <class T>
void prefetch_lines_for_write(const T* first, std::size_t count) {
    detail::prefetch_objects(first, count, true);
}

}  // namespace raster
