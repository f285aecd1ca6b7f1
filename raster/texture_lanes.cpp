// Texture2D's 8-lane sampling: each function is the scalar one of texture.cpp, operation for operation, on 8 lanes.
// Built twice, for baseline x86-64 and for AVX2 (the tile back end's two paths, raster/isa.h).
#include "raster/isa.h"
#include "raster/texture.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace raster {

namespace texture_lanes {

// reduce_coordinate (texture.cpp), lane by lane.
inline Float8 reduce_coordinate(Float8 c, TextureWrap wrap) {
    c = select(abs(c) < std::numeric_limits<float>::infinity(), c, Float8{});
    switch (wrap) {
        case TextureWrap::Repeat: return c - floor(c);
        case TextureWrap::MirroredRepeat: return c - 2.0f * floor(0.5f * c);
        case TextureWrap::ClampToEdge: break;
    }
    return select(c < -1.0f, Float8{} - 1.0f, select(2.0f < c, Float8{} + 2.0f, c));
}

// wrap_index (texture.cpp) for an index within one period either side of [0, size), which every index taken from a
// reduced coordinate is: a modulo becomes one add or subtract, which lanes have.
inline Int8 wrap_index(Int8 i, Int8 size, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat: return select(i < 0, i + size, select(i >= size, i - size, i));
        case TextureWrap::MirroredRepeat: {
            const Int8 period = size + size;
            const Int8 m = select(i < 0, i + period, select(i >= period, i - period, i));
            return select(m < size, m, period - 1 - m);
        }
        case TextureWrap::ClampToEdge: break;
    }
    return select(i < 0, Int8{}, select(i > size - 1, size - 1, i));
}

}  // namespace texture_lanes

__attribute__((always_inline)) inline Texture2D::LevelLanes Texture2D::level_lanes(Int8 index) const {
    LevelLanes l;
    for (int i = 0; i < kLanes; ++i) {
        const Level& level = levels_[static_cast<std::size_t>(index[i])];
        l.width[i] = level.width;
        l.height[i] = level.height;
        l.offset[i] = static_cast<std::int32_t>(level.offset);
    }
    return l;
}

// Eight texel loads, then the bytes to linear floats: i / 255 as the linear table holds it, or the sRGB table.
__attribute__((always_inline)) inline WideVec3<Float8> Texture2D::fetch_lanes(Int8 texel_index) const {
    Int8 words;
    for (int i = 0; i < kLanes; ++i) {
        std::int32_t word;  // a lane has no address to copy into (clang refuses &words[i])
        std::memcpy(&word, &texels_[static_cast<std::size_t>(texel_index[i])], 4);
        words[i] = word;
    }
    const Int8 r = words & 0xff, g = (words >> 8) & 0xff, b = (words >> 16) & 0xff;
    if (encoding_ == TexelEncoding::Linear) return {to_float8(r) / 255.0f, to_float8(g) / 255.0f, to_float8(b) / 255.0f};
    WideVec3<Float8> c;
    for (int i = 0; i < kLanes; ++i) {
        c.x[i] = decode_table_[r[i]];
        c.y[i] = decode_table_[g[i]];
        c.z[i] = decode_table_[b[i]];
    }
    return c;
}

__attribute__((always_inline)) inline WideVec3<Float8> Texture2D::nearest_lanes(const LevelLanes& level, const WideVec2<Float8>& uv, const Sampler& sampler) const {
    using namespace texture_lanes;
    const Float8 u = reduce_coordinate(uv.x, sampler.wrap_s), v = reduce_coordinate(uv.y, sampler.wrap_t);
    const Int8 i = wrap_index(to_int8(floor(u * to_float8(level.width))), level.width, sampler.wrap_s);
    const Int8 j = wrap_index(to_int8(floor(v * to_float8(level.height))), level.height, sampler.wrap_t);
    return fetch_lanes(level.offset + (level.height - 1 - j) * level.width + i);
}

__attribute__((always_inline)) inline WideVec3<Float8> Texture2D::bilinear_lanes(const LevelLanes& level, const WideVec2<Float8>& uv, const Sampler& sampler) const {
    using namespace texture_lanes;
    const Float8 x = reduce_coordinate(uv.x, sampler.wrap_s) * to_float8(level.width) - 0.5f;
    const Float8 y = reduce_coordinate(uv.y, sampler.wrap_t) * to_float8(level.height) - 0.5f;
    const Float8 fx = floor(x), fy = floor(y);
    const Float8 ax = x - fx, ay = y - fy;
    const Int8 i0 = wrap_index(to_int8(fx), level.width, sampler.wrap_s);
    const Int8 i1 = wrap_index(to_int8(fx) + 1, level.width, sampler.wrap_s);
    const Int8 j0 = wrap_index(to_int8(fy), level.height, sampler.wrap_t);
    const Int8 j1 = wrap_index(to_int8(fy) + 1, level.height, sampler.wrap_t);
    const Int8 row0 = level.offset + (level.height - 1 - j0) * level.width;
    const Int8 row1 = level.offset + (level.height - 1 - j1) * level.width;
    const WideVec3<Float8> bottom = (1.0f - ax) * fetch_lanes(row0 + i0) + ax * fetch_lanes(row0 + i1);
    const WideVec3<Float8> top = (1.0f - ax) * fetch_lanes(row1 + i0) + ax * fetch_lanes(row1 + i1);
    return (1.0f - ay) * bottom + ay * top;
}

// trilinear()'s three cases become a level per lane, and the blend a choice per lane.
__attribute__((always_inline)) inline WideVec3<Float8> Texture2D::trilinear_lanes(const WideVec2<Float8>& uv, Float8 lod, const Sampler& sampler) const {
    const std::int32_t last = static_cast<std::int32_t>(levels_.size()) - 1;
    const Int8 magnify = levels_.size() == 1 ? Int8{} - 1 : ~(lod > 0.0f);
    const Int8 beyond = ~magnify & (lod >= static_cast<float>(last));
    const Int8 between = ~magnify & ~beyond;
    const Float8 base = floor(select(between, lod, Float8{}));
    const Float8 t = lod - base;
    const Int8 level = select(magnify, Int8{}, select(beyond, Int8{} + last, to_int8(base)));
    const WideVec3<Float8> fine = bilinear_lanes(level_lanes(level), uv, sampler);
    const Int8 blend = between & (t != 0.0f);
    if (!sign_bits(blend)) return fine;
    const WideVec3<Float8> coarse = bilinear_lanes(level_lanes(select(level < last, level + 1, level)), uv, sampler);
    return select(blend, (1.0f - t) * fine + t * coarse, fine);
}

__attribute__((always_inline)) inline Float8 Texture2D::lod_lanes(const WideVec2<Float8>& duv_dx, const WideVec2<Float8>& duv_dy) const {
    const float w = static_cast<float>(levels_.front().width), h = static_cast<float>(levels_.front().height);
    const Float8 dxu = duv_dx.x * w, dxv = duv_dx.y * h, dyu = duv_dy.x * w, dyv = duv_dy.y * h;
    const Float8 a = dxu * dxu + dxv * dxv, b = dyu * dyu + dyv * dyv;
    const Float8 rho2 = select(a < b, b, a);  // std::max(a, b)
    Float8 lod{};
    for (unsigned m = sign_bits(rho2 > 0.0f); m; m &= m - 1) {
        const int i = __builtin_ctz(m);
        lod[i] = 0.5f * std::log2(rho2[i]);
    }
    return lod;
}

template <TextureFilter F>
__attribute__((always_inline)) inline WideVec3<Float8> Texture2D::lanes_of(const WideVec2<Float8>& uv, const WideVec2<Float8>& duv_dx,
                                                                          const WideVec2<Float8>& duv_dy, const Sampler& sampler) const {
    if (empty()) return WideVec3<Float8>(1.0f);
    // Texel indices are 32-bit lanes; a texture past 2^31 texels (8 GiB) samples lane by lane.
    if (texels_.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        WideVec3<Float8> c;
        for (int i = 0; i < kLanes; ++i) {
            const glm::vec4 t = sample_as<F>(glm::vec2(uv.x[i], uv.y[i]), glm::vec2(duv_dx.x[i], duv_dx.y[i]),
                                             glm::vec2(duv_dy.x[i], duv_dy.y[i]), sampler);
            c.x[i] = t.x;
            c.y[i] = t.y;
            c.z[i] = t.z;
        }
        return c;
    }
    // Nearest and bilinear read level 0 in every lane: its size is broadcast, not gathered.
    const Level& base = levels_.front();
    const LevelLanes level0{Int8{} + base.width, Int8{} + base.height, Int8{} + static_cast<std::int32_t>(base.offset)};
    if constexpr (F == TextureFilter::Nearest) return nearest_lanes(level0, uv, sampler);
    else if constexpr (F == TextureFilter::Bilinear) return bilinear_lanes(level0, uv, sampler);
    else return trilinear_lanes(uv, lod_lanes(duv_dx, duv_dy), sampler);
}

template <TextureFilter F>
RENDU_FLATTEN __attribute__((target("avx2,fma"))) WideVec3<Float8> Texture2D::lanes_avx2(const WideVec2<Float8>& uv, const WideVec2<Float8>& duv_dx,
                                                                         const WideVec2<Float8>& duv_dy, const Sampler& sampler) const {
    return lanes_of<F>(uv, duv_dx, duv_dy, sampler);
}

template <TextureFilter F>
RENDU_FLATTEN WideVec3<Float8> Texture2D::sample_as(const WideVec2<Float8>& uv, const WideVec2<Float8>& duv_dx, const WideVec2<Float8>& duv_dy,
                                      const Sampler& sampler) const {
    static const bool avx2 = active_isa() == Isa::Avx2;
    return avx2 ? lanes_avx2<F>(uv, duv_dx, duv_dy, sampler) : lanes_of<F>(uv, duv_dx, duv_dy, sampler);
}

template WideVec3<Float8> Texture2D::sample_as<TextureFilter::Nearest>(const WideVec2<Float8>&, const WideVec2<Float8>&,
                                                                       const WideVec2<Float8>&, const Sampler&) const;
template WideVec3<Float8> Texture2D::sample_as<TextureFilter::Bilinear>(const WideVec2<Float8>&, const WideVec2<Float8>&,
                                                                        const WideVec2<Float8>&, const Sampler&) const;
template WideVec3<Float8> Texture2D::sample_as<TextureFilter::Trilinear>(const WideVec2<Float8>&, const WideVec2<Float8>&,
                                                                         const WideVec2<Float8>&, const Sampler&) const;

}  // namespace raster
