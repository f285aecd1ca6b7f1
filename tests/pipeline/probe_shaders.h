// The pipeline tests' own shaders: small, exact, in clip or view space. Their pipelines are compiled once, in the
// files rendu_pipelines() writes for test_pipeline (tests/pipeline/CMakeLists.txt), like the shaders of shaders_cpu/.
#pragma once

#include "raster/shader_contract.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace probes {

// Vertices given directly in clip space: what a test needs to place a triangle exactly. Red = fragments per pixel.
struct ClipSpaceShader {
    struct Varyings {};
    std::vector<glm::vec4> clip;
    static constexpr raster::ColorWrite kColorWrite = raster::ColorWrite::CountInRed;
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {clip[i], {}}; }
    glm::vec3 fragment(const Varyings&, const raster::FragmentInput&) const { return glm::vec3(0.0f); }
};

// One colour, vertices in clip space.
struct SolidShader {
    struct Varyings {};
    std::vector<glm::vec4> clip;
    glm::vec3 color{1.0f};
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {clip[i], {}}; }
    glm::vec3 fragment(const Varyings&, const raster::FragmentInput&) const { return color; }
};

// White on the front face, grey on the back: which face the pipeline says it drew.
struct FacingShader {
    struct Varyings {};
    std::vector<glm::vec4> clip;
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {clip[i], {}}; }
    glm::vec3 fragment(const Varyings&, const raster::FragmentInput& f) const { return glm::vec3(f.front_facing ? 1.0f : 0.5f); }
};

// A colour per pixel that shows where it was shaded: red = the fragment's x, green = its y, in 1/256 of the frame.
struct PositionShader {
    struct Varyings {
        float x, y;
    };
    std::vector<glm::vec4> clip;
    float width = 1.0f, height = 1.0f;
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        const glm::vec4 p = clip[i];
        return {p, {(p.x / p.w + 1.0f) * 0.5f, (1.0f - p.y / p.w) * 0.5f}};
    }
    glm::vec3 fragment(const Varyings& v, const raster::FragmentInput&) const { return {v.x, v.y, 0.0f}; }
};

// A triangle given in view space, through a 90-degree perspective on a 64 x 64 target; grey = view depth / 64.
struct ViewSpaceShader {
    struct Varyings { float depth_view; };
    std::vector<glm::vec3> view;
    glm::mat4 projection = glm::perspective(glm::half_pi<float>(), 1.0f, 0.5f, 50.0f);
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {projection * glm::vec4(view[i], 1.0f), {-view[i].z}}; }
    glm::vec3 fragment(const Varyings& v, const raster::FragmentInput&) const { return glm::vec3(v.depth_view / 64.0f); }
};

// A plane y = -1 from z = -1 to z = -21, u = 0..1 across x, v = 0..1 along depth; the fragment returns v.
struct PlaneShader {
    struct Varyings { float u, v; };
    std::vector<glm::vec3> pos = {{-2, -1, -1}, {2, -1, -1}, {2, -1, -21}, {-2, -1, -21}};
    std::vector<glm::vec2> uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    glm::mat4 projection = glm::perspective(1.0f, 1.0f, 0.5f, 50.0f);
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {projection * glm::vec4(pos[i], 1.0f), {uv[i].x, uv[i].y}}; }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput&) const { return {in.u, in.v, 0.0f}; }
};

}  // namespace probes
