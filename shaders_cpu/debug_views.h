// Views that show the pipeline rather than the material: normals, depth and overdraw.
#pragma once

#include "shaders_cpu/shader_base.h"

namespace shaders {

// View-space normal mapped from [-1, 1] to [0, 1] per channel: 3 floats per pixel.
struct NormalsShader : MeshShaderBase {
    struct Varyings { glm::vec3 normal_view; };
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {normal_view(i)}}; }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput&) const {
        return safe_normalize(in.normal_view) * 0.5f + 0.5f;
    }
};

// Depth: no varyings, the window depth comes with the fragment. gray = (distance - lo) / (hi - lo), where distance is a
// ratio of linear functions of NDC z set by the caller: view distance for the linear view (perspective or
// orthographic), or NDC z itself for the handout's mapping gray = (z + 1) / 2 (lo = -1, hi = 1).
struct DepthShader : MeshShaderBase {
    struct Varyings {};
    struct DistanceFromNdc { float a = 0.0f, b = 1.0f, c = 1.0f, d = 0.0f; };  // distance = (a + b z) / (c + d z)
    DistanceFromNdc distance;
    float lo = -1.0f, hi = 1.0f;

    static DistanceFromNdc perspective_distance(float n, float f) { return {2.0f * f * n, 0.0f, f + n, -(f - n)}; }
    static DistanceFromNdc orthographic_distance(float n, float f) { return {(f + n) / 2.0f, (f - n) / 2.0f, 1.0f, 0.0f}; }
    static DistanceFromNdc ndc_z() { return {}; }

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {}}; }
    glm::vec3 fragment(const Varyings&, const raster::FragmentInput& f) const {
        const float z = 2.0f * f.depth - 1.0f;
        const float value = (distance.a + distance.b * z) / (distance.c + distance.d * z);
        return glm::vec3(std::clamp((value - lo) / (hi - lo), 0.0f, 1.0f));
    }
};

// Overdraw: each rasterized fragment adds one to the red channel (run with depth test and culling off).
struct OverdrawShader : MeshShaderBase {
    struct Varyings {};
    static constexpr raster::ColorWrite kColorWrite = raster::ColorWrite::CountInRed;
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {}}; }
    glm::vec3 fragment(const Varyings&, const raster::FragmentInput&) const { return glm::vec3(0.0f); }
};

}  // namespace shaders
