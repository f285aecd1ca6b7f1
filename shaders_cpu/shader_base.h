// Shared vertex-side plumbing of the 3D shaders: position to view and clip space, albedo fetch.
#pragma once

#include "shaders_cpu/lighting.h"
#include "shaders_cpu/transforms.h"
#include "raster/shader_contract.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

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
    // does not depend on z).
    glm::vec3 towards_eye(const glm::vec3& n, const glm::vec3& pos_view) const {
        const glm::vec3 ray = transforms.clip_from_view[2][3] != 0.0f ? pos_view : glm::vec3(0.0f, 0.0f, -1.0f);
        return two_sided && glm::dot(n, ray) > 0.0f ? -n : n;
    }
    template <Albedo A>
    glm::vec3 albedo(std::uint32_t i) const {
        if constexpr (A == Albedo::VertexColor || A == Albedo::TextureVertexColor) return base_color * mesh.colors[i];
        else return base_color;
    }
};

}  // namespace shaders
