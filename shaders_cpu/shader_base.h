// Shared vertex-side plumbing of the 3D shaders: position to view and clip space, albedo fetch.
#pragma once

#include "shaders_cpu/lighting.h"
#include "shaders_cpu/transforms.h"
#include "raster/shader_contract.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <span>

namespace shaders {

struct MeshShaderBase {
    raster::MeshView mesh;
    Transforms transforms;
    glm::vec3 base_color{1.0f};  // material colour; multiplies vertex colours
    // A double-sided material (glTF doubleSided) lights each side with the normal that faces it; one-sided back faces
    // are culled, or, with culling off, lit as OpenGL does, with the normal as given.
    bool two_sided = false;

    glm::vec3 pos_view(std::uint32_t i) const { return glm::vec3(transforms.view_from_model * glm::vec4(mesh.positions[i], 1.0f)); }
    glm::vec4 pos_clip(const glm::vec3& view) const { return transforms.clip_from_view * glm::vec4(view, 1.0f); }
    glm::vec3 normal_view(std::uint32_t i) const { return safe_normalize(transforms.normal_view_from_model * mesh.normals[i]); }
    // Per fragment: the normal reversed on a two-sided back face (glTF's rule).
    template <class V>
    V facing(const V& n, bool front_facing) const { return two_sided && !front_facing ? -n : n; }
    // Per vertex or per face, where the rasterizer's facing is not known yet: the normal turned towards the eye. The
    // eye ray runs from the origin through pos_view in perspective, along -Z in an orthographic view (whose clip w
    // does not depend on z). V is glm::vec3 for one vertex, or WideVec3 for a vertex per lane.
    template <class V>
    V towards_eye(const V& n, const V& pos_view) const {
        if (!two_sided) return n;
        const V ray = transforms.clip_from_view[2][3] != 0.0f ? pos_view : V(glm::vec3(0.0f, 0.0f, -1.0f));
        return raster::select(raster::dot(n, ray) > 0.0f, -n, n);
    }
    template <Albedo A>
    glm::vec3 albedo(std::uint32_t i) const {
        if constexpr (A == Albedo::VertexColor || A == Albedo::TextureVertexColor) return base_color * mesh.colors[i];
        else return base_color;
    }

    // The same over vertices first .. first + 7, lane j the bits of the function above on vertex first + j.
    using Vec3x8 = raster::WideVec3<raster::Float8>;
    static Vec3x8 gather(std::span<const glm::vec3> stream, std::uint32_t first) {
        Vec3x8 r(0.0f);
        for (int j = 0; j < raster::kLanes; ++j) {
            const glm::vec3& v = stream[first + static_cast<std::uint32_t>(j)];
            r.x[j] = v.x;
            r.y[j] = v.y;
            r.z[j] = v.z;
        }
        return r;
    }
    Vec3x8 pos_view_lanes(std::uint32_t first) const {
        const raster::WideVec4<raster::Float8> p = transform_point(transforms.view_from_model, gather(mesh.positions, first));
        return {p.x, p.y, p.z};
    }
    raster::WideVec4<raster::Float8> pos_clip_lanes(const Vec3x8& view) const { return transform_point(transforms.clip_from_view, view); }
    Vec3x8 normal_view_lanes(std::uint32_t first) const {
        return safe_normalize(transform_vector(transforms.normal_view_from_model, gather(mesh.normals, first)));
    }
    template <Albedo A>
    Vec3x8 albedo_lanes(std::uint32_t first) const {
        if constexpr (A == Albedo::VertexColor || A == Albedo::TextureVertexColor) return Vec3x8(base_color) * gather(mesh.colors, first);
        else return Vec3x8(base_color);
    }
};

}  // namespace shaders
