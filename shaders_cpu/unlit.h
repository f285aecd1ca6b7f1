// Unlit: the albedo as it is. With a uniform colour it interpolates nothing; with vertex colours, 3 floats.
#pragma once

#include "shaders_cpu/shader_base.h"

namespace shaders {

template <Albedo A>
struct UnlitShader : MeshShaderBase {
    template <class F> struct Empty {};
    template <class F> struct Colored { Vec3<F> color; };
    template <class F> using VaryingsOf = std::conditional_t<A == Albedo::VertexColor, Colored<F>, Empty<F>>;
    using Varyings = VaryingsOf<float>;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        if constexpr (A == Albedo::VertexColor) return {pos_clip(pos_view(i)), {albedo<A>(i)}};
        else return {pos_clip(pos_view(i)), {}};
    }
    template <class F>
    Vec3<F> shade(const VaryingsOf<F>& in, const raster::FragmentOf<F>&) const {
        if constexpr (A == Albedo::VertexColor) return in.color;
        else return Vec3<F>(base_color);
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f) const { return shade<float>(in, {f.depth, f.front_facing}); }
};

}  // namespace shaders
