// Gouraud: the handout's vertex shader. Phong is evaluated per vertex and the colour interpolated: 3 floats per pixel.
#pragma once

#include "shaders_cpu/shader_base.h"

namespace shaders {

template <Albedo A>
struct GouraudShader : MeshShaderBase {
    template <class F> struct VaryingsOf { Vec3<F> color; };
    using Varyings = VaryingsOf<float>;
    LightingUniforms lighting;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        const glm::vec3 p = pos_view(i);
        return {pos_clip(p), {phong(towards_eye(normal_view(i), p), p, albedo<A>(i), lighting)}};
    }
    raster::LaneVertexOut<VaryingsOf<raster::Float8>> vertex_lanes(std::uint32_t first) const {
        const Vec3x8 p = pos_view_lanes(first);
        return {pos_clip_lanes(p), {lit<raster::Float8>(towards_eye(normal_view_lanes(first), p), p, albedo_lanes<A>(first), lighting, Specular::Phong)}};
    }
    template <class F>
    Vec3<F> shade(const VaryingsOf<F>& in, const raster::FragmentOf<F>&) const { return in.color; }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f) const { return shade<float>(in, {f.depth, f.front_facing}); }
};

}  // namespace shaders
