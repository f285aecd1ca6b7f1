// The GL reference view: the scene's meshes and textures uploaded once per scene, drawn with app/gl's shading
// programs (the ones test_glref_vs_gl holds to shaders_cpu/), in the mode render_3d would pick on the CPU.
#include "app/viewer/gl_scene_view.h"

#include "app/gl/draw_state.h"
#include "app/gl/shading_programs.h"
#include "app/scene/camera.h"
#include "app/scene/mesh_transform.h"
#include "raster/texture.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace app::viewer {
namespace {

using gl::ShadingMode;
constexpr ShadingMode kUnlit = ShadingMode::Unlit, kFlat = ShadingMode::Flat, kGouraud = ShadingMode::Gouraud,
                      kPhong = ShadingMode::Phong, kBlinn = ShadingMode::Blinn, kNormals = ShadingMode::Normals,
                      kDepth = ShadingMode::Depth, kOverdraw = ShadingMode::Overdraw, kWire = ShadingMode::Wire;

void check_gl(const char* what) { gl::check_gl("GL reference view", what); }

// A mesh that comes without normals gets the CPU's: area-weighted, by position (app/scene/mesh_transform.h).
std::vector<glm::vec3> normals_of(const Mesh& mesh) {
    if (mesh.normals.size() == mesh.positions.size()) return mesh.normals;
    Mesh copy;
    copy.positions = mesh.positions;
    copy.triangles = mesh.triangles;
    compute_normals(copy);
    return copy.normals;
}

GLint gl_wrap(Wrap wrap) {
    switch (wrap) {
        case Wrap::Repeat: return GL_REPEAT;
        case Wrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
        case Wrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    }
    return GL_REPEAT;
}

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct GlSceneView::GpuMesh {
    GLuint vertex_array = 0, index_buffer = 0;
    std::array<GLuint, 4> buffers{};  // positions, normals, colours, uvs
    GLsizei index_count = 0;          // triangle indices, first in the index buffer
    GLsizei line_index_count = 0, point_index_count = 0;  // then the lines' and the points', in that order
    glm::mat4 world_from_model{1.0f};
    glm::vec3 base_color{1.0f};
    int texture = -1;                 // index into the scene's textures, -1 = untextured
    bool double_sided = false;        // drawn without culling, each side lit with the normal facing it
    raster::Sampler sampler;
    glm::mat2 uv_matrix{1.0f};
    glm::vec2 uv_offset{0.0f};
    ~GpuMesh() {
        glDeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
        glDeleteBuffers(1, &index_buffer);
        glDeleteVertexArrays(1, &vertex_array);
    }
};

GlSceneView::GlSceneView() = default;

GlSceneView::~GlSceneView() {
    meshes_.clear();
    if (!textures_.empty()) glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    for (const auto& [key, p] : programs_) glDeleteProgram(p);
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (color_buffer_) glDeleteRenderbuffers(1, &color_buffer_);
    if (depth_buffer_) glDeleteRenderbuffers(1, &depth_buffer_);
}

unsigned GlSceneView::program(ShadingMode mode, bool affine, bool textured) {
    const int key = (static_cast<int>(mode) * 2 + (affine ? 1 : 0)) * 2 + (textured ? 1 : 0);
    if (auto found = programs_.find(key); found != programs_.end()) return found->second;
    const unsigned p = gl::build_program({mode, affine, textured}, "GL reference view");
    programs_.emplace(key, p);
    return p;
}

void GlSceneView::upload_scene(const Scene& scene) {
    meshes_.clear();
    for (const Mesh& mesh : scene.model.meshes) {
        if (mesh.triangles.empty() && mesh.lines.empty() && mesh.points.empty()) continue;
        auto gpu = std::make_unique<GpuMesh>();
        gpu->world_from_model = mesh.world_from_model;
        // As render_3d: the material's colour and sidedness, and its texture where the CPU maps one.
        gpu->base_color = scene.model.base_color_of(mesh);
        gpu->double_sided = scene.model.double_sided(mesh);
        if (const Material* m = scene.model.textured_material(mesh)) {
            gpu->texture = m->base_color_texture;
            gpu->sampler = m->sampler();
            gpu->uv_matrix = m->uv_matrix();
            gpu->uv_offset = m->uv_offset;
        }
        const std::size_t n = mesh.positions.size();
        const std::vector<glm::vec3> normals = normals_of(mesh);
        // No vertex colours: white, so that u_base_color * a_color is the material colour exactly, as on the CPU.
        const std::vector<glm::vec3> colors = mesh.colors.size() == n ? mesh.colors : std::vector<glm::vec3>(n, glm::vec3(1.0f));
        glGenVertexArrays(1, &gpu->vertex_array);
        glGenBuffers(static_cast<GLsizei>(gpu->buffers.size()), gpu->buffers.data());
        glGenBuffers(1, &gpu->index_buffer);
        glBindVertexArray(gpu->vertex_array);
        const std::array<const std::vector<glm::vec3>*, 3> streams = {&mesh.positions, &normals, &colors};
        for (GLuint location = 0; location < 3; ++location) {
            glBindBuffer(GL_ARRAY_BUFFER, gpu->buffers[location]);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * sizeof(glm::vec3)), streams[location]->data(), GL_STATIC_DRAW);
            glEnableVertexAttribArray(location);
            glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        }
        const std::vector<glm::vec2> uvs = mesh.uvs.size() == n ? mesh.uvs : std::vector<glm::vec2>(n, glm::vec2(0.0f));
        glBindBuffer(GL_ARRAY_BUFFER, gpu->buffers[3]);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * sizeof(glm::vec2)), uvs.data(), GL_STATIC_DRAW);
        glEnableVertexAttribArray(3);
        glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        // Indices outside the positions are skipped by the CPU pipeline; GL would read past the buffers.
        std::vector<std::uint32_t> indices;
        indices.reserve(mesh.triangles.size() * 3);
        for (const glm::uvec3& t : mesh.triangles)
            if (t.x < n && t.y < n && t.z < n) indices.insert(indices.end(), {t.x, t.y, t.z});
        gpu->index_count = static_cast<GLsizei>(indices.size());
        for (const glm::uvec2& l : mesh.lines)
            if (l.x < n && l.y < n) indices.insert(indices.end(), {l.x, l.y});
        gpu->line_index_count = static_cast<GLsizei>(indices.size()) - gpu->index_count;
        for (std::uint32_t p : mesh.points)
            if (p < n) indices.push_back(p);
        gpu->point_index_count = static_cast<GLsizei>(indices.size()) - gpu->index_count - gpu->line_index_count;
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu->index_buffer);  // recorded in the vertex array
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                     GL_STATIC_DRAW);
        glBindVertexArray(0);
        meshes_.push_back(std::move(gpu));
    }
    check_gl("uploading the meshes");
}

void GlSceneView::upload_textures(const Scene& scene, bool srgb) {
    if (!textures_.empty()) glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    textures_.assign(scene.model.textures.size(), 0);
    if (!textures_.empty()) glGenTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    std::vector<raster::Rgba8> bottom_first;
    for (std::size_t i = 0; i < textures_.size(); ++i) {
        const TextureImage& image = scene.model.textures[i];
        const int w = image.texels.width(), h = image.texels.height();
        if (w == 0 || h == 0) continue;
        // Bottom row first: GL's t = 0 is the first row uploaded, rendu's v = 0 the bottom row.
        bottom_first.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
        for (int y = 0; y < h; ++y)
            std::memcpy(bottom_first.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w),
                        image.texels.row(h - 1 - y).data(), static_cast<std::size_t>(w) * sizeof(raster::Rgba8));
        glBindTexture(GL_TEXTURE_2D, textures_[i]);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        // As the CPU's texture cache: sRGB texels are decoded before filtering only with --srgb.
        glTexImage2D(GL_TEXTURE_2D, 0, srgb && image.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     bottom_first.data());
        glGenerateMipmap(GL_TEXTURE_2D);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    textures_srgb_ = srgb;
    check_gl("uploading the textures");
}

void GlSceneView::resize_target(int width, int height) {
    if (!framebuffer_) {
        glGenFramebuffers(1, &framebuffer_);
        glGenRenderbuffers(1, &color_buffer_);
        glGenRenderbuffers(1, &depth_buffer_);
    }
    if (width == target_width_ && height == target_height_) return;
    glBindRenderbuffer(GL_RENDERBUFFER, color_buffer_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_buffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("GL reference framebuffer " + std::to_string(width) + " x " + std::to_string(height) + " is incomplete");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    target_width_ = width;
    target_height_ = height;
}

void GlSceneView::render(const Scene& scene, std::uint64_t scene_generation, const CameraSettings& camera,
                         const RenderSettings& settings, int width, int height) {
    if (width <= 0 || height <= 0) return;
    if (scene_generation != generation_) {
        upload_scene(scene);
        generation_ = scene_generation;
    }
    if (textures_generation_ != scene_generation || textures_srgb_ != settings.srgb) {
        upload_textures(scene, settings.srgb);
        textures_generation_ = scene_generation;
    }
    resize_target(width, height);

    // The mode, as render_3d picks the CPU shader; what GL cannot draw is said in note_.
    note_.clear();
    ShadingMode mode = kPhong;
    switch (settings.shading) {
        case Shading::Unlit: mode = kUnlit; break;
        case Shading::Flat: mode = kFlat; break;
        case Shading::Gouraud: mode = kGouraud; break;
        case Shading::Phong: mode = kPhong; break;
        case Shading::Blinn: mode = kBlinn; break;
    }
    if (settings.view == ViewMode::Normals) mode = kNormals;
    if (settings.view == ViewMode::Depth) mode = kDepth;
    const bool overdraw = settings.view == ViewMode::Overdraw;
    if (overdraw) mode = kOverdraw;
    const bool wire_only = settings.view == ViewMode::Wireframe, wire_over = settings.view == ViewMode::ShadedWireframe;
    // The wireframe alone is drawn by the same line rule on both sides (raster/gl_line.h).
    if (wire_over)
        note_ = "Over the shading, GL hides an edge behind the surface by a polygon offset, the CPU by a depth tolerance: "
                "edges near silhouettes and crossings may differ. ";
    if (settings.rasterizer == RasterizerKind::Scanline)
        note_ += "The CPU uses the handout's scanline rasterizer (truncated vertices, shared edges): coverage differs. ";
    if (!scene.draws.empty()) note_ += "The scene's 2D primitives are drawn by the CPU only. ";
    if (std::any_of(scene.model.meshes.begin(), scene.model.meshes.end(), [](const Mesh& m) { return !m.lines.empty() || !m.points.empty(); }))
        note_ += "Lines: GL's own line rule (diamond exit), not Bresenham: a pixel off at the ends and where they step. ";
    const bool shows_texture = mode != kNormals && mode != kDepth && mode != kOverdraw;
    if (shows_texture && std::any_of(meshes_.begin(), meshes_.end(), [&](const auto& m) {
            return m->texture >= 0 && (settings.override_filter ? settings.filter : m->sampler.filter) == Filter::Trilinear;
        }))
        note_ += "Trilinear: GL picks its own mip level and builds its own mips, so minified texels may differ. ";

    const glm::mat4 view = view_from_world(camera);
    const glm::mat4 projection = clip_from_view(camera, width, height);
    const glm::vec3 light_position = settings.light.headlight   ? glm::vec3(0.0f)
                                     : settings.light.view_space ? settings.light.position
                                                                 : glm::vec3(view * glm::vec4(settings.light.position, 1.0f));
    // The depth view's mapping, as render_3d sets DepthShader's.
    glm::vec4 depth_abcd(0.0f, 1.0f, 1.0f, 0.0f);
    glm::vec2 depth_range(-1.0f, 1.0f);
    if (mode == kDepth && settings.depth_view == DepthView::Linear) {
        const float n = camera.near_plane, f = camera.far_plane;
        depth_abcd = camera.perspective ? glm::vec4(2.0f * f * n, 0.0f, f + n, -(f - n)) : glm::vec4((f + n) / 2.0f, (f - n) / 2.0f, 1.0f, 0.0f);
        float lo = f, hi = n;
        for (const Mesh& mesh : scene.model.meshes) {
            const glm::mat4 view_from_model = view * mesh.world_from_model;
            for (const glm::vec3& p : mesh.positions) {
                const float d = glm::length(glm::vec3(view_from_model * glm::vec4(p, 1.0f)));
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
        }
        depth_range = {std::max(n, lo), std::min(f, hi)};
        if (!(depth_range.y > depth_range.x)) depth_range.y = depth_range.x + 1.0f;
    }

    // The frame's uniforms, set each time a mesh needs the other program (textured or not).
    GLuint p = 0;
    auto uniform = [&p](const char* name) { return glGetUniformLocation(p, name); };
    auto use_program = [&](ShadingMode pass_mode, bool textured, bool affine) {
        const GLuint wanted = program(pass_mode, affine, textured && shows_texture && pass_mode != kWire);
        if (wanted == p) return;
        p = wanted;
        glUseProgram(p);
        glUniformMatrix4fv(uniform("u_clip_from_view"), 1, GL_FALSE, glm::value_ptr(projection));
        glUniform1f(uniform("u_ka"), settings.phong.ka);
        glUniform1f(uniform("u_kd"), settings.phong.kd);
        glUniform1f(uniform("u_ks"), settings.phong.ks);
        glUniform1f(uniform("u_shininess"), settings.phong.shininess);
        glUniform3fv(uniform("u_light_position_view"), 1, glm::value_ptr(light_position));
        glUniform3f(uniform("u_light_color"), settings.light.color.r, settings.light.color.g, settings.light.color.b);
        glUniform3f(uniform("u_terms"), settings.terms.ambient ? 1.0f : 0.0f, settings.terms.diffuse ? 1.0f : 0.0f,
                    settings.terms.specular ? 1.0f : 0.0f);
        glUniform4fv(uniform("u_depth_abcd"), 1, glm::value_ptr(depth_abcd));
        glUniform2fv(uniform("u_depth_range"), 1, glm::value_ptr(depth_range));
        glUniform1i(uniform("u_texture"), 0);
        glUniform3f(uniform("u_wire_color"), settings.wireframe_color.r, settings.wireframe_color.g, settings.wireframe_color.b);
    };

    // The reference recipe's state (app/gl/draw_state.h, docs/gl_reference.md); depth cleared to 1.
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width, height);
    gl::apply_draw_state({.overdraw = overdraw, .cull_back = settings.cull_back});
    // The CPU clears to the background's 8-bit value: clearing to byte / 255 gives GL the same byte.
    const raster::Rgba8 clear = raster::to_rgba8(settings.view == ViewMode::Overdraw ? raster::Color(0.0f) : scene.background);
    glClearColor(clear.r / 255.0f, clear.g / 255.0f, clear.b / 255.0f, 1.0f);
    glClearDepth(1.0);
    const auto draw_start = std::chrono::steady_clock::now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0);
    // One pass over the meshes: shaded, or the edges of the triangles that pass culling (render_3d's wireframe).
    auto draw_meshes = [&](ShadingMode pass_mode) {
        for (const auto& mesh : meshes_) {
            const bool textured = mesh->texture >= 0 && textures_[static_cast<std::size_t>(mesh->texture)] != 0;
            use_program(pass_mode, textured, !perspective_correct(settings));
            if (textured && shows_texture && pass_mode != kWire) {
                glBindTexture(GL_TEXTURE_2D, textures_[static_cast<std::size_t>(mesh->texture)]);
                const Filter filter = settings.override_filter ? settings.filter : mesh->sampler.filter;
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                                filter == Filter::Nearest ? GL_NEAREST : filter == Filter::Bilinear ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(mesh->sampler.wrap_s));
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(mesh->sampler.wrap_t));
                glUniformMatrix2fv(uniform("u_uv_matrix"), 1, GL_FALSE, glm::value_ptr(mesh->uv_matrix));
                glUniform2fv(uniform("u_uv_offset"), 1, glm::value_ptr(mesh->uv_offset));
            }
            // As render_3d: a double-sided material shows its back faces too.
            if (settings.cull_back && !overdraw && !mesh->double_sided) glEnable(GL_CULL_FACE);
            else glDisable(GL_CULL_FACE);
            glUniform1i(uniform("u_two_sided"), mesh->double_sided ? 1 : 0);
            const glm::mat4 view_from_model = view * mesh->world_from_model;
            // The inverse transpose of the whole modelview, as shaders_cpu/transforms.h.
            const glm::mat3 normal_view_from_model = glm::mat3(glm::transpose(glm::inverse(view_from_model)));
            glUniformMatrix4fv(uniform("u_view_from_model"), 1, GL_FALSE, glm::value_ptr(view_from_model));
            glUniformMatrix3fv(uniform("u_normal_view_from_model"), 1, GL_FALSE, glm::value_ptr(normal_view_from_model));
            glUniform3fv(uniform("u_base_color"), 1, glm::value_ptr(mesh->base_color));
            glBindVertexArray(mesh->vertex_array);
            if (mesh->index_count > 0) glDrawElements(GL_TRIANGLES, mesh->index_count, GL_UNSIGNED_INT, nullptr);
        }
    };
    if (!wire_only) draw_meshes(mode);
    if (wire_only || wire_over) {
        // Alone: over the background with no depth test. Over the shading: where the edge is not behind the surface,
        // which a small depth offset stands for (the CPU allows a small depth tolerance).
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        if (wire_only) glDisable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(-1.0f, -1.0f);
        draw_meshes(kWire);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
    }
    if (settings.view == ViewMode::Shaded || wire_only || wire_over) {
        // A mesh's lines and points, unlit and depth-tested as render_3d draws them, their colour affine along a line.
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        use_program(kUnlit, false, true);
        glPointSize(1.0f);
        for (const auto& mesh : meshes_) {
            if (mesh->line_index_count == 0 && mesh->point_index_count == 0) continue;
            glUniformMatrix4fv(uniform("u_view_from_model"), 1, GL_FALSE, glm::value_ptr(view * mesh->world_from_model));
            glUniform3fv(uniform("u_base_color"), 1, glm::value_ptr(mesh->base_color));
            glBindVertexArray(mesh->vertex_array);
            const auto offset = [](GLsizei first) { return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * sizeof(std::uint32_t)); };
            if (mesh->line_index_count > 0) glDrawElements(GL_LINES, mesh->line_index_count, GL_UNSIGNED_INT, offset(mesh->index_count));
            if (mesh->point_index_count > 0)
                glDrawElements(GL_POINTS, mesh->point_index_count, GL_UNSIGNED_INT, offset(mesh->index_count + mesh->line_index_count));
        }
    }
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glFinish();
    draw_ms_ = ms_since(draw_start);
    check_gl("drawing");

    // Read back; GL's row 0 is the bottom of the view, rendu's the top.
    const auto read_start = std::chrono::steady_clock::now();
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    bottom_up_.resize(count * 4);
    bottom_up_depth_.resize(count);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up_.data());
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, bottom_up_depth_.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glEnable(GL_DITHER);
    glUseProgram(0);
    check_gl("reading back");
    color_.resize(width, height);
    depth_.resize(width, height);
    const std::size_t w = static_cast<std::size_t>(width);
    for (int y = 0; y < height; ++y) {
        const std::size_t from = w * static_cast<std::size_t>(height - 1 - y);
        std::memcpy(color_.row(y).data(), bottom_up_.data() + from * 4, w * 4);
        std::memcpy(depth_.row(y).data(), bottom_up_depth_.data() + from, w * sizeof(float));
    }
    // --srgb: render_frame encodes the 8-bit shaded frame through a table; the same table here.
    const bool shaded = settings.view == ViewMode::Shaded || settings.view == ViewMode::Wireframe || settings.view == ViewMode::ShadedWireframe;
    if (settings.srgb && shaded) {
        static const std::array<std::uint8_t, 256> table = [] {
            std::array<std::uint8_t, 256> t{};
            for (int i = 0; i < 256; ++i)
                t[static_cast<std::size_t>(i)] = raster::to_rgba8(raster::Color(raster::linear_to_srgb(static_cast<float>(i) / 255.0f))).r;
            return t;
        }();
        for (std::size_t i = 0; i < color_.size(); ++i) {
            raster::Rgba8& px = color_.data()[i];
            px = {table[px.r], table[px.g], table[px.b], px.a};
        }
    }
    read_ms_ = ms_since(read_start);
}

}  // namespace app::viewer
