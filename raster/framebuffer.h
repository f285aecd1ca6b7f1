// The render target of the 3D pipeline: RGBA8 colour (row 0 at the top, as a screen shows it and as PNG stores it)
// and a float depth buffer holding window depth (NDC z / 2 + 1 / 2, as OpenGL's [0, 1] depth range), cleared to 1;
// or, with reversed-Z, minus the reversed depth, cleared to 0 (pipeline_state.h).
#pragma once

#include "raster/color.h"
#include "raster/image.h"
#include "raster/pipeline_state.h"

namespace raster {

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

}  // namespace raster
