// The render target of the 3D pipeline: RGBA8 colour (row 0 at the top, as a screen shows it and as PNG stores it)
// and a float depth buffer holding window depth (NDC z / 2 + 1 / 2, as OpenGL's [0, 1] depth range), cleared to 1;
// or, with reversed-Z, minus the reversed depth, cleared to 0 (pipeline_state.h).
#pragma once

#include "raster/color.h"
#include "raster/image.h"
#include "raster/pipeline_state.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace raster {

// Rows y0 .. y1 of a rectangle w pixels wide take one value, row(y) giving each row's first pixel. The first row is
// filled pixel by pixel and copied to the others: memcpy stores whole vectors, where a loop over 4-byte pixels stores
// them byte by byte.
template <class T, class Row>
void fill_rows(int y0, int y1, std::size_t w, const T& value, Row row) {
    std::fill_n(row(y0), w, value);
    for (int y = y0 + 1; y < y1; ++y) std::memcpy(static_cast<void*>(row(y)), row(y0), w * sizeof(T));
}

struct Framebuffer {
    Image<Rgba8> color;
    Image<float> depth;

    Framebuffer() = default;
    Framebuffer(int width, int height) { resize(width, height); }
    int width() const { return color.width(); }
    int height() const { return color.height(); }
    void resize(int width, int height) {
        if (width == color.width() && height == color.height()) return;
        color.resize(width, height);
        depth.resize(width, height, 1.0f);
    }
    // Colour to the background and depth to the far plane, in bands of rows on up to `threads` threads.
    void clear(const Color& background, int threads = 1, DepthMode depth_mode = DepthMode::Standard);
};

// A frame's start as Framebuffer::clear leaves it: the colour, and the depth as stored.
struct ClearedFrame {
    Rgba8 color;
    float depth = 1.0f;
};

// One sample's colour and depth as the tile back end reaches them, in the frame's coordinates: a whole framebuffer,
// or a buffer that holds one tile of it (a multisampled frame's samples kept in cache, multisample.h).
struct PlaneView {
    Rgba8* color = nullptr;
    float* depth = nullptr;
    std::ptrdiff_t stride = 0;  // pixels from one row to the next
    std::ptrdiff_t origin = 0;  // y0 * stride + x0, where (x0, y0) is the frame's pixel at color[0] and depth[0]
    int width = 0, height = 0;  // the frame's

    PlaneView() = default;
    explicit PlaneView(Framebuffer& fb)
        : color(fb.color.data()), depth(fb.depth.data()), stride(fb.width()), width(fb.width()), height(fb.height()) {}
    // A buffer of rows `row_stride` pixels apart whose first pixel is the frame's (x0, y0), in a width x height frame.
    PlaneView(Rgba8* c, float* d, int row_stride, int x0, int y0, int frame_width, int frame_height)
        : color(c), depth(d), stride(row_stride), origin(std::ptrdiff_t{y0} * row_stride + x0), width(frame_width), height(frame_height) {}
    Rgba8* color_at(int x, int y) const { return color + offset(x, y); }
    float* depth_at(int x, int y) const { return depth + offset(x, y); }
    // Where (x, y) is in color and depth: the same in every view of one layout, as a target's samples are.
    std::ptrdiff_t offset(int x, int y) const { return y * stride + x - origin; }
};

}  // namespace raster
