#include "app/viewer/gl_present.h"

#include "app/gl/shading_programs.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace app::viewer {
namespace {

// The triangle (-1,-1) (3,-1) (-1,3) covers the viewport; uv flips y so that CPU row 0 shows at the top.
constexpr const char* kVertexShader = R"(#version 330 core
out vec2 uv;
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    uv = vec2(p.x, 1.0 - p.y);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec2 uv;
uniform sampler2D frame;
out vec4 color;
void main() { color = texture(frame, uv); }
)";

}  // namespace

FramePresenter::~FramePresenter() {
    if (texture_) glDeleteTextures(1, &texture_);
    if (vertex_array_) glDeleteVertexArrays(1, &vertex_array_);
    if (program_) glDeleteProgram(program_);
}

bool FramePresenter::init(std::string& error) {
    try {
        program_ = gl::compile_and_link({{GL_VERTEX_SHADER, kVertexShader}, {GL_FRAGMENT_SHADER, kFragmentShader}}, "frame presenter");
    } catch (const std::runtime_error& e) {
        error = e.what();
        return false;
    }
    // A core profile draws nothing without a bound vertex array, even with no attributes.
    glGenVertexArrays(1, &vertex_array_);
    return true;
}

void FramePresenter::upload(const raster::Image<raster::Rgba8>& color) {
    const auto start = std::chrono::steady_clock::now();
    if (color.width() == 0 || color.height() == 0) return;
    if (!texture_) glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    if (color.width() != texture_width_ || color.height() != texture_height_) {
        texture_width_ = color.width();
        texture_height_ = color.height();
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, texture_width_, texture_height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        // Nearest: a frame rendered at a lower resolution scale shows its real pixels.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    static_assert(sizeof(raster::Rgba8) == 4, "GL_RGBA / GL_UNSIGNED_BYTE expects 4 packed bytes per pixel");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, texture_width_, texture_height_, GL_RGBA, GL_UNSIGNED_BYTE, color.data());
    upload_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void FramePresenter::draw(const PixelRect& target, int window_width, int window_height, const raster::Color& margin) {
    glViewport(0, 0, window_width, window_height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(margin.r, margin.g, margin.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!texture_ || target.width <= 0 || target.height <= 0) return;
    // GL's viewport origin is the bottom-left corner.
    glViewport(target.x, window_height - target.y - target.height, target.width, target.height);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(program_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glUniform1i(glGetUniformLocation(program_, "frame"), 0);
    glBindVertexArray(vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glViewport(0, 0, window_width, window_height);
}

Rgb8Image read_back_buffer(int width, int height) {
    Rgb8Image image;
    if (width <= 0 || height <= 0) return image;
    image.width = width;
    image.height = height;
    const std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
    std::vector<std::uint8_t> bottom_up(row_bytes * static_cast<std::size_t>(height));
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
    image.rgb.resize(bottom_up.size());
    for (int y = 0; y < height; ++y)
        std::memcpy(image.rgb.data() + static_cast<std::size_t>(y) * row_bytes,
                    bottom_up.data() + static_cast<std::size_t>(height - 1 - y) * row_bytes, row_bytes);
    return image;
}

std::string gl_description() {
    auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "OpenGL " + text(GL_VERSION) + " on " + text(GL_RENDERER);
}

}  // namespace app::viewer
