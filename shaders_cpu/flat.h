// Flat: one Phong evaluation per triangle, with the face normal at the face centroid. Interpolates nothing.
#pragma once

#include "shaders_cpu/shader_base.h"

#include <glm/geometric.hpp>

namespace shaders {

template <Albedo A>
struct FlatShader : MeshShaderBase {
    template <class F> struct VaryingsOf {};
    using Varyings = VaryingsOf<float>;
    struct Face { glm::vec3 color; };
    LightingUniforms lighting;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {}}; }
    Face face(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) const {
        const glm::vec3 p0 = pos_view(i0), p1 = pos_view(i1), p2 = pos_view(i2);
        const glm::vec3 centroid = (p0 + p1 + p2) / 3.0f;
        // Counter-clockwise = front = towards +n.
        const glm::vec3 n = towards_eye(safe_normalize(glm::cross(p1 - p0, p2 - p0)), centroid);
        const glm::vec3 albedo_mean = (albedo<A>(i0) + albedo<A>(i1) + albedo<A>(i2)) / 3.0f;
        return {phong(n, centroid, albedo_mean, lighting)};
    }
    template <class F>
    Vec3<F> shade(const VaryingsOf<F>&, const raster::FragmentOf<F>&, const Face& face) const { return Vec3<F>(face.color); }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f, const Face& face) const {
        return shade<float>(in, {f.depth, f.front_facing}, face);
    }
};

}  // namespace shaders
