// Texture2D: an RGBA8 image with its mip chain, sampled nearest / bilinear / trilinear with GL wrap modes.
// Texture space follows docs/conventions.md, "Texture space": (u, v) in [0, 1], u to the right, v = 0 at the BOTTOM
// row of the image (the image itself is stored top row first, like every raster::Image). No I/O, no allocation after
// construction.
#pragma once

#include "raster/color.h"
#include "raster/image.h"
#include "raster/lanes.h"
#include "raster/vec3.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace raster {

enum class TextureWrap { Repeat, MirroredRepeat, ClampToEdge };
// Nearest and Bilinear read level 0 only (GL_NEAREST, GL_LINEAR); Trilinear is GL_LINEAR_MIPMAP_LINEAR.
enum class TextureFilter { Nearest, Bilinear, Trilinear };
// How the colour bytes are encoded. Alpha is always linear. Srgb texels are decoded to linear when fetched.
enum class TexelEncoding { Linear, Srgb };

struct Sampler {
    TextureFilter filter = TextureFilter::Bilinear;
    TextureWrap wrap_s = TextureWrap::Repeat;  // along u
    TextureWrap wrap_t = TextureWrap::Repeat;  // along v
};

float srgb_to_linear(float c);
float linear_to_srgb(float c);

// Storage is the bytes as the file gave them (4 bytes a texel, one contiguous block for all levels) rather than
// linear floats: four times less memory and cache traffic, and a 256-entry table turns a byte into linear float
// for either encoding at the cost of one load per channel. Mip levels are averaged in linear space.
class Texture2D {
public:
    Texture2D() = default;
    // An empty image gives an empty texture, which samples as opaque white.
    explicit Texture2D(const Image<Rgba8>& image, TexelEncoding encoding = TexelEncoding::Linear, bool build_mips = true);

    bool empty() const { return levels_.empty(); }
    int width(int level = 0) const { return levels_[static_cast<std::size_t>(level)].width; }
    int height(int level = 0) const { return levels_[static_cast<std::size_t>(level)].height; }
    int level_count() const { return static_cast<int>(levels_.size()); }
    TexelEncoding encoding() const { return encoding_; }

    // One texel in storage coordinates (x right, y down from the top row), decoded to linear RGBA. Checked.
    glm::vec4 texel(int level, int x, int y) const;
    Rgba8 texel_bytes(int level, int x, int y) const;

    // Level 0 with the sampler's filter (Trilinear reads level 0 here: no derivatives, no minification).
    glm::vec4 sample(glm::vec2 uv, const Sampler& sampler) const;
    // Explicit level of detail (0 = full size, fractional blends two levels for Trilinear; ignored otherwise).
    glm::vec4 sample_lod(glm::vec2 uv, float lod, const Sampler& sampler) const;
    // Level of detail from the screen-space derivatives of (u, v), as a GPU computes it from a 2x2 quad.
    glm::vec4 sample_grad(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy, const Sampler& sampler) const;
    // log2 of the longest texel-space footprint axis (the OpenGL 4.6 §8.14.1 approximation).
    float lod_from_derivatives(glm::vec2 duv_dx, glm::vec2 duv_dy) const;
    // sample_grad with the filter fixed at compile time, so that a draw picks it once and no fragment branches on it;
    // nearest and bilinear ignore the derivatives. Same values as sample_grad with sampler.filter == F.
    template <TextureFilter F>
    glm::vec4 sample_as(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy, const Sampler& sampler) const {
        if (empty()) return glm::vec4(1.0f);
        if constexpr (F == TextureFilter::Nearest) return nearest(levels_.front(), uv, sampler);
        else if constexpr (F == TextureFilter::Bilinear) return bilinear(levels_.front(), uv, sampler);
        else return trilinear(uv, lod_from_derivatives(duv_dx, duv_dy), sampler);
    }
    // The same on 8 lanes of coordinates, for the 8-lane fragment stage: each lane gets the bits that sample_as gives
    // it alone (tests/pipeline/test_lanes.cpp). Colour only: no shader reads a texel's alpha. Out of line
    // (texture_lanes.cpp, built for baseline and for AVX2): inlined into every textured draw variant's tile function,
    // it took the build of app/render/render_textured.cpp past 30 minutes.
    template <TextureFilter F>
    WideVec3<Float8> sample_as(const WideVec2<Float8>& uv, const WideVec2<Float8>& duv_dx, const WideVec2<Float8>& duv_dy,
                               const Sampler& sampler) const;

private:
    struct Level {
        int width = 0, height = 0;
        std::size_t offset = 0;  // first texel of the level in texels_
    };

    glm::vec4 decode(Rgba8 t) const;
    glm::vec4 nearest(const Level& level, glm::vec2 uv, const Sampler& sampler) const;
    glm::vec4 bilinear(const Level& level, glm::vec2 uv, const Sampler& sampler) const;
    glm::vec4 trilinear(glm::vec2 uv, float lod, const Sampler& sampler) const;  // not empty

    // The lane forms of the above, operation for operation (texture_lanes.cpp).
    struct LevelLanes {
        Int8 width, height, offset;
    };
    LevelLanes level_lanes(Int8 index) const;
    WideVec3<Float8> fetch_lanes(Int8 texel_index) const;
    WideVec3<Float8> nearest_lanes(const LevelLanes& level, const WideVec2<Float8>& uv, const Sampler& sampler) const;
    WideVec3<Float8> bilinear_lanes(const LevelLanes& level, const WideVec2<Float8>& uv, const Sampler& sampler) const;
    WideVec3<Float8> trilinear_lanes(const WideVec2<Float8>& uv, Float8 lod, const Sampler& sampler) const;
    Float8 lod_lanes(const WideVec2<Float8>& duv_dx, const WideVec2<Float8>& duv_dy) const;
    template <TextureFilter F>
    WideVec3<Float8> lanes_of(const WideVec2<Float8>& uv, const WideVec2<Float8>& duv_dx, const WideVec2<Float8>& duv_dy,
                              const Sampler& sampler) const;
    template <TextureFilter F>
    WideVec3<Float8> lanes_avx2(const WideVec2<Float8>& uv, const WideVec2<Float8>& duv_dx, const WideVec2<Float8>& duv_dy,
                                const Sampler& sampler) const;

    std::vector<Rgba8> texels_;
    std::vector<Level> levels_;
    const float* decode_table_ = nullptr;  // 256 entries: byte -> linear colour channel
    TexelEncoding encoding_ = TexelEncoding::Linear;
};

}  // namespace raster
