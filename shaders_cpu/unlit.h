// Unlit: the albedo as it is. With a uniform colour it interpolates nothing; with vertex colours, 3 floats.
#pragma once

#include "shaders_cpu/shader_base.h"

namespace shaders {

template <Albedo A>
struct UnlitShader : MeshShaderBase {
    struct Empty {};
    struct Colored { glm::vec3 color; };
    using Varyings = std::conditional_t<A == Albedo::VertexColor, Colored, Empty>;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        if constexpr (A == Albedo::VertexColor) return {pos_clip(pos_view(i)), {albedo<A>(i)}};
        else return {pos_clip(pos_view(i)), {}};
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput&) const {
        if constexpr (A == Albedo::VertexColor) return in.color;
        else return base_color;
    }
};

}  // namespace shaders
