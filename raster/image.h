// A W x H grid of pixels, row-major (offset = x + W * y), (0, 0) top-left, y down (docs/conventions.md, "Pixel grid").
// operator() is checked and names the pixel and the size when it is out of range; hot loops use row().
#pragma once

#include "raster/color.h"
#include "raster/error.h"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace raster {

template <class T>
class Image {
public:
    Image() = default;
    Image(int width, int height, const T& fill = T{}) { resize(width, height, fill); }

    void resize(int width, int height, const T& fill = T{}) {
        if (width < 0 || height < 0)
            throw ContractError("image size " + std::to_string(width) + " x " + std::to_string(height) + " is negative");
        width_ = width;
        height_ = height;
        // Buffers kept from frame to frame (a thread's samples, the library's frames) give their memory back when a
        // frame needs under a quarter of it, so a large frame once does not hold its size for good.
        const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        if (count < pixels_.capacity() / 4) std::vector<T>().swap(pixels_);
        pixels_.assign(count, fill);
    }
    void fill(const T& value) { std::fill(pixels_.begin(), pixels_.end(), value); }

    int width() const { return width_; }
    int height() const { return height_; }
    bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

    T& operator()(int x, int y) { return pixels_[checked_offset(x, y)]; }
    const T& operator()(int x, int y) const { return pixels_[checked_offset(x, y)]; }

    std::span<T> row(int y) { return {pixels_.data() + static_cast<std::size_t>(y) * width_, static_cast<std::size_t>(width_)}; }
    std::span<const T> row(int y) const {
        return {pixels_.data() + static_cast<std::size_t>(y) * width_, static_cast<std::size_t>(width_)};
    }
    T* data() { return pixels_.data(); }
    const T* data() const { return pixels_.data(); }
    std::size_t size() const { return pixels_.size(); }
    std::size_t capacity() const { return pixels_.capacity(); }  // pixels held, for the memory tests

    friend bool operator==(const Image&, const Image&) = default;

private:
    std::size_t checked_offset(int x, int y) const {
        if (!contains(x, y))
            throw ContractError("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") outside image " +
                                std::to_string(width_) + " x " + std::to_string(height_));
        return static_cast<std::size_t>(x) + static_cast<std::size_t>(width_) * static_cast<std::size_t>(y);
    }

    int width_ = 0, height_ = 0;
    std::vector<T> pixels_;
};

using ColorImage = Image<Color>;
// Depth per pixel, NDC z in [-1, 1] on the classic path; cleared to +1 (far).
using DepthImage = Image<float>;

}  // namespace raster
