// An OpenGL reference renderer for tests, benchmarks and the viewer's diff view: Mesa's llvmpipe in a headless
// (surfaceless EGL) context draws a GlScene into its own RGBA8 + 32-bit float depth framebuffer.
// It draws with app/gl's shading programs, the viewer's own, and depends on nothing else in rendu but GLM; see
// docs/gl_reference.md for the conventions it follows.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glref {

// The shading modes of rendu's CPU shaders, plus the debug views. All lighting happens in view space.
enum class Shading {
    Unlit,    // vertex colour, else white
    Flat,     // one colour per face (geometry shader): face normal from the winding, lit at the centroid, mean albedo
    Gouraud,  // the handout's Phong per vertex in the vertex shader; GL interpolates the colour
    Phong,    // per fragment: view-space position and normal interpolated, normal renormalised
    Blinn,    // as Phong, with the half vector: Ks <n, h>^es
    Normals,  // view-space normal (unit per vertex, interpolated, renormalised) as colour: n * 0.5 + 0.5
    Depth,    // window depth (NDC z / 2 + 1 / 2) as grey, the handout's z-buffer picture
    Overdraw, // one 8-bit step of red per fragment, summed by additive blending; depth test and culling off
};

// The handout's lighting: c = (Ka + Kd <n, uL>) c + Ks <s, t>^es, with <a, b> = clamp(dot(a, b), 0, 1);
// the light colour scales the diffuse and specular terms.
struct Lighting {
    float ka = 0.2f, kd = 0.8f, ks = 0.6f, shininess = 128.0f;
    glm::vec3 light_position_view{0.0f, 0.0f, 0.0f};  // the eye: a headlight
    glm::vec3 light_color{1.0f, 1.0f, 1.0f};
    bool ambient = true, diffuse = true, specular = true;
};

// A texture as rendu holds it: every mip level given, so that both renderers sample the same texels (GL's
// glGenerateMipmap would round its own). Level 0 first, each level's rows top first, as raster::Texture2D stores them.
enum class Filter { Nearest, Bilinear, Trilinear };  // GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR
enum class Wrap { Repeat, MirroredRepeat, ClampToEdge };
struct GlTexture {
    struct Level {
        int width = 0, height = 0;
        std::vector<std::uint8_t> rgba;
    };
    std::vector<Level> levels;  // empty: untextured
    Filter filter = Filter::Bilinear;
    Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
};

// One mesh, one camera, one draw. Empty colors/uvs mean "not given": colours default to white, uvs to (0, 0). The lit
// modes and the normals view need normals: a test computes them as the app does (app::compute_normals).
struct GlScene {
    int width = 0, height = 0;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec3> colors;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint32_t> indices;  // three per triangle
    glm::mat4 clip_from_view{1.0f};      // the projection
    glm::mat4 view_from_model{1.0f};
    bool cull_back = false;              // counter-clockwise triangles are front faces
    bool two_sided = false;              // a back face is lit with its normal turned to the eye (MeshShaderBase)
    glm::vec3 clear_color{0.0f, 0.0f, 0.0f};
    Shading shading = Shading::Unlit;
    Lighting lighting;
    int samples = 1;                     // > 1: a multisampled framebuffer, resolved by glBlitFramebuffer
    GlTexture texture;                   // given: albedo times the texel at the uv (app/gl's TEXTURED programs)
    glm::vec2 uv_offset{0.0f};           // added to every uv (u_uv_offset): a test moves the texture by a fraction of a texel
    // glPolygonMode(GL_LINE): the edges of the triangles that pass culling in white, no depth test (the wireframe
    // view); `shading` is not used.
    bool wireframe = false;
};

// RGBA8, row 0 at the top of the view (glReadPixels' rows flipped), offset = 4 * (x + width * y).
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

// Window depth in [0, 1] per pixel, top row first; 1 where nothing was drawn.
struct DepthImage {
    int width = 0, height = 0;
    std::vector<float> depth;
};

class GlReference;

// create()'s answer: a reference, or why there is none (no EGL, no llvmpipe, ...), so tests can skip with it.
struct GlReferenceOrError {
    std::unique_ptr<GlReference> reference;
    std::string error;
};

class GlReference {
public:
    // Sets LIBGL_ALWAYS_SOFTWARE=1 and GALLIUM_DRIVER=llvmpipe unless the caller already set them, makes a
    // surfaceless GL 3.3 core context and refuses any renderer but llvmpipe. Never throws.
    static GlReferenceOrError create();

    GlReference(const GlReference&) = delete;
    GlReference& operator=(const GlReference&) = delete;
    ~GlReference();

    // Draws the scene (clear, then one glDrawElements) and reads the colour back. Throws std::runtime_error on a
    // GL error or a shader that does not compile, std::invalid_argument on a malformed scene.
    Image render(const GlScene& scene);
    // The depth buffer of the last render (of a single-sampled one).
    DepthImage read_depth();
    // The sample positions of a multisampled framebuffer as GL_SAMPLE_POSITION gives them: in [0, 1] across the pixel,
    // y up (OpenGL's window space).
    std::vector<glm::vec2> sample_positions(int samples);

    // glFinish(); t0; clear + draw (+ the resolve, multisampled); glFinish(); t1 of the last render, in milliseconds. A scene's first draw in a
    // new state is run once untimed before, because llvmpipe JIT-compiles its shader variants there.
    double last_draw_ms() const { return last_draw_ms_; }
    // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    const std::string& renderer() const { return renderer_; }

private:
    struct State;
    explicit GlReference(std::unique_ptr<State> state);

    std::unique_ptr<State> state_;
    std::string renderer_;
    double last_draw_ms_ = 0.0;
};

}  // namespace glref
