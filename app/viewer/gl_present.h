// Shows a CPU frame in the window: one RGBA8 texture updated with glTexSubImage2D (re-created only when the frame's
// size changes) and drawn by an attribute-less full-screen triangle. Also reads the window back for screenshots.
// Needs a current OpenGL 3.3 core context; the GL types stay in the .cpp.
#pragma once

#include "app/io/image_io.h"
#include "raster/color.h"
#include "raster/image.h"

#include <string>

namespace app::viewer {

// A rectangle in framebuffer pixels, origin at the top-left of the window (y down, as the CPU frame).
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

class FramePresenter {
public:
    FramePresenter() = default;
    FramePresenter(const FramePresenter&) = delete;
    FramePresenter& operator=(const FramePresenter&) = delete;
    ~FramePresenter();

    // Compiles the shaders and creates the vertex array; on failure returns false and says why.
    bool init(std::string& error);
    void upload(const raster::Image<raster::Rgba8>& color);
    // Clears the window to `margin` and draws the last uploaded frame into `target`.
    void draw(const PixelRect& target, int window_width, int window_height, const raster::Color& margin);
    // How long the last upload took on the CPU side, in milliseconds.
    double upload_ms() const { return upload_ms_; }

private:
    unsigned program_ = 0, vertex_array_ = 0, texture_ = 0;
    int texture_width_ = 0, texture_height_ = 0;
    double upload_ms_ = 0.0;
};

// The window's back buffer as an image, top row first (call after drawing, before swapping).
Rgb8Image read_back_buffer(int width, int height);

// "OpenGL 4.5 (Core Profile) Mesa 22.3.6 on llvmpipe (LLVM 15.0.6, 256 bits)".
std::string gl_description();

}  // namespace app::viewer
