// Memory the pipeline reuses from draw to draw: buffers that grow to the largest draw seen and are never freed in
// between, so a steady-state frame allocates nothing. Only trivially copyable element types, whose objects the
// pipeline writes before it reads them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>

#include "raster/prefetch.h"

namespace raster {

class ScratchBuffer {
public:
    // Room for n objects of T, keeping the first `keep` of them when it has to grow. Aligned for SIMD loads.
    template <class T>
    T* reserve(std::size_t n, std::size_t keep = 0) {
        static_assert(std::is_trivially_copyable_v<T>);
        static_assert(alignof(T) <= kAlignment);
        const std::size_t bytes = n * sizeof(T);
        if (bytes > capacity_) {
            const std::size_t grown = std::max(bytes, capacity_ + capacity_ / 2);
            Storage fresh(static_cast<std::byte*>(::operator new(grown, std::align_val_t{kAlignment})));
            if (keep > 0) std::memcpy(fresh.get(), data_.get(), keep * sizeof(T));
            data_ = std::move(fresh);
            capacity_ = grown;
        }
        return std::launder(reinterpret_cast<T*>(data_.get()));
    }

private:
    static constexpr std::size_t kAlignment = kCacheLine;
    struct Free {
        void operator()(std::byte* p) const { ::operator delete(p, std::align_val_t{kAlignment}); }
    };
    using Storage = std::unique_ptr<std::byte[], Free>;
    Storage data_;
    std::size_t capacity_ = 0;
};

// A vector of trivially copyable T on a ScratchBuffer: clear() keeps the memory.
template <class T>
class ScratchVector {
public:
    explicit ScratchVector(ScratchBuffer& buffer, std::size_t expected = 0) : buffer_(&buffer) { grow(std::max<std::size_t>(expected, 16)); }
    void push_back(const T& value) {
        if (size_ == capacity_) grow(capacity_ * 2);
        data_[size_++] = value;
    }
    // The slot k past the end, fetched to be written (raster/prefetch.h), if it is there.
    void prefetch_for_write(std::size_t k) const {
        if (size_ + k < capacity_) prefetch_lines_for_write(data_ + size_ + k, 1);
    }
    T* data() { return data_; }
    const T* data() const { return data_; }
    std::size_t size() const { return size_; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }

private:
    void grow(std::size_t n) {
        data_ = buffer_->reserve<T>(n, size_);
        capacity_ = n;
    }
    ScratchBuffer* buffer_;
    T* data_ = nullptr;
    std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace raster
