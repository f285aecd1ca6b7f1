// Gouraud: the handout's vertex shader. Phong is evaluated per vertex and the colour interpolated: 3 floats per pixel.
#pragma once

#include "shaders_cpu/shader_base.h"

namespace shaders {

template <Albedo A>
struct GouraudShader : MeshShaderBase {
    struct Varyings { glm::vec3 color; };
    LightingUniforms lighting;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        const glm::vec3 p = pos_view(i);
        return {pos_clip(p), {phong(towards_eye(normal_view(i), p), p, albedo<A>(i), lighting)}};
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput&) const { return in.color; }
};

}  // namespace shaders
