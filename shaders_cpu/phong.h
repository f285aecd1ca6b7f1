// Phong per fragment (the handout's §7.2 extension) and Blinn-Phong: view-space normal and position interpolated
// (6 floats per pixel, 9 with vertex colours), the normal renormalised, the lighting evaluated per pixel.
#pragma once

#include "shaders_cpu/shader_base.h"

namespace shaders {

template <Albedo A, Specular M>
struct PhongShader : MeshShaderBase {
    struct Plain { glm::vec3 normal_view, pos_view; };
    struct Colored { glm::vec3 normal_view, pos_view, color; };
    using Varyings = std::conditional_t<A == Albedo::VertexColor, Colored, Plain>;
    LightingUniforms lighting;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        const glm::vec3 p = pos_view(i);
        if constexpr (A == Albedo::VertexColor) return {pos_clip(p), {normal_view(i), p, albedo<A>(i)}};
        else return {pos_clip(p), {normal_view(i), p}};
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f) const {
        const glm::vec3 n = facing(safe_normalize(in.normal_view), f.front_facing);
        glm::vec3 color = base_color;
        if constexpr (A == Albedo::VertexColor) color = in.color;
        return lit<M>(n, in.pos_view, color, lighting);
    }
};

}  // namespace shaders
