// The OpenGL reference renderer: a surfaceless EGL context on Mesa's llvmpipe, one FBO, one GLSL program per
// shading mode. The steps are in docs/gl_reference.md; the lighting is the handout's
// (docs/conventions.md, "Phong lighting").
#include "tests/glref/gl_reference.h"

#include "app/gl/draw_state.h"
#include "app/gl/shading_programs.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <tuple>
#include <stdexcept>
#include <utility>

namespace glref {
namespace {

// Attribute locations, shared by the C++ side and every program.
using app::gl::kColorLocation, app::gl::kNormalLocation, app::gl::kPositionLocation, app::gl::kUvLocation;

std::string egl_error_text(const char* what) {
    char code[32];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
    return std::string(what) + " failed (EGL error " + code + ")";
}

bool has_extension(const char* extension_list, const char* name) {
    if (extension_list == nullptr) return false;
    const std::size_t length = std::strlen(name);
    for (const char* p = extension_list; (p = std::strstr(p, name)) != nullptr; p += length) {
        const bool starts_word = p == extension_list || p[-1] == ' ';
        const bool ends_word = p[length] == ' ' || p[length] == '\0';
        if (starts_word && ends_word) return true;
    }
    return false;
}

// The GLSL is app/gl's, the viewer's own: the reference draws with what the OpenGL view draws with.
app::gl::ShadingMode shading_mode(Shading shading) {
    switch (shading) {
        case Shading::Unlit: return app::gl::ShadingMode::Unlit;
        case Shading::Flat: return app::gl::ShadingMode::Flat;
        case Shading::Gouraud: return app::gl::ShadingMode::Gouraud;
        case Shading::Phong: return app::gl::ShadingMode::Phong;
        case Shading::Blinn: return app::gl::ShadingMode::Blinn;
        case Shading::Normals: return app::gl::ShadingMode::Normals;
        case Shading::Depth: return app::gl::ShadingMode::Depth;
        case Shading::Overdraw: return app::gl::ShadingMode::Overdraw;
    }
    throw std::invalid_argument("unknown shading mode " + std::to_string(static_cast<int>(shading)));
}

void validate(const GlScene& scene) {
    auto fail = [](const std::string& why) { throw std::invalid_argument("GlScene: " + why); };
    if (scene.width <= 0 || scene.height <= 0)
        fail("size " + std::to_string(scene.width) + " x " + std::to_string(scene.height) + " is not positive");
    if (scene.indices.size() % 3 != 0) fail(std::to_string(scene.indices.size()) + " indices is not whole triangles");
    const std::size_t n = scene.positions.size();
    auto check_stream = [&](std::size_t size, const char* name) {
        if (size != 0 && size != n)
            fail(std::string(name) + " has " + std::to_string(size) + " entries for " + std::to_string(n) + " positions");
    };
    check_stream(scene.normals.size(), "normals");
    check_stream(scene.colors.size(), "colors");
    check_stream(scene.uvs.size(), "uvs");
    if (scene.normals.empty() && !scene.wireframe && scene.shading != Shading::Unlit && scene.shading != Shading::Depth && scene.shading != Shading::Overdraw)
        fail("a lit or normals view needs normals (the tests compute them with app::compute_normals, as the app does)");
    for (std::uint32_t index : scene.indices)
        if (index >= n) fail("index " + std::to_string(index) + " outside " + std::to_string(n) + " positions");
    const auto& levels = scene.texture.levels;
    for (std::size_t l = 0; l < levels.size(); ++l) {
        const GlTexture::Level& level = levels[l];
        // GL's mip chain halves each size, rounding down, to 1 x 1; a shorter chain ends early (GL_TEXTURE_MAX_LEVEL).
        const bool size_follows = l == 0 ? level.width > 0 && level.height > 0
                                         : level.width == std::max(1, levels[l - 1].width / 2) &&
                                               level.height == std::max(1, levels[l - 1].height / 2);
        if (!size_follows)
            fail("texture level " + std::to_string(l) + " is " + std::to_string(level.width) + " x " + std::to_string(level.height) +
                 ", not half the level above");
        if (level.rgba.size() != std::size_t(level.width) * std::size_t(level.height) * 4)
            fail("texture level " + std::to_string(l) + " has " + std::to_string(level.rgba.size()) + " bytes, not 4 per texel");
    }
    if (!levels.empty() && scene.uvs.empty()) fail("a textured scene needs uvs");
}

GLint gl_filter(Filter filter, bool minifying) {
    switch (filter) {
        case Filter::Nearest: return GL_NEAREST;
        case Filter::Bilinear: return GL_LINEAR;
        case Filter::Trilinear: return minifying ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR;
    }
    throw std::invalid_argument("unknown texture filter " + std::to_string(static_cast<int>(filter)));
}

GLint gl_wrap(Wrap wrap) {
    switch (wrap) {
        case Wrap::Repeat: return GL_REPEAT;
        case Wrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
        case Wrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    }
    throw std::invalid_argument("unknown texture wrap " + std::to_string(static_cast<int>(wrap)));
}

void check_gl(const char* what) { app::gl::check_gl("GL reference", what); }

}  // namespace

// [SECTION] Context and GL objects.

struct GlReference::State {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    GLuint framebuffer = 0, color_buffer = 0, depth_buffer = 0;
    GLuint ms_framebuffer = 0, ms_color_buffer = 0, ms_depth_buffer = 0;  // multisampled; resolved into the above
    int ms_width = 0, ms_height = 0, ms_samples = 0;
    GLuint vertex_array = 0, index_buffer = 0, texture = 0;
    std::array<GLuint, 4> attribute_buffers{};  // by attribute location
    int framebuffer_width = 0, framebuffer_height = 0;
    std::map<std::pair<Shading, bool>, GLuint> programs;  // by (shading, textured)
    GLuint wire = 0;
    // (shading, cull, samples, texture filter or -1) drawn once already: llvmpipe has JIT-compiled their variants.
    std::set<std::tuple<Shading, bool, int, int>> warmed_up;

    void make_current() const {
        if (eglGetCurrentContext() != context && !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
            throw std::runtime_error(egl_error_text("eglMakeCurrent"));
    }

    void resize_framebuffer(int width, int height) {
        if (width == framebuffer_width && height == framebuffer_height) return;
        glBindRenderbuffer(GL_RENDERBUFFER, color_buffer);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_buffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("framebuffer " + std::to_string(width) + " x " + std::to_string(height) +
                                     " (RGBA8 + DEPTH_COMPONENT32F) is incomplete");
        framebuffer_width = width;
        framebuffer_height = height;
    }

    void resize_multisample(int width, int height, int samples) {
        if (ms_framebuffer == 0) {
            glGenFramebuffers(1, &ms_framebuffer);
            glGenRenderbuffers(1, &ms_color_buffer);
            glGenRenderbuffers(1, &ms_depth_buffer);
        }
        if (width == ms_width && height == ms_height && samples == ms_samples) return;
        glBindRenderbuffer(GL_RENDERBUFFER, ms_color_buffer);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, ms_depth_buffer);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT32F, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, ms_framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_color_buffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth_buffer);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("multisampled framebuffer " + std::to_string(width) + " x " + std::to_string(height) + " with " +
                                     std::to_string(samples) + " samples is incomplete");
        GLint granted = 0;
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &granted);
        if (granted != samples)
            throw std::runtime_error("asked for " + std::to_string(samples) + " samples, the driver gave " + std::to_string(granted));
        ms_width = width;
        ms_height = height;
        ms_samples = samples;
    }

    GLuint program(Shading shading, bool textured) {
        auto found = programs.find({shading, textured});
        if (found == programs.end()) {
            app::gl::ShadingProgram wanted{shading_mode(shading)};
            wanted.textured = textured;
            found = programs.emplace(std::pair{shading, textured}, app::gl::build_program(wanted, "GL reference")).first;
        }
        return found->second;
    }

    GLuint wire_program() {
        if (wire == 0) wire = app::gl::build_program({app::gl::ShadingMode::Wire}, "GL reference");
        return wire;
    }

    // Every level as given, bottom row first: GL's t = 0 is the first row uploaded, rendu's v = 0 the bottom row.
    void upload_texture(const GlTexture& t) {
        if (texture == 0) glGenTextures(1, &texture);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        std::vector<std::uint8_t> bottom_first;
        for (std::size_t l = 0; l < t.levels.size(); ++l) {
            const GlTexture::Level& level = t.levels[l];
            const std::size_t row_bytes = std::size_t(level.width) * 4;
            bottom_first.resize(level.rgba.size());
            for (int y = 0; y < level.height; ++y)
                std::memcpy(bottom_first.data() + row_bytes * std::size_t(y), level.rgba.data() + row_bytes * std::size_t(level.height - 1 - y),
                            row_bytes);
            glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), GL_RGBA8, level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         bottom_first.data());
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(t.levels.size()) - 1);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, gl_filter(t.filter, true));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, gl_filter(t.filter, false));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(t.wrap_s));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(t.wrap_t));
    }
};

GlReference::GlReference(std::unique_ptr<State> state) : state_(std::move(state)) {}

GlReference::~GlReference() {
    State& s = *state_;
    if (eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s.context)) {
        for (const auto& [key, program] : s.programs) glDeleteProgram(program);
        if (s.texture != 0) glDeleteTextures(1, &s.texture);
        if (s.wire != 0) glDeleteProgram(s.wire);
        glDeleteBuffers(static_cast<GLsizei>(s.attribute_buffers.size()), s.attribute_buffers.data());
        glDeleteBuffers(1, &s.index_buffer);
        glDeleteVertexArrays(1, &s.vertex_array);
        glDeleteRenderbuffers(1, &s.color_buffer);
        glDeleteRenderbuffers(1, &s.depth_buffer);
        glDeleteFramebuffers(1, &s.framebuffer);
        if (s.ms_framebuffer != 0) {
            glDeleteRenderbuffers(1, &s.ms_color_buffer);
            glDeleteRenderbuffers(1, &s.ms_depth_buffer);
            glDeleteFramebuffers(1, &s.ms_framebuffer);
        }
        eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(s.display, s.context);
    // No eglTerminate: the surfaceless display is one per process, and other references may still use it.
}

GlReferenceOrError GlReference::create() {
    // The caller's choice wins (overwrite = 0), e.g. to try another driver on purpose.
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);

    auto state = std::make_unique<State>();
    const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (has_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
        const auto get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (get_platform_display != nullptr)
            state->display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    if (state->display == EGL_NO_DISPLAY) state->display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (state->display == EGL_NO_DISPLAY)
        return {nullptr, "no EGL display (is libegl-mesa0 installed?): " + egl_error_text("eglGetDisplay")};

    EGLint major = 0, minor = 0;
    if (!eglInitialize(state->display, &major, &minor))
        return {nullptr, egl_error_text("eglInitialize") + " (is libegl-mesa0 installed?)"};
    if (!eglBindAPI(EGL_OPENGL_API)) return {nullptr, egl_error_text("eglBindAPI(EGL_OPENGL_API)")};

    // Surfaceless: no window, so ask for a pbuffer-capable config (the default, EGL_WINDOW_BIT, matches none).
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint config_count = 0;
    if (!eglChooseConfig(state->display, config_attributes, &config, 1, &config_count) || config_count == 0)
        return {nullptr, "no EGL config for desktop OpenGL: " + egl_error_text("eglChooseConfig")};

    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    state->context = eglCreateContext(state->display, config, EGL_NO_CONTEXT, context_attributes);
    if (state->context == EGL_NO_CONTEXT)
        return {nullptr, "no OpenGL 3.3 core context: " + egl_error_text("eglCreateContext")};
    if (!eglMakeCurrent(state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state->context)) {
        std::string error = "surfaceless context not usable: " + egl_error_text("eglMakeCurrent");
        eglDestroyContext(state->display, state->context);
        return {nullptr, std::move(error)};
    }

    const auto* renderer_text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::string renderer = renderer_text != nullptr ? renderer_text : "";
    if (renderer.rfind("llvmpipe", 0) != 0) {
        eglMakeCurrent(state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(state->display, state->context);
        return {nullptr, "GL_RENDERER is \"" + renderer + "\", not llvmpipe: refusing to use it as the reference"};
    }

    glGenFramebuffers(1, &state->framebuffer);
    glGenRenderbuffers(1, &state->color_buffer);
    glGenRenderbuffers(1, &state->depth_buffer);
    glGenVertexArrays(1, &state->vertex_array);  // a core profile draws nothing without one
    glGenBuffers(static_cast<GLsizei>(state->attribute_buffers.size()), state->attribute_buffers.data());
    glGenBuffers(1, &state->index_buffer);

    std::unique_ptr<GlReference> reference(new GlReference(std::move(state)));
    reference->renderer_ = std::move(renderer);
    return {std::move(reference), ""};
}

// [SECTION] Drawing.

Image GlReference::render(const GlScene& scene) {
    validate(scene);
    State& s = *state_;
    s.make_current();
    s.resize_framebuffer(scene.width, scene.height);
    const bool multisample = scene.samples > 1;
    if (multisample) s.resize_multisample(scene.width, scene.height, scene.samples);

    // Every attribute is always an array (defaults filled in here), so the vertex layout, and with it
    // llvmpipe's JIT-compiled fetch code, is the same for every scene.
    const std::size_t n = scene.positions.size();
    const std::vector<glm::vec3> normals = scene.normals.empty() ? std::vector<glm::vec3>(n, glm::vec3(0.0f, 0.0f, 1.0f)) : scene.normals;
    const std::vector<glm::vec3> colors = scene.colors.empty() ? std::vector<glm::vec3>(n, glm::vec3(1.0f)) : scene.colors;
    const std::vector<glm::vec2> uvs = scene.uvs.empty() ? std::vector<glm::vec2>(n, glm::vec2(0.0f)) : scene.uvs;

    glBindVertexArray(s.vertex_array);
    auto upload = [&](GLuint location, const void* data, std::size_t bytes, GLint components) {
        glBindBuffer(GL_ARRAY_BUFFER, s.attribute_buffers[location]);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
    };
    upload(kPositionLocation, scene.positions.data(), n * sizeof(glm::vec3), 3);
    upload(kNormalLocation, normals.data(), n * sizeof(glm::vec3), 3);
    upload(kColorLocation, colors.data(), n * sizeof(glm::vec3), 3);
    upload(kUvLocation, uvs.data(), n * sizeof(glm::vec2), 2);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.index_buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.indices.size() * sizeof(std::uint32_t)),
                 scene.indices.data(), GL_STREAM_DRAW);

    const bool textured = !scene.texture.levels.empty();
    if (textured) s.upload_texture(scene.texture);
    const GLuint program = scene.wireframe ? s.wire_program() : s.program(scene.shading, textured);
    glUseProgram(program);
    auto uniform = [program](const char* name) { return glGetUniformLocation(program, name); };
    // The inverse transpose of the whole modelview, as rendu computes it (shaders_cpu/transforms.h).
    const glm::mat3 normal_view_from_model = glm::mat3(glm::transpose(glm::inverse(scene.view_from_model)));
    glUniformMatrix4fv(uniform("u_clip_from_view"), 1, GL_FALSE, glm::value_ptr(scene.clip_from_view));
    glUniformMatrix4fv(uniform("u_view_from_model"), 1, GL_FALSE, glm::value_ptr(scene.view_from_model));
    glUniformMatrix3fv(uniform("u_normal_view_from_model"), 1, GL_FALSE, glm::value_ptr(normal_view_from_model));
    const Lighting& l = scene.lighting;
    glUniform1f(uniform("u_ka"), l.ka);
    glUniform1f(uniform("u_kd"), l.kd);
    glUniform1f(uniform("u_ks"), l.ks);
    glUniform1f(uniform("u_shininess"), l.shininess);
    glUniform3fv(uniform("u_light_position_view"), 1, glm::value_ptr(l.light_position_view));
    glUniform3fv(uniform("u_light_color"), 1, glm::value_ptr(l.light_color));
    glUniform3f(uniform("u_terms"), l.ambient ? 1.0f : 0.0f, l.diffuse ? 1.0f : 0.0f, l.specular ? 1.0f : 0.0f);
    // What a GlScene does not have: a white material, an identity texture transform, and the handout's depth picture
    // gray = (z + 1) / 2 of NDC z, which is window depth.
    glUniform1i(uniform("u_two_sided"), scene.two_sided ? 1 : 0);
    glUniform3f(uniform("u_base_color"), 1.0f, 1.0f, 1.0f);
    const glm::mat2 identity(1.0f);
    glUniformMatrix2fv(uniform("u_uv_matrix"), 1, GL_FALSE, glm::value_ptr(identity));
    glUniform2f(uniform("u_uv_offset"), scene.uv_offset.x, scene.uv_offset.y);
    glUniform1i(uniform("u_texture"), 0);
    glUniform3f(uniform("u_wire_color"), 1.0f, 1.0f, 1.0f);
    glUniform4f(uniform("u_depth_abcd"), 0.5f, 0.5f, 1.0f, 0.0f);
    glUniform2f(uniform("u_depth_range"), 0.0f, 1.0f);

    // The recipe's state, the viewer's too (app/gl/draw_state.h); depth cleared to 1.
    glBindFramebuffer(GL_FRAMEBUFFER, multisample ? s.ms_framebuffer : s.framebuffer);
    glViewport(0, 0, scene.width, scene.height);
    const bool overdraw = scene.shading == Shading::Overdraw && !scene.wireframe;
    app::gl::apply_draw_state({.overdraw = overdraw, .depth_test = !scene.wireframe, .cull_back = scene.cull_back,
                               .wireframe = scene.wireframe, .multisample = multisample});
    glClearColor(scene.clear_color.r, scene.clear_color.g, scene.clear_color.b, 1.0f);
    glClearDepth(1.0);
    check_gl("setting up the draw");

    const auto index_count = static_cast<GLsizei>(scene.indices.size());
    auto clear_and_draw = [index_count] {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
    };
    const int program_key = scene.wireframe ? -2 : textured ? static_cast<int>(scene.texture.filter) : -1;
    if (s.warmed_up.insert({scene.shading, scene.cull_back, scene.samples, program_key}).second) {
        clear_and_draw();
        glFinish();
    }
    glFinish();
    // The timed frame: clear, draw and, when multisampled, the resolve (OpenGL's box filter of the samples).
    const auto t0 = std::chrono::steady_clock::now();
    clear_and_draw();
    if (multisample) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, s.ms_framebuffer);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.framebuffer);
        glBlitFramebuffer(0, 0, scene.width, scene.height, 0, 0, scene.width, scene.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glFinish();
    const auto t1 = std::chrono::steady_clock::now();
    last_draw_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
    check_gl("drawing and resolving");
    if (multisample) glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);

    Image image{scene.width, scene.height, std::vector<std::uint8_t>(std::size_t(scene.width) * scene.height * 4)};
    std::vector<std::uint8_t> bottom_up(image.rgba.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, scene.width, scene.height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    check_gl("reading the colour buffer");
    const std::size_t row_bytes = std::size_t(scene.width) * 4;
    for (int y = 0; y < scene.height; ++y)  // GL's row 0 is the bottom of the view
        std::memcpy(image.rgba.data() + row_bytes * y, bottom_up.data() + row_bytes * (scene.height - 1 - y), row_bytes);
    return image;
}

std::vector<glm::vec2> GlReference::sample_positions(int samples) {
    State& s = *state_;
    s.make_current();
    s.resize_multisample(std::max(1, s.framebuffer_width), std::max(1, s.framebuffer_height), samples);
    glBindFramebuffer(GL_FRAMEBUFFER, s.ms_framebuffer);
    std::vector<glm::vec2> positions(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i) glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i), &positions[static_cast<std::size_t>(i)].x);
    check_gl("reading the sample positions");
    return positions;
}

DepthImage GlReference::read_depth() {
    State& s = *state_;
    s.make_current();
    const int width = s.framebuffer_width, height = s.framebuffer_height;
    DepthImage image{width, height, std::vector<float>(std::size_t(width) * height)};
    if (width == 0 || height == 0) return image;
    std::vector<float> bottom_up(image.depth.size());
    glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, bottom_up.data());
    check_gl("reading the depth buffer");
    for (int y = 0; y < height; ++y)
        std::memcpy(image.depth.data() + std::size_t(width) * y, bottom_up.data() + std::size_t(width) * (height - 1 - y),
                    std::size_t(width) * sizeof(float));
    return image;
}

}  // namespace glref
