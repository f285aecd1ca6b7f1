// Phong per fragment (the handout's §7.2 extension) and Blinn-Phong, as `specular` says: view-space normal and position
// interpolated (6 floats per pixel, 9 with vertex colours), the normal renormalised, the lighting evaluated per pixel.
#pragma once

#include "shaders_cpu/shader_base.h"

namespace shaders {

template <Albedo A>
struct PhongShader : MeshShaderBase {
    template <class F> struct Plain { Vec3<F> normal_view, pos_view; };
    template <class F> struct Colored { Vec3<F> normal_view, pos_view, color; };
    template <class F> using VaryingsOf = std::conditional_t<A == Albedo::VertexColor, Colored<F>, Plain<F>>;
    using Varyings = VaryingsOf<float>;
    LightingUniforms lighting;
    Specular specular = Specular::Phong;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        const glm::vec3 p = pos_view(i);
        if constexpr (A == Albedo::VertexColor) return {pos_clip(p), {normal_view(i), p, albedo<A>(i)}};
        else return {pos_clip(p), {normal_view(i), p}};
    }
    raster::LaneVertexOut<VaryingsOf<raster::Float8>> vertex_lanes(std::uint32_t first) const {
        const Vec3x8 p = pos_view_lanes(first);
        if constexpr (A == Albedo::VertexColor) return {pos_clip_lanes(p), {normal_view_lanes(first), p, albedo_lanes<A>(first)}};
        else return {pos_clip_lanes(p), {normal_view_lanes(first), p}};
    }
    template <class F>
    Vec3<F> shade(const VaryingsOf<F>& in, const raster::FragmentOf<F>& f) const {
        const Vec3<F> n = facing(safe_normalize(in.normal_view), f.front_facing);
        Vec3<F> color(base_color);
        if constexpr (A == Albedo::VertexColor) color = in.color;
        return lit<F>(n, in.pos_view, color, lighting, specular);
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f) const { return shade<float>(in, {f.depth, f.front_facing}); }
};

}  // namespace shaders
