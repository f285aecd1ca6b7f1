// fuzz_pipeline's two shaders: a fragment counter, and colours and uvs as varyings. Their pipelines are compiled in
// the files rendu_pipelines() writes for it (tests/fuzz/CMakeLists.txt).
#pragma once

#include "raster/shader_contract.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>

namespace fuzzing {

struct CountShader {
    struct Varyings {};
    std::span<const glm::vec4> clip;
    static constexpr raster::ColorWrite kColorWrite = raster::ColorWrite::CountInRed;
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {clip[i], {}}; }
    glm::vec3 fragment(const Varyings&, const raster::FragmentInput&) const { return glm::vec3(0.0f); }
};

struct ColorShader {
    struct Varyings {
        glm::vec3 color;
        glm::vec2 uv;
    };
    std::span<const glm::vec4> clip;
    std::span<const glm::vec3> colors;
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {clip[i], {colors[i], glm::vec2(colors[i])}}; }
    glm::vec3 fragment(const Varyings& v, const raster::FragmentInput&) const { return v.color * (0.5f + 0.5f * v.uv.x); }
};

}  // namespace fuzzing
