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
#include <cmath>
#include <limits>
#include <vector>

namespace app {
namespace {

using shaders::VisibilityShader;

// The frame's number of each mesh's triangle 0: mesh m owns numbers [first[m], first[m + 1]).
std::vector<std::uint32_t> first_numbers(const Scene& scene) {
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

// Draws every mesh's filled triangles as render_3d does (same draw state, culling and double-sided rule), each
// fragment writing its triangle's number. Returns the colour of sample 0 (the frame's own colour at one sample).
const raster::Image<raster::Rgba8>& draw_visibility(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                                             const std::vector<std::uint32_t>& first, raster::Framebuffer& frame) {
    const raster::DrawState base = draw_state(settings);
    frame.clear(raster::Color(0.0f), base.threads, base.depth_mode);  // bytes 0: VisibilityShader::kNone
    const glm::mat4 view = view_from_world(camera);
    const glm::mat4 projection = clip_from_view(camera, frame.width(), frame.height(), settings.depth);
    thread_local raster::MultisampleFramebuffer multisampled;
    const bool multisample = settings.msaa > 1;
    if (multisample) {
        multisampled.resize(frame.width(), frame.height(), settings.msaa);
        multisampled.begin(frame);
    }
    // Sample shading changes where colour is evaluated, not which triangle each sample holds.
    const raster::RenderTarget target = multisample ? multisampled.target(false) : raster::RenderTarget(frame);
    raster::DrawBatch batch(target, base.threads);
    for (std::size_t m = 0; m < scene.model.meshes.size(); ++m) {
        const Mesh& mesh = scene.model.meshes[m];
        if (mesh.triangles.empty()) continue;
        raster::DrawState state = base;
        if (scene.model.double_sided(mesh)) state.cull = raster::Cull::None;
        VisibilityShader shader;
        shader.mesh = {mesh.positions, mesh.normals, mesh.colors, mesh.uvs, mesh.triangles};
        shader.transforms = shaders::Transforms::make(view * mesh.world_from_model, projection);
        shader.first_number = first[m];
        batch.add(shader, static_cast<std::uint32_t>(mesh.positions.size()), mesh.triangles, state);
    }
    batch.submit();
    if (!multisample) return frame.color;
    multisampled.resolve(frame, base.threads);  // the depth of sample 0 into `frame`, as the colour pass leaves it
    return multisampled.plane(0).color;
}

// One triangle's corners, ready to be interpolated at any pixel: the perspective-correct weights of a point seen
// through NDC (x, y) are inverse(M) (x, y, 1), normalised to sum 1, where M's columns are the corners' clip x, y, w.
// That holds for a triangle that crosses the near plane too (homogeneous rasterization), so no clipping is needed.
struct TriangleAttributes {
    glm::dmat3 weights_from_ndc{1.0};
    glm::dvec3 position[3];      // world
    glm::dvec3 normal[3];        // view space, not yet normalised
    glm::dvec2 uv[3];
    bool has_normals = false, has_uvs = false;
    glm::dvec3 face_normal{0.0};  // view space, towards the side the triangle is seen from when two-sided

    glm::dvec3 weights(double x_ndc, double y_ndc) const {
        glm::dvec3 b = weights_from_ndc * glm::dvec3(x_ndc, y_ndc, 1.0);
        const double sum = b.x + b.y + b.z;
        if (!(std::abs(sum) > 0.0) || !std::isfinite(sum)) return glm::dvec3(1.0 / 3.0);  // seen edge-on
        return b / sum;
    }
};

TriangleAttributes attributes_of(const Mesh& mesh, std::uint32_t triangle, const glm::dmat4& view_from_model, const glm::dmat4& clip_from_view,
                                 const glm::dmat3& normal_view_from_model, const glm::dmat4& world_from_model, bool two_sided) {
    TriangleAttributes a;
    const glm::uvec3 t = mesh.triangles[triangle];
    const std::uint32_t corner[3] = {t.x, t.y, t.z};
    glm::dmat3 clip_xyw;
    glm::dvec3 view_pos[3];
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4 model(glm::dvec3(mesh.positions[corner[i]]), 1.0);
        view_pos[i] = glm::dvec3(view_from_model * model);
        const glm::dvec4 clip = clip_from_view * glm::dvec4(view_pos[i], 1.0);
        clip_xyw[i] = glm::dvec3(clip.x, clip.y, clip.w);
        a.position[i] = glm::dvec3(world_from_model * model);
    }
    a.weights_from_ndc = glm::inverse(clip_xyw);
    a.has_normals = mesh.normals.size() == mesh.positions.size();
    a.has_uvs = mesh.uvs.size() == mesh.positions.size();
    for (int i = 0; i < 3; ++i) {
        if (a.has_normals) a.normal[i] = normal_view_from_model * glm::dvec3(mesh.normals[corner[i]]);
        if (a.has_uvs) a.uv[i] = glm::dvec2(mesh.uvs[corner[i]]);
    }
    // Counter-clockwise is the front, towards +cross. The eye ray runs through the triangle's first corner in
    // perspective and along -z in an orthographic view, as MeshShaderBase::towards_eye.
    a.face_normal = glm::cross(view_pos[1] - view_pos[0], view_pos[2] - view_pos[0]);
    const glm::dvec3 ray = clip_from_view[2][3] != 0.0 ? view_pos[0] : glm::dvec3(0.0, 0.0, -1.0);
    const bool back = glm::dot(a.face_normal, ray) > 0.0;
    // A two-sided back face shows the other side, lit with the normal reversed (the shaders' `facing`).
    if (two_sided && back) {
        a.face_normal = -a.face_normal;
        for (glm::dvec3& n : a.normal) n = -n;
    }
    return a;
}

glm::vec3 unit_or_zero(const glm::dvec3& v) {
    const double length = glm::length(v);
    return length > 0.0 && std::isfinite(length) ? glm::vec3(v / length) : glm::vec3(0.0f);
}

}  // namespace

void render_aovs(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, int width, int height, AovSet set,
                 AovBuffers& out, raster::Framebuffer* visibility) {
    out.set = set;
    const std::vector<std::uint32_t> first = first_numbers(scene);
    // Kept from frame to frame, as render_3d keeps its samples: a fresh frame's pages cost more than the pass.
    thread_local raster::Framebuffer own;
    raster::Framebuffer& frame = visibility ? *visibility : own;
    frame.resize(width, height);
    const raster::Image<raster::Rgba8>& numbers = draw_visibility(scene, camera, settings, first, frame);

    // Sized here, filled below: every pixel is written, the background's too.
    const auto size = [&](auto& image, bool wanted) {
        if (!wanted) image = {};
        else if (image.width() != width || image.height() != height) image.resize(width, height);
    };
    size(out.covered, true);
    size(out.depth, set.has(Aov::Depth));
    size(out.normal, set.has(Aov::Normal));
    size(out.position, set.has(Aov::Position));
    size(out.uv, set.has(Aov::Uv));
    size(out.mesh_id, set.has(Aov::MeshId));
    size(out.triangle_id, set.has(Aov::TriangleId));

    const glm::mat4 view = view_from_world(camera);
    const glm::dmat4 projection(clip_from_view(camera, width, height, settings.depth));
    struct MeshMatrices { glm::dmat4 view_from_model, world_from_model; glm::dmat3 normal_view_from_model; bool two_sided; };
    std::vector<MeshMatrices> matrices;
    if (set.needs_attributes())
        for (const Mesh& mesh : scene.model.meshes) {
            const shaders::Transforms t = shaders::Transforms::make(view * mesh.world_from_model, glm::mat4(projection));
            matrices.push_back({glm::dmat4(t.view_from_model), glm::dmat4(mesh.world_from_model), glm::dmat3(t.normal_view_from_model),
                                scene.model.double_sided(mesh)});
        }

    constexpr float kFar = std::numeric_limits<float>::infinity();
    raster::parallel_for(height, settings.thread_count(), [&](int y) {
        const raster::Rgba8* row = numbers.row(y).data();
        const float* depth_row = frame.depth.row(y).data();
        std::uint8_t* covered = out.covered.row(y).data();
        float* depth = set.has(Aov::Depth) ? out.depth.row(y).data() : nullptr;
        glm::vec3* normal = set.has(Aov::Normal) ? out.normal.row(y).data() : nullptr;
        glm::vec3* position = set.has(Aov::Position) ? out.position.row(y).data() : nullptr;
        glm::vec2* uv = set.has(Aov::Uv) ? out.uv.row(y).data() : nullptr;
        std::uint32_t* mesh_id = set.has(Aov::MeshId) ? out.mesh_id.row(y).data() : nullptr;
        std::uint32_t* triangle_id = set.has(Aov::TriangleId) ? out.triangle_id.row(y).data() : nullptr;
        std::uint32_t cached = VisibilityShader::kNone;  // neighbours mostly share a triangle: set it up once for them
        TriangleAttributes attributes;
        const double y_ndc = 1.0 - 2.0 * (y + 0.5) / height;
        for (int x = 0; x < width; ++x) {
            const std::uint32_t number = VisibilityShader::decode(row[x]);
            covered[x] = number != VisibilityShader::kNone;
            if (!covered[x]) {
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
            if (depth) depth[x] = view_distance_from_depth(depth_row[x], camera, settings.depth);
            if (!set.needs_attributes()) continue;
            if (number != cached) {
                const MeshMatrices& mm = matrices[mesh];
                attributes = attributes_of(scene.model.meshes[mesh], triangle, mm.view_from_model, projection, mm.normal_view_from_model,
                                           mm.world_from_model, mm.two_sided);
                cached = number;
            }
            const glm::dvec3 b = attributes.weights(2.0 * (x + 0.5) / width - 1.0, y_ndc);
            const auto mix = [&](const auto& corner) { return b.x * corner[0] + b.y * corner[1] + b.z * corner[2]; };
            if (position) position[x] = glm::vec3(mix(attributes.position));
            if (normal) normal[x] = unit_or_zero(attributes.has_normals ? mix(attributes.normal) : attributes.face_normal);
            if (uv) uv[x] = attributes.has_uvs ? glm::vec2(mix(attributes.uv)) : glm::vec2(0.0f);
        }
    });
}

AovBuffers render_aovs(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, int width, int height, AovSet set,
                       raster::Framebuffer* visibility) {
    AovBuffers out;
    render_aovs(scene, camera, settings, width, height, set, out, visibility);
    return out;
}

}  // namespace app
