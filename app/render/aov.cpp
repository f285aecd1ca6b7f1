#include "app/render/aov.h"

#include "app/render/render_3d.h"
#include "app/scene/camera.h"
#include "app/scene/error.h"
#include "raster/draw_batch.h"
#include "raster/multisample.h"
#include "raster/parallel.h"
#include "shaders_cpu/visibility.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <vector>

namespace app {
namespace {

using shaders::VisibilityShader;

// The frame's number of each mesh's triangle 0: mesh m owns numbers [first[m], first[m + 1]).
std::vector<std::uint32_t> first_number_of_mesh(const Scene& scene) {
    std::vector<std::uint32_t> first{0};
    std::uint64_t total = 0;
    for (const Mesh& mesh : scene.model.meshes) {
        total += mesh.triangles.size();
        if (total > VisibilityShader::kMaxTriangles)
            throw InputError(scene.name + ": more than " + std::to_string(VisibilityShader::kMaxTriangles) +
                             " triangles, more than --aov can number");
        first.push_back(static_cast<std::uint32_t>(total));
    }
    return first;
}

// Draws every mesh's filled triangles with the colour pass's draw state and culling, each fragment writing its
// triangle's number. Returns sample 0's colour plane; `frame` is left with sample 0's depth, as the colour frame is.
const raster::Image<raster::Rgba8>& draw_visibility(const Scene& scene, const RenderSettings& settings, const std::vector<shaders::Transforms>& transforms,
                                                    const std::vector<std::uint32_t>& first, raster::Framebuffer& frame) {
    const raster::DrawState base = draw_state(settings);
    frame.clear(raster::Color(0.0f), base.threads, base.depth_mode);  // bytes 0: VisibilityShader::kNone
    // Sample shading changes where colour is evaluated, not which triangle each sample holds.
    const FrameTarget frame_target = begin_frame_target(frame, settings.msaa, false, SampleStorage::WholeFrame);  // plane 0 is read
    raster::MultisampleFramebuffer* const multisampled = frame_target.samples;
    const raster::RenderTarget& target = frame_target.target;
    raster::DrawBatch batch(target, base.threads);
    for (std::size_t m = 0; m < scene.model.meshes.size(); ++m) {
        const Mesh& mesh = scene.model.meshes[m];
        if (mesh.triangles.empty()) continue;
        raster::DrawState state = base;
        state.cull = mesh_cull(scene.model, mesh, base.cull);
        VisibilityShader shader;
        shader.mesh = mesh_view(mesh);
        shader.transforms = transforms[m];
        shader.first_number = first[m];
        batch.add(shader, static_cast<std::uint32_t>(mesh.positions.size()), mesh.triangles, state);
    }
    batch.submit();
    if (!multisampled) return frame.color;
    // The samples are kept from frame to frame and begin() loads only the tiles a triangle reaches: the others still
    // hold an earlier frame's numbers until they are loaded from the cleared frame.
    multisampled->load_all(base.threads);
    multisampled->resolve(frame, base.threads);  // sample 0's depth into `frame`, as the colour pass's resolve does
    return multisampled->plane(0).color;
}

// One triangle's corners, ready to be interpolated anywhere: the perspective-correct weights of the point seen through
// NDC (x, y) are inverse(M) (x, y, 1), normalised to sum 1, where M's columns are the corners' clip x, y, w. That holds
// for a triangle that crosses the near plane too (homogeneous rasterization), so no clipping is needed; and det(M) > 0
// is OpenGL's counter-clockwise front face, the rasterizer's facing.
struct TriangleCorners {
    glm::dmat3 weights_from_ndc{1.0};
    glm::dvec3 position[3];      // world
    glm::dvec3 normal[3];        // view space, unit, as the shaders' normal_view(); reversed on a two-sided back face
    glm::dvec2 uv[3];
    bool has_normals = false, has_uvs = false;
    glm::dvec3 face_normal{0.0};  // view space, counter-clockwise's side; reversed on a two-sided back face

    glm::dvec3 weights(double x_ndc, double y_ndc) const {
        glm::dvec3 b = weights_from_ndc * glm::dvec3(x_ndc, y_ndc, 1.0);
        const double sum = b.x + b.y + b.z;
        if (!(std::abs(sum) > 0.0) || !std::isfinite(sum)) return glm::dvec3(1.0 / 3.0);  // seen edge-on
        return b / sum;
    }
};

struct MeshMatrices {
    glm::dmat4 view_from_model, clip_from_view, world_from_model;
    glm::dmat3 normal_view_from_model;
    bool two_sided;
};

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
    const double length = glm::length(v);
    return length > 0.0 && std::isfinite(length) ? v / length : glm::dvec3(0.0);
}

TriangleCorners corners_of(const Mesh& mesh, std::uint32_t triangle, const MeshMatrices& m) {
    TriangleCorners c;
    const glm::uvec3 t = mesh.triangles[triangle];
    const std::uint32_t corner[3] = {t.x, t.y, t.z};
    glm::dmat3 clip_xyw;
    glm::dvec3 view_pos[3];
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4 model(glm::dvec3(mesh.positions[corner[i]]), 1.0);
        view_pos[i] = glm::dvec3(m.view_from_model * model);
        const glm::dvec4 clip = m.clip_from_view * glm::dvec4(view_pos[i], 1.0);
        clip_xyw[i] = glm::dvec3(clip.x, clip.y, clip.w);
        c.position[i] = glm::dvec3(m.world_from_model * model);
    }
    c.weights_from_ndc = glm::inverse(clip_xyw);
    c.has_normals = mesh.normals.size() == mesh.positions.size();
    c.has_uvs = mesh.uvs.size() == mesh.positions.size();
    // A two-sided material's back face shows its other side, lit with the normal reversed (the shaders' facing()).
    const double side = m.two_sided && glm::determinant(clip_xyw) < 0.0 ? -1.0 : 1.0;
    for (int i = 0; i < 3; ++i) {
        if (c.has_normals) c.normal[i] = side * unit_or_zero(m.normal_view_from_model * glm::dvec3(mesh.normals[corner[i]]));
        if (c.has_uvs) c.uv[i] = glm::dvec2(mesh.uvs[corner[i]]);
    }
    c.face_normal = side * glm::cross(view_pos[1] - view_pos[0], view_pos[2] - view_pos[0]);
    return c;
}

// Fits an image to the frame, keeping its memory, or drops it when the buffer is not asked for.
template <class T>
void fit_or_clear(raster::Image<T>& image, bool wanted, int width, int height) {
    if (!wanted) image = {};
    else if (image.width() != width || image.height() != height) image.resize(width, height);
}

}  // namespace

void check_aov_scene(const Scene& scene, const RenderSettings& settings) {
    if (settings.view == ViewMode::Wireframe)
        throw UsageError("--aov describes filled triangles, and --view wireframe fills none: show them shaded, or drop --aov");
    if (settings.view == ViewMode::Overdraw)
        throw UsageError("--aov takes each pixel's front-most triangle, and --view overdraw tests no depth: show them shaded, or drop --aov");
    first_number_of_mesh(scene);
}

void render_aovs(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, const raster::Framebuffer& colour,
                 AovSet set, AovBuffers& out, raster::Framebuffer* visibility) {
    check_aov_scene(scene, settings);
    const int width = colour.width(), height = colour.height();
    out.set = set;
    const std::vector<std::uint32_t> first = first_number_of_mesh(scene);
    const glm::mat4 view = view_from_world(camera);
    const glm::mat4 projection = clip_from_view(camera, width, height, settings.depth);
    std::vector<shaders::Transforms> transforms;
    std::vector<MeshMatrices> matrices;
    for (const Mesh& mesh : scene.model.meshes) {
        const shaders::Transforms& t = transforms.emplace_back(shaders::Transforms::make(view * mesh.world_from_model, projection));
        matrices.push_back({glm::dmat4(t.view_from_model), glm::dmat4(t.clip_from_view), glm::dmat4(mesh.world_from_model),
                            glm::dmat3(t.normal_view_from_model), scene.model.double_sided(mesh)});
    }

    // Kept from frame to frame, as render_3d keeps its samples: a fresh frame's pages cost more than the pass.
    thread_local raster::Framebuffer own;
    raster::Framebuffer& frame = visibility ? *visibility : own;
    frame.resize(width, height);
    const raster::Image<raster::Rgba8>& triangle_numbers = draw_visibility(scene, settings, transforms, first, frame);

    // Sized here, filled below: every pixel is written, the background's too.
    fit_or_clear(out.covered, true, width, height);
    fit_or_clear(out.depth, set.has(Aov::Depth), width, height);
    fit_or_clear(out.normal, set.has(Aov::Normal), width, height);
    fit_or_clear(out.position, set.has(Aov::Position), width, height);
    fit_or_clear(out.uv, set.has(Aov::Uv), width, height);
    fit_or_clear(out.mesh_id, set.has(Aov::MeshId), width, height);
    fit_or_clear(out.triangle_id, set.has(Aov::TriangleId), width, height);

    // Every value is taken where sample 0's coverage and depth were: the pixel centre, moved by sample 0's offset
    // (sixteenths of a pixel, y down as the rasterizer's window) under multisampling.
    const glm::dvec2 sample = glm::dvec2(raster::standard_pattern(std::max(1, settings.msaa)).offset[0]) / 16.0 + 0.5;
    constexpr float kFar = std::numeric_limits<float>::infinity();
    raster::parallel_for(height, settings.thread_count(), [&](int y) {
        const raster::Rgba8* numbers = triangle_numbers.row(y).data();
        const float* pass_depth = frame.depth.row(y).data();
        const float* colour_depth = colour.depth.row(y).data();
        std::uint8_t* covered = out.covered.row(y).data();
        float* depth = set.has(Aov::Depth) ? out.depth.row(y).data() : nullptr;
        glm::vec3* normal = set.has(Aov::Normal) ? out.normal.row(y).data() : nullptr;
        glm::vec3* position = set.has(Aov::Position) ? out.position.row(y).data() : nullptr;
        glm::vec2* uv = set.has(Aov::Uv) ? out.uv.row(y).data() : nullptr;
        std::uint32_t* mesh_id = set.has(Aov::MeshId) ? out.mesh_id.row(y).data() : nullptr;
        std::uint32_t* triangle_id = set.has(Aov::TriangleId) ? out.triangle_id.row(y).data() : nullptr;
        std::uint32_t cached_number = VisibilityShader::kNone;  // neighbours mostly share a triangle: set it up once for them
        TriangleCorners corners;
        const double y_ndc = 1.0 - 2.0 * (y + sample.y) / height;
        for (int x = 0; x < width; ++x) {
            const std::uint32_t number = VisibilityShader::decode(numbers[x]);
            // A 2D primitive, a line or a point in front of the triangle left the colour frame another depth. A number
            // past the frame's triangles cannot come from this pass; it is refused rather than trusted.
            const bool shows = number != VisibilityShader::kNone && number <= first.back() &&
                               std::bit_cast<std::uint32_t>(pass_depth[x]) == std::bit_cast<std::uint32_t>(colour_depth[x]);
            covered[x] = shows;
            if (!shows) {
                if (depth) depth[x] = kFar;
                if (normal) normal[x] = glm::vec3(0.0f);
                if (position) position[x] = glm::vec3(0.0f);
                if (uv) uv[x] = glm::vec2(0.0f);
                if (mesh_id) mesh_id[x] = kNoId;
                if (triangle_id) triangle_id[x] = kNoId;
                continue;
            }
            const std::uint32_t k = number - 1;
            const auto mesh = static_cast<std::uint32_t>(std::upper_bound(first.begin(), first.end(), k) - first.begin() - 1);
            const std::uint32_t triangle = k - first[mesh];
            if (mesh_id) mesh_id[x] = mesh;
            if (triangle_id) triangle_id[x] = triangle;
            if (depth) depth[x] = view_distance_from_depth(pass_depth[x], camera, settings.depth);
            if (!set.needs_attributes()) continue;
            if (number != cached_number) {
                corners = corners_of(scene.model.meshes[mesh], triangle, matrices[mesh]);
                cached_number = number;
            }
            const glm::dvec3 b = corners.weights(2.0 * (x + sample.x) / width - 1.0, y_ndc);
            const auto mix = [&](const auto& corner) { return b.x * corner[0] + b.y * corner[1] + b.z * corner[2]; };
            if (position) position[x] = glm::vec3(mix(corners.position));
            if (normal) normal[x] = glm::vec3(unit_or_zero(corners.has_normals ? mix(corners.normal) : corners.face_normal));
            if (uv) uv[x] = corners.has_uvs ? glm::vec2(mix(corners.uv)) : glm::vec2(0.0f);
        }
    });
}

AovBuffers render_aovs(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, const raster::Framebuffer& colour,
                       AovSet set) {
    AovBuffers out;
    render_aovs(scene, camera, settings, colour, set, out);
    return out;
}

}  // namespace app
