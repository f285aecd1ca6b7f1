// The OpenGL reference view: the scene's 3D meshes drawn by GLSL shaders that compute what shaders_cpu/ computes
// (the GLSL of tests/glref, adapted), with the same matrices, lighting uniforms and culling, into an offscreen FBO of
// the CPU frame's size (RGBA8 + DEPTH_COMPONENT32F, GL_LESS, no dither or blending), read back top row first so that
// the viewer can show it or compare it with the CPU frame. Needs the viewer's current GL 3.3 core context.
#pragma once

#include "app/gl/shading_programs.h"
#include "app/scene/render_settings.h"
#include "app/scene/scene.h"
#include "raster/color.h"
#include "raster/image.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace app::viewer {

class GlSceneView {
public:
    GlSceneView();
    GlSceneView(const GlSceneView&) = delete;
    GlSceneView& operator=(const GlSceneView&) = delete;
    ~GlSceneView();

    // Draws the scene at width x height and reads colour and depth back. The meshes are uploaded once per
    // `scene_generation` (the viewer bumps it when it loads a scene). Throws std::runtime_error on a GL error or a
    // shader that does not compile.
    void render(const Scene& scene, std::uint64_t scene_generation, const CameraSettings& camera, const RenderSettings& settings,
                int width, int height);

    const raster::Image<raster::Rgba8>& color() const { return color_; }
    const raster::Image<float>& depth() const { return depth_; }
    // What the GL side does not draw as the CPU does for these settings (2D primitives, wireframe, ...);
    // empty when it should match.
    const std::string& note() const { return note_; }
    // glFinish-to-glFinish time of the draw, and of the read-back, in milliseconds.
    double draw_ms() const { return draw_ms_; }
    double read_ms() const { return read_ms_; }

private:
    struct GpuMesh;
    void upload_scene(const Scene& scene);
    void resize_target(int width, int height);
    unsigned program(gl::ShadingMode mode, bool affine, bool textured);
    // One GL texture per scene texture, made again when the sRGB switch changes (it picks the internal format).
    void upload_textures(const Scene& scene, bool srgb);

    std::uint64_t generation_ = ~std::uint64_t{0};
    std::vector<std::unique_ptr<GpuMesh>> meshes_;
    std::map<int, unsigned> programs_;
    std::vector<unsigned> textures_;
    bool textures_srgb_ = false;
    std::uint64_t textures_generation_ = ~std::uint64_t{0};
    unsigned framebuffer_ = 0, color_buffer_ = 0, depth_buffer_ = 0;
    int target_width_ = 0, target_height_ = 0;
    raster::Image<raster::Rgba8> color_;
    raster::Image<float> depth_;
    std::vector<std::uint8_t> bottom_up_;
    std::vector<float> bottom_up_depth_;
    std::string note_;
    double draw_ms_ = 0.0, read_ms_ = 0.0;
};

}  // namespace app::viewer
