// Normals sum in double: float cross products of coordinates near 1e38 overflow, near 1e-40 they vanish.
#include "app/scene/mesh_transform.h"

#include "app/scene/mesh_numerics.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <bit>
#include <cstdint>
#include <unordered_map>

namespace app {

using namespace mesh_numerics;

namespace {

struct PositionKey {
    std::array<std::uint32_t, 3> bits;
    friend bool operator==(const PositionKey&, const PositionKey&) = default;
};
struct PositionKeyHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 0xcbf29ce484222325ull;
        for (std::uint32_t b : k.bits) h = (h ^ b) * 0x100000001b3ull;
        return static_cast<std::size_t>(h);
    }
};
PositionKey key_of(const glm::vec3& p) {
    // + 0.0f folds -0 into +0: the two compare equal, so they are the same place.
    return {{std::bit_cast<std::uint32_t>(p.x + 0.0f), std::bit_cast<std::uint32_t>(p.y + 0.0f),
             std::bit_cast<std::uint32_t>(p.z + 0.0f)}};
}

}  // namespace

void fill_color(Mesh& mesh, const raster::Color& color) { mesh.colors.assign(mesh.positions.size(), color); }

void compute_normals(Mesh& mesh, NormalWeighting weighting, NormalSharing sharing) {
    const std::size_t n = mesh.positions.size();
    // group[i]: the slot vertex i accumulates into (itself, or the first vertex at the same position).
    std::vector<std::uint32_t> group(n);
    if (sharing == NormalSharing::ByPosition) {
        std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> first;
        first.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            group[i] = first.try_emplace(key_of(mesh.positions[i]), static_cast<std::uint32_t>(i)).first->second;
    } else {
        for (std::size_t i = 0; i < n; ++i) group[i] = static_cast<std::uint32_t>(i);
    }
    std::vector<glm::dvec3> sum(n, glm::dvec3(0.0));
    for (const glm::uvec3& t : mesh.triangles) {
        if (t.x >= n || t.y >= n || t.z >= n) continue;
        const glm::vec3 &p0 = mesh.positions[t.x], &p1 = mesh.positions[t.y], &p2 = mesh.positions[t.z];
        if (!is_finite(p0) || !is_finite(p1) || !is_finite(p2)) continue;
        glm::dvec3 face = glm::cross(to_double(p1) - to_double(p0), to_double(p2) - to_double(p0));
        const double len = glm::length(face);
        if (!(len > 0.0) || !std::isfinite(len)) continue;
        if (weighting == NormalWeighting::UnitAverage) face /= len;
        sum[group[t.x]] += face;
        sum[group[t.y]] += face;
        sum[group[t.z]] += face;
    }
    mesh.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3& s = sum[group[i]];
        const double len = glm::length(s);
        mesh.normals[i] = len > 0.0 && std::isfinite(len) ? glm::vec3(s / len) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

void make_flat_shaded(Mesh& mesh) {
    Mesh flat;
    flat.name = mesh.name;
    flat.material = mesh.material;
    flat.world_from_model = mesh.world_from_model;
    const std::size_t n = mesh.positions.size();
    const bool has_colors = mesh.colors.size() == n, has_uvs = mesh.uvs.size() == n;
    for (const glm::uvec3& t : mesh.triangles) {
        if (t.x >= n || t.y >= n || t.z >= n) continue;
        const auto base = static_cast<std::uint32_t>(flat.positions.size());
        const glm::dvec3 p0 = to_double(mesh.positions[t.x]), p1 = to_double(mesh.positions[t.y]),
                         p2 = to_double(mesh.positions[t.z]);
        const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
        const double len = glm::length(face);
        const glm::vec3 normal = len > 0.0 && std::isfinite(len) ? glm::vec3(face / len) : glm::vec3(0.0f, 0.0f, 1.0f);
        for (std::uint32_t corner : {t.x, t.y, t.z}) {
            flat.positions.push_back(mesh.positions[corner]);
            flat.normals.push_back(normal);
            if (has_colors) flat.colors.push_back(mesh.colors[corner]);
            if (has_uvs) flat.uvs.push_back(mesh.uvs[corner]);
        }
        flat.triangles.push_back({base, base + 1, base + 2});
    }
    // Lines and points keep their own vertices, appended after the triangles' corners.
    const auto append_vertex = [&](std::uint32_t i) {
        const auto index = static_cast<std::uint32_t>(flat.positions.size());
        flat.positions.push_back(mesh.positions[i]);
        flat.normals.push_back(mesh.normals.size() == n ? mesh.normals[i] : glm::vec3(0.0f, 0.0f, 1.0f));
        if (has_colors) flat.colors.push_back(mesh.colors[i]);
        if (has_uvs) flat.uvs.push_back(mesh.uvs[i]);
        return index;
    };
    for (const glm::uvec2& l : mesh.lines)
        if (l.x < n && l.y < n) flat.lines.push_back({append_vertex(l.x), append_vertex(l.y)});
    for (std::uint32_t p : mesh.points)
        if (p < n) flat.points.push_back(append_vertex(p));
    mesh = std::move(flat);
}

void apply_transform(Mesh& mesh, const glm::mat4& m) {
    const glm::dmat4 md(m);
    for (glm::vec3& p : mesh.positions) {
        const glm::dvec4 q = md * glm::dvec4(to_double(p), 1.0);
        p = to_float(glm::dvec3(q) / (q.w != 0.0 ? q.w : 1.0));
    }
    const NormalTransform normal_transform(m);
    for (glm::vec3& n : mesh.normals) n = normal_transform(n);
    // A mirroring transform turns counter-clockwise triangles clockwise: swap two corners so front stays front.
    if (determinant3(m) < 0.0)
        for (glm::uvec3& t : mesh.triangles) std::swap(t.y, t.z);
}

void apply_rotation(Mesh& mesh, const glm::vec3& axis, float angle_radians) {
    const float len = glm::length(axis);
    if (!(len > 0.0f)) return;
    apply_transform(mesh, glm::rotate(glm::mat4(1.0f), angle_radians, axis / len));
}

void apply_translation(Mesh& mesh, const glm::vec3& offset) {
    for (glm::vec3& p : mesh.positions) p += offset;
}

void apply_scale(Mesh& mesh, const glm::vec3& factors) { apply_transform(mesh, glm::scale(glm::mat4(1.0f), factors)); }

void apply_scale(Mesh& mesh, float factor) { apply_scale(mesh, glm::vec3(factor)); }

Mesh flatten(const Model& model) {
    Mesh out;
    out.name = model.source;
    bool all_normals = !model.meshes.empty(), all_uvs = !model.meshes.empty(), any_colors = false;
    bool materials_differ = false;
    for (const Mesh& mesh : model.meshes) {
        all_normals = all_normals && mesh.normals.size() == mesh.positions.size();
        all_uvs = all_uvs && mesh.uvs.size() == mesh.positions.size();
        any_colors = any_colors || mesh.colors.size() == mesh.positions.size();
        materials_differ = materials_differ || mesh.material != model.meshes.front().material;
    }
    const auto base_color = [&](int material) {
        return material >= 0 && static_cast<std::size_t>(material) < model.materials.size()
                   ? model.materials[static_cast<std::size_t>(material)].base_color
                   : raster::Color(1.0f);
    };
    // Different materials only survive as colours; one shared material stays a material.
    const bool with_colors = any_colors || materials_differ;
    out.material = materials_differ || model.meshes.empty() ? -1 : model.meshes.front().material;
    for (const Mesh& source : model.meshes) {
        Mesh mesh = source;
        apply_transform(mesh, mesh.world_from_model);
        const auto base = static_cast<std::uint32_t>(out.positions.size());
        out.positions.insert(out.positions.end(), mesh.positions.begin(), mesh.positions.end());
        if (all_normals) out.normals.insert(out.normals.end(), mesh.normals.begin(), mesh.normals.end());
        if (all_uvs) out.uvs.insert(out.uvs.end(), mesh.uvs.begin(), mesh.uvs.end());
        if (with_colors) {
            if (mesh.colors.size() == mesh.positions.size()) {
                const raster::Color tint = materials_differ ? base_color(mesh.material) : raster::Color(1.0f);
                for (const glm::vec3& c : mesh.colors) out.colors.push_back(c * tint);
            } else {
                out.colors.insert(out.colors.end(), mesh.positions.size(), base_color(mesh.material));
            }
        }
        for (const glm::uvec3& t : mesh.triangles) out.triangles.push_back(t + base);
        for (const glm::uvec2& l : mesh.lines) out.lines.push_back(l + base);
        for (std::uint32_t p : mesh.points) out.points.push_back(p + base);
    }
    return out;
}

}  // namespace app
