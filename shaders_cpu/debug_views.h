// Views that show the pipeline rather than the material: normals, depth and overdraw.
#pragma once

#include "shaders_cpu/shader_base.h"

namespace shaders {

// View-space normal mapped from [-1, 1] to [0, 1] per channel: 3 floats per pixel.
struct NormalsShader : MeshShaderBase {
    template <class F> struct VaryingsOf { Vec3<F> normal_view; };
    using Varyings = VaryingsOf<float>;
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {normal_view(i)}}; }
    template <class F>
    Vec3<F> shade(const VaryingsOf<F>& in, const raster::FragmentOf<F>&) const { return safe_normalize(in.normal_view) * 0.5f + 0.5f; }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f) const { return shade<float>(in, {f.depth, f.front_facing}); }
};

// Depth: no varyings, the window depth comes with the fragment. gray = (distance - lo) / (hi - lo), where distance is a
// ratio of linear functions of NDC z set by the caller: view distance for the linear view (perspective or
// orthographic), or NDC z itself for the handout's mapping gray = (z + 1) / 2 (lo = -1, hi = 1).
struct DepthShader : MeshShaderBase {
    template <class F> struct VaryingsOf {};
    using Varyings = VaryingsOf<float>;
    struct DistanceFromNdc { float a = 0.0f, b = 1.0f, c = 1.0f, d = 0.0f; };  // distance = (a + b z) / (c + d z)
    DistanceFromNdc distance;
    float lo = -1.0f, hi = 1.0f;

    static DistanceFromNdc perspective_distance(float n, float f) { return {2.0f * f * n, 0.0f, f + n, -(f - n)}; }
    static DistanceFromNdc orthographic_distance(float n, float f) { return {(f + n) / 2.0f, (f - n) / 2.0f, 1.0f, 0.0f}; }
    static DistanceFromNdc ndc_z() { return {}; }

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {}}; }
    template <class F>
    Vec3<F> shade(const VaryingsOf<F>&, const raster::FragmentOf<F>& f) const {
        const F z = 2.0f * f.depth - 1.0f;
        const F value = (distance.a + distance.b * z) / (distance.c + distance.d * z);
        return Vec3<F>(raster::clamp01((value - lo) / (hi - lo)));
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f) const { return shade<float>(in, {f.depth, f.front_facing}); }
};

// Overdraw: each rasterized fragment adds one to the red channel (run with depth test and culling off).
struct OverdrawShader : MeshShaderBase {
    struct Varyings {};
    static constexpr raster::ColorWrite kColorWrite = raster::ColorWrite::CountInRed;
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {}}; }
    glm::vec3 fragment(const Varyings&, const raster::FragmentInput&) const { return glm::vec3(0.0f); }
};

}  // namespace shaders
