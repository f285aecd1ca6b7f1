// Cache hints at the pipeline's hand-offs between stages. A stage's output is read by threads on every core, and the
// next frame refills it on whichever thread gets the chunk: a line it writes is then often held by another core.
#pragma once

#include <cstddef>

namespace raster {

inline constexpr std::size_t kCacheLine = 64;

// Every cache line of [p, p + bytes), fetched for reading.
inline void prefetch_bytes(const void* p, std::size_t bytes) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t b = 0; b < bytes; b += kCacheLine) __builtin_prefetch(c + b);
    __builtin_prefetch(c + bytes - 1);  // p need not start a line
}
template <class T>
void prefetch_lines(const T& t) {
    if constexpr (alignof(T) >= kCacheLine) {  // t starts a line
        for (std::size_t b = 0; b < sizeof t; b += kCacheLine) __builtin_prefetch(reinterpret_cast<const char*>(&t) + b);
    } else {
        prefetch_bytes(&t, sizeof t);
    }
}

// Every cache line of [p, p + bytes), fetched to be written: the core takes each line for itself ahead of the stores,
// which would otherwise each wait for the core holding the line to give it up. PREFETCHW by hand, as GCC emits it
// for __builtin_prefetch only where the target names the PRFCHW extension; where a CPU lacks it, it is a no-op.
inline void prefetch_bytes_for_write(const void* p, std::size_t bytes) {
#if defined(__x86_64__)
    const char* c = static_cast<const char*>(p);
    for (std::size_t b = 0; b < bytes; b += kCacheLine) asm volatile("prefetchw %0" : : "m"(c[b]));
    asm volatile("prefetchw %0" : : "m"(c[bytes - 1]));
#else
    for (std::size_t b = 0; b < bytes; b += kCacheLine) __builtin_prefetch(static_cast<const char*>(p) + b, 1);
#endif
}

}  // namespace raster
