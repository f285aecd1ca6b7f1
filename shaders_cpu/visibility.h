// The visibility pass behind the exact buffers (--aov): each fragment writes the number of its triangle among the
// frame's, as three bytes. Nothing is interpolated and nothing is blended, so a pixel (or, under multisampling, a
// sample) holds exactly one triangle's number, and app/render/aov.cpp rebuilds every attribute from it.
#pragma once

#include "raster/color.h"
#include "shaders_cpu/shader_base.h"

#include <cstdint>

namespace shaders {

struct VisibilityShader : MeshShaderBase {
    // The colour bytes of 0 are what the pass clears to: no triangle. Triangle k of the frame writes k + 1.
    static constexpr std::uint32_t kNone = 0;
    static constexpr std::uint32_t kMaxTriangles = (1u << 24) - 1;  // numbers 1 .. 2^24 - 1 fill the 24 bits of red, green and blue

    template <class F> struct VaryingsOf {};
    using Varyings = VaryingsOf<float>;
    struct Face { glm::vec3 color; };
    std::uint32_t first_number = 0;  // the frame's number of this draw's triangle 0

    // b / 255 is the float that to_byte rounds back to exactly b (raster/color.h), so the bytes survive the colour
    // stage unchanged.
    static glm::vec3 encode(std::uint32_t value) {
        return glm::vec3(static_cast<float>(value & 0xffu), static_cast<float>((value >> 8) & 0xffu), static_cast<float>(value >> 16)) / 255.0f;
    }
    static std::uint32_t decode(const raster::Rgba8& c) { return c.r | (std::uint32_t{c.g} << 8) | (std::uint32_t{c.b} << 16); }

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {}}; }
    Face face(std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t triangle) const { return {encode(first_number + triangle + 1)}; }
    template <class F>
    Vec3<F> shade(const VaryingsOf<F>&, const raster::FragmentOf<F>&, const Face& face) const { return Vec3<F>(face.color); }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f, const Face& face) const {
        return shade<float>(in, {f.depth, f.front_facing}, face);
    }
};

}  // namespace shaders
