#include "app/render/render_3d.h"

#include "app/render/render_textured.h"
#include "app/scene/camera.h"
#include "raster/draw_batch.h"
#include "raster/lines_points.h"
#include "raster/multisample.h"
#include "shaders_cpu/debug_views.h"
#include "shaders_cpu/flat.h"
#include "shaders_cpu/gouraud.h"
#include "shaders_cpu/phong.h"
#include "shaders_cpu/unlit.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

namespace app {
namespace {

struct MeshContext {
    const Mesh& mesh;
    shaders::Transforms transforms;
    glm::vec3 base_color;
    shaders::LightingUniforms lighting;
    bool two_sided;
};

template <class S>
S make_shader(const MeshContext& m) {
    S s;
    s.mesh = mesh_view(m.mesh);
    s.transforms = m.transforms;
    s.base_color = m.base_color;
    s.two_sided = m.two_sided;
    if constexpr (requires { s.lighting; }) s.lighting = m.lighting;
    return s;
}

template <class S>
void add_mesh(const S& shader, const Mesh& mesh, const raster::DrawState& state, raster::DrawBatch& batch) {
    batch.add(shader, static_cast<std::uint32_t>(mesh.positions.size()), mesh.triangles, state);
}

// Runtime choice of shading becomes a type here, once per mesh.
template <shaders::Albedo A>
void add_shaded(const MeshContext& m, const RenderSettings& settings, const raster::DrawState& state, raster::DrawBatch& batch) {
    using namespace shaders;
    switch (settings.shading) {
        case Shading::Unlit: return add_mesh(make_shader<UnlitShader<A>>(m), m.mesh, state, batch);
        case Shading::Flat: return add_mesh(make_shader<FlatShader<A>>(m), m.mesh, state, batch);
        case Shading::Gouraud: return add_mesh(make_shader<GouraudShader<A>>(m), m.mesh, state, batch);
        case Shading::Blinn: {
            auto blinn = make_shader<PhongShader<A>>(m);
            blinn.specular = Specular::Blinn;
            return add_mesh(blinn, m.mesh, state, batch);
        }
        case Shading::Phong: break;
    }
    return add_mesh(make_shader<PhongShader<A>>(m), m.mesh, state, batch);
}

// `keep` holds the cached texture for the draw, so that the cache may drop it meanwhile.
shaders::TextureBinding bind_texture(const Scene& scene, const Material& m, const RenderSettings& settings, TextureCache& cache,
                                     std::shared_ptr<const raster::Texture2D>& keep) {
    const TextureImage& image = scene.model.textures[static_cast<std::size_t>(m.base_color_texture)];
    keep = cache.get(image, settings.srgb && image.srgb ? raster::TexelEncoding::Srgb : raster::TexelEncoding::Linear);
    shaders::TextureBinding b;
    b.texture = keep.get();
    b.sampler = m.sampler();
    if (settings.override_filter) b.sampler.filter = settings.filter;
    b.uv_matrix = m.uv_matrix();  // uv' = offset + R(rotation) diag(scale) uv, as Material::transform_uv
    b.uv_offset = m.uv_offset;
    return b;
}

// A mesh's lines and points, unlit: the vertex colour times the material colour, as UnlitShader. They show in the
// shaded and wireframe views (the depth, normals and overdraw views are of surfaces).
raster::DrawStats draw_lines_and_points(const Mesh& mesh, const glm::mat4& view, const glm::mat4& projection, const glm::vec3& base_color,
                                        const raster::DrawState& state, const raster::RenderTarget& target) {
    const glm::mat4 clip_from_model = projection * view * mesh.world_from_model;
    const bool has_colors = mesh.colors.size() == mesh.positions.size();
    std::vector<raster::ColoredClipVertex> vertices(mesh.positions.size());
    for (std::size_t i = 0; i < vertices.size(); ++i)
        vertices[i] = {clip_from_model * glm::vec4(mesh.positions[i], 1.0f), has_colors ? mesh.colors[i] * base_color : base_color};
    raster::DrawStats stats;
    // Lines and points have no coverage to sample: each sample gets them whole, and the first one's counts stand.
    for (raster::Framebuffer& plane : target.planes) {
        raster::DrawStats plane_stats = raster::draw_lines(vertices, mesh.lines, state.depth_test, plane, state.depth_mode);
        plane_stats += raster::draw_points(vertices, mesh.points, state.depth_test, plane, state.depth_mode);
        if (&plane == &target.first()) stats = plane_stats;
    }
    return stats;
}

// The depth view's distance as a function of NDC z = 2 stored - 1 (shaders_cpu/debug_views.h), for each projection
// and depth mode (app/scene/camera.cpp gives the forms these come from).
shaders::DepthShader::DistanceFromNdc depth_view_distance(const CameraSettings& camera, DepthMode depth) {
    const float n = camera.near_plane, f = camera.far_plane;
    const bool infinite = camera.perspective && camera.infinite_far;
    if (depth == DepthMode::Reversed) {
        // The reversed depth d = -stored = -(z + 1) / 2.
        if (!camera.perspective) return {(3.0f * f - n) / 2.0f, (f - n) / 2.0f, 1.0f, 0.0f};  // f - d (f - n)
        if (infinite) return {2.0f * n, 0.0f, -1.0f, -1.0f};                               // n / d
        return {2.0f * n * f, 0.0f, 3.0f * n - f, -(f - n)};                               // n f / (d (f - n) + n)
    }
    if (!camera.perspective) return shaders::DepthShader::orthographic_distance(n, f);
    if (infinite) return {2.0f * n, 0.0f, 1.0f, -1.0f};  // 2 n / (1 - z)
    return shaders::DepthShader::perspective_distance(n, f);
}

}  // namespace

shaders::LightingUniforms lighting_uniforms(const RenderSettings& settings, const glm::mat4& view_from_world) {
    shaders::LightingUniforms lighting;
    lighting.material = {settings.phong.ka, settings.phong.kd, settings.phong.ks, settings.phong.shininess};
    lighting.terms = {settings.terms.ambient ? 1.0f : 0.0f, settings.terms.diffuse ? 1.0f : 0.0f, settings.terms.specular ? 1.0f : 0.0f};
    lighting.light.color = settings.light.color;
    lighting.light.position_view = settings.light.headlight   ? glm::vec3(0.0f)
                                   : settings.light.view_space ? settings.light.position
                                                               : glm::vec3(view_from_world * glm::vec4(settings.light.position, 1.0f));
    return lighting;
}

raster::MeshView mesh_view(const Mesh& mesh) { return {mesh.positions, mesh.normals, mesh.colors, mesh.uvs, mesh.triangles}; }

raster::Cull mesh_cull(const Model& model, const Mesh& mesh, raster::Cull cull) {
    // A double-sided material (glTF doubleSided) shows its back faces too.
    return model.double_sided(mesh) ? raster::Cull::None : cull;
}

raster::DrawState draw_state(const RenderSettings& settings) {
    raster::DrawState state;
    state.cull = settings.cull_back ? raster::Cull::Back : raster::Cull::None;
    state.perspective_correct = perspective_correct(settings);
    state.threads = settings.thread_count();
    state.rasterizer = settings.rasterizer == RasterizerKind::Scanline ? raster::Rasterizer::Scanline : raster::Rasterizer::Halfspace;
    state.depth_mode = raster_depth_mode(settings.depth);
    return state;
}

FrameTarget begin_frame_target(raster::Framebuffer& frame, int msaa, bool sample_shading, SampleStorage storage,
                               std::optional<raster::ClearedFrame> cleared) {
    if (msaa <= 1) {
        if (storage != SampleStorage::Tiles || !cleared) return {nullptr, nullptr, raster::RenderTarget(frame)};
        thread_local raster::TileClear tile_clear;
        tile_clear.begin(frame, *cleared);
        return {nullptr, &tile_clear, tile_clear.target()};
    }
    thread_local raster::MultisampleFramebuffer samples;
    if (storage == SampleStorage::Tiles) {
        samples.begin_tiles(frame, msaa, cleared);
    } else {
        samples.resize(frame.width(), frame.height(), msaa);
        samples.begin(frame);
    }
    return {&samples, nullptr, samples.target(sample_shading)};
}

void FrameTarget::finish(raster::Framebuffer& frame, int threads) const {
    if (samples) samples->resolve(frame, threads);
    if (tile_clear) tile_clear->finish(threads);
}

FrameStats render_3d(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, raster::Framebuffer& frame,
                     std::optional<raster::Color> clear) {
    FrameStats stats;
    if (frame.width() == 0 || frame.height() == 0) return stats;
    const glm::mat4 view = view_from_world(camera);
    const glm::mat4 projection = clip_from_view(camera, frame.width(), frame.height(), settings.depth);

    raster::DrawState state = draw_state(settings);
    state.polygon_mode = settings.view == ViewMode::Wireframe         ? raster::PolygonMode::Line
                         : settings.view == ViewMode::ShadedWireframe ? raster::PolygonMode::FillAndLine
                                                                      : raster::PolygonMode::Fill;
    state.line_color = settings.wireframe_color;
    if (settings.view == ViewMode::Overdraw) {
        state.cull = raster::Cull::None;
        state.depth_test = false;
    }

    const shaders::LightingUniforms lighting = lighting_uniforms(settings, view);

    // The depth view stretches the model's distance range over black..white.
    float depth_lo = camera.near_plane, depth_hi = camera.far_plane;
    if (settings.view == ViewMode::Depth && settings.depth_view == DepthView::Linear) {
        float lo = camera.far_plane, hi = camera.near_plane;
        for (const Mesh& mesh : scene.model.meshes) {
            const glm::mat4 view_from_model = view * mesh.world_from_model;
            for (const glm::vec3& p : mesh.positions) {
                const float d = -(view_from_model * glm::vec4(p, 1.0f)).z;  // depth along the view axis, as the shader shows
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
        }
        depth_lo = std::max(camera.near_plane, lo);
        depth_hi = std::min(camera.far_plane, hi);
        if (!(depth_hi > depth_lo)) depth_hi = depth_lo + 1.0f;
    }

    // A scene built without one (a designated initialiser, a moved-from copy) gets a cache for this frame only.
    std::shared_ptr<TextureCache> cache = scene.textures ? scene.textures : std::make_shared<TextureCache>();
    // Every mesh's triangles go into one batch: one binning pass and three barriers for the whole frame.
    raster::DrawStats total;
    const bool shows_lines = settings.view == ViewMode::Shaded || settings.view == ViewMode::Wireframe ||
                             settings.view == ViewMode::ShadedWireframe;
    // A frame of filled triangles alone is one submission whose samples only its resolve reads: they can live tile by
    // tile. Lines and points go between submissions and into every sample, and edges into whole planes.
    const bool has_lines = shows_lines && std::any_of(scene.model.meshes.begin(), scene.model.meshes.end(), [](const Mesh& mesh) {
        return !mesh.lines.empty() || !mesh.points.empty();
    });
    const bool by_tiles = !has_lines && state.polygon_mode == raster::PolygonMode::Fill && state.rasterizer == raster::Rasterizer::Halfspace;
    // Drawn by tiles, the frame is cleared a tile at a time as the draws reach it, or its samples held by tiles start
    // from the cleared colour and depth and resolve writes each pixel once: the whole frame's clear is skipped.
    const bool clear_by_tiles = clear && by_tiles;
    if (clear && !clear_by_tiles) frame.clear(*clear, state.threads, state.depth_mode);
    const std::optional<raster::ClearedFrame> cleared =
        clear_by_tiles ? std::optional(raster::ClearedFrame{raster::to_rgba8(*clear), raster::far_depth(state.depth_mode)}) : std::nullopt;
    const FrameTarget frame_target =
        begin_frame_target(frame, settings.msaa, settings.sample_shading, by_tiles ? SampleStorage::Tiles : SampleStorage::WholeFrame, cleared);
    const raster::RenderTarget& target = frame_target.target;
    raster::MultisampleFramebuffer* const multisampled = frame_target.samples;
    raster::DrawBatch batch(target, state.threads);
    std::vector<std::shared_ptr<const raster::Texture2D>> bound;  // the batch's textures, alive until it is submitted
    const raster::Cull cull = state.cull;
    for (const Mesh& mesh : scene.model.meshes) {
        if (shows_lines && (!mesh.lines.empty() || !mesh.points.empty())) {
            assert(!frame_target.tile_clear);  // a frame with lines is not drawn by tiles: they reach no tile's hooks
            total += batch.submit();  // the lines go on top of what came before them, as in submission order
            if (multisampled) multisampled->load_all(state.threads);  // lines reach the samples outside the tiles' hooks
            total += draw_lines_and_points(mesh, view, projection, scene.model.base_color_of(mesh), state, target);
        }
        if (mesh.triangles.empty()) continue;
        const bool double_sided = scene.model.double_sided(mesh);
        state.cull = mesh_cull(scene.model, mesh, cull);
        const MeshContext m{mesh, shaders::Transforms::make(view * mesh.world_from_model, projection), scene.model.base_color_of(mesh), lighting,
                            double_sided};
        const bool has_colors = mesh.colors.size() == mesh.positions.size();
        switch (settings.view) {
            case ViewMode::Normals: add_mesh(make_shader<shaders::NormalsShader>(m), mesh, state, batch); break;
            case ViewMode::Overdraw: add_mesh(make_shader<shaders::OverdrawShader>(m), mesh, state, batch); break;
            case ViewMode::Depth: {
                auto s = make_shader<shaders::DepthShader>(m);
                if (settings.depth_view == DepthView::Handout) {
                    // Reversed depth shows as the handout's (z + 1) / 2 would show standard depth: 1 - d = (z + 2 + 1) / 2.
                    s.distance = settings.depth == DepthMode::Reversed ? shaders::DepthShader::DistanceFromNdc{2.0f, 1.0f, 1.0f, 0.0f}
                                                                       : shaders::DepthShader::ndc_z();
                    s.lo = -1.0f;
                    s.hi = 1.0f;
                } else {
                    s.distance = depth_view_distance(camera, settings.depth);
                    s.lo = depth_lo;
                    s.hi = depth_hi;
                }
                add_mesh(s, mesh, state, batch);
                break;
            }
            default:
                if (const Material* material = scene.model.textured_material(mesh)) {
                    const TexturedDraw d{mesh, m.transforms, m.base_color, lighting,
                                         bind_texture(scene, *material, settings, *cache, bound.emplace_back()), double_sided};
                    add_textured(d, settings.shading, state, batch);
                    break;
                }
                if (has_colors) add_shaded<shaders::Albedo::VertexColor>(m, settings, state, batch);
                else add_shaded<shaders::Albedo::Uniform>(m, settings, state, batch);
        }
    }
    total += batch.submit();
    frame_target.finish(frame, state.threads);
    cache->end_frame();
    stats.triangles_in = total.triangles_in;
    stats.triangles_clipped = total.triangles_clipped;
    stats.triangles_culled = total.triangles_culled;
    stats.triangles_drawn = total.triangles_drawn;
    stats.fragments_shaded = total.fragments_shaded;
    return stats;
}

}  // namespace app
