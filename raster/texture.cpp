// Texture2D: mip chain construction (area-weighted box filter in linear space) and the three sampling filters.
// Coordinates are wrapped on integer texel indices, after reducing u and v to one period so that a large
// repeat count keeps its fractional precision.
#include "raster/texture.h"

#include "raster/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace raster {

float srgb_to_linear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float c) {
    if (!(c > 0.0f)) return 0.0f;
    if (c >= 1.0f) return 1.0f;
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

namespace {

using DecodeTable = std::array<float, 256>;

const DecodeTable& linear_table() {
    static const DecodeTable table = [] {
        DecodeTable t{};
        for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = static_cast<float>(i) / 255.0f;
        return t;
    }();
    return table;
}

const DecodeTable& srgb_table() {
    static const DecodeTable table = [] {
        DecodeTable t{};
        for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = srgb_to_linear(static_cast<float>(i) / 255.0f);
        return t;
    }();
    return table;
}

std::uint8_t encode_channel(float linear, TexelEncoding encoding) {
    return to_byte(encoding == TexelEncoding::Srgb ? linear_to_srgb(linear) : linear);
}

int wrap_index(int i, int size, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat: {
            const int m = i % size;
            return m < 0 ? m + size : m;
        }
        case TextureWrap::MirroredRepeat: {
            const int period = 2 * size;
            int m = i % period;
            if (m < 0) m += period;
            return m < size ? m : period - 1 - m;
        }
        case TextureWrap::ClampToEdge: break;
    }
    return std::clamp(i, 0, size - 1);
}

// Brings a coordinate into one period of its wrap mode (clamp: just outside [0, 1] is enough to reach the edge), so
// that the texel coordinate stays small and its conversion to int is defined. NaN and infinities read as 0.
float reduce_coordinate(float c, TextureWrap wrap) {
    if (!std::isfinite(c)) return 0.0f;
    switch (wrap) {
        case TextureWrap::Repeat: return c - std::floor(c);
        case TextureWrap::MirroredRepeat: return c - 2.0f * std::floor(0.5f * c);
        case TextureWrap::ClampToEdge: break;
    }
    return std::clamp(c, -1.0f, 2.0f);
}

// Weights of the source texels that a destination texel covers when `src` texels shrink to `dst` (area overlap).
struct Tap {
    int index;
    float weight;
};
std::vector<std::vector<Tap>> box_taps(int src, int dst) {
    std::vector<std::vector<Tap>> taps(static_cast<std::size_t>(dst));
    const double ratio = static_cast<double>(src) / dst;
    for (int d = 0; d < dst; ++d) {
        const double begin = d * ratio, end = (d + 1) * ratio;
        for (int i = static_cast<int>(std::floor(begin)); i < src && i < end; ++i) {
            const double overlap = std::min<double>(i + 1, end) - std::max<double>(i, begin);
            if (overlap > 0.0) taps[static_cast<std::size_t>(d)].push_back({i, static_cast<float>(overlap / ratio)});
        }
    }
    return taps;
}

}  // namespace

Texture2D::Texture2D(const Image<Rgba8>& image, TexelEncoding encoding, bool build_mips)
    : decode_table_(encoding == TexelEncoding::Srgb ? srgb_table().data() : linear_table().data()), encoding_(encoding) {
    if (image.width() == 0 || image.height() == 0) return;

    int w = image.width(), h = image.height();
    std::size_t total = 0;
    for (int lw = w, lh = h;; lw = std::max(1, lw / 2), lh = std::max(1, lh / 2)) {
        levels_.push_back({lw, lh, total});
        total += static_cast<std::size_t>(lw) * static_cast<std::size_t>(lh);
        if (!build_mips || (lw == 1 && lh == 1)) break;
    }
    texels_.resize(total);
    std::copy(image.data(), image.data() + image.size(), texels_.begin());
    if (levels_.size() == 1) return;

    // Level 1 is filtered straight from the bytes; each later level from the previous one kept in float, so
    // rounding to bytes does not accumulate. Nothing of level 0's size is allocated (page faults dominate
    // otherwise: a 2048^2 float copy is 64 MiB).
    std::vector<glm::vec4> source, filtered;
    for (std::size_t l = 1; l < levels_.size(); ++l) {
        const Level& from = levels_[l - 1];
        const Level& to = levels_[l];
        const auto taps_x = box_taps(from.width, to.width);
        const auto taps_y = box_taps(from.height, to.height);
        filtered.resize(static_cast<std::size_t>(to.width) * static_cast<std::size_t>(to.height));
        const auto shrink = [&](auto&& fetch) {
            for (int y = 0; y < to.height; ++y)
                for (int x = 0; x < to.width; ++x) {
                    glm::vec4 sum(0.0f);
                    for (const Tap& ty : taps_y[static_cast<std::size_t>(y)])
                        for (const Tap& tx : taps_x[static_cast<std::size_t>(x)])
                            sum += (ty.weight * tx.weight) * fetch(static_cast<std::size_t>(ty.index) * from.width + static_cast<std::size_t>(tx.index));
                    filtered[static_cast<std::size_t>(y) * to.width + x] = sum;
                }
        };
        if (l == 1) shrink([&](std::size_t i) { return decode(texels_[i]); });
        else shrink([&](std::size_t i) { return source[i]; });
        for (std::size_t i = 0; i < filtered.size(); ++i) {
            const glm::vec4& c = filtered[i];
            texels_[to.offset + i] = {encode_channel(c.r, encoding), encode_channel(c.g, encoding),
                                      encode_channel(c.b, encoding), to_byte(c.a)};
        }
        source.swap(filtered);
    }
}

glm::vec4 Texture2D::decode(Rgba8 t) const {
    return {decode_table_[t.r], decode_table_[t.g], decode_table_[t.b], linear_table()[t.a]};
}

Rgba8 Texture2D::texel_bytes(int level, int x, int y) const {
    if (level < 0 || level >= level_count())
        throw ContractError("texture level " + std::to_string(level) + " outside 0.." + std::to_string(level_count() - 1));
    const Level& l = levels_[static_cast<std::size_t>(level)];
    if (x < 0 || y < 0 || x >= l.width || y >= l.height)
        throw ContractError("texel (" + std::to_string(x) + ", " + std::to_string(y) + ") outside level " +
                            std::to_string(level) + " of " + std::to_string(l.width) + " x " + std::to_string(l.height));
    return texels_[l.offset + static_cast<std::size_t>(y) * l.width + x];
}

glm::vec4 Texture2D::texel(int level, int x, int y) const { return decode(texel_bytes(level, x, y)); }

// GL texel indices count rows from the bottom (v = 0); storage counts them from the top, hence height - 1 - j.
glm::vec4 Texture2D::nearest(const Level& level, glm::vec2 uv, const Sampler& sampler) const {
    const float u = reduce_coordinate(uv.x, sampler.wrap_s), v = reduce_coordinate(uv.y, sampler.wrap_t);
    const int i = wrap_index(static_cast<int>(std::floor(u * level.width)), level.width, sampler.wrap_s);
    const int j = wrap_index(static_cast<int>(std::floor(v * level.height)), level.height, sampler.wrap_t);
    return decode(texels_[level.offset + static_cast<std::size_t>(level.height - 1 - j) * level.width + i]);
}

glm::vec4 Texture2D::bilinear(const Level& level, glm::vec2 uv, const Sampler& sampler) const {
    const float x = reduce_coordinate(uv.x, sampler.wrap_s) * level.width - 0.5f;
    const float y = reduce_coordinate(uv.y, sampler.wrap_t) * level.height - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    const int i0 = wrap_index(static_cast<int>(fx), level.width, sampler.wrap_s);
    const int i1 = wrap_index(static_cast<int>(fx) + 1, level.width, sampler.wrap_s);
    const int j0 = wrap_index(static_cast<int>(fy), level.height, sampler.wrap_t);
    const int j1 = wrap_index(static_cast<int>(fy) + 1, level.height, sampler.wrap_t);
    const Rgba8* row0 = texels_.data() + level.offset + static_cast<std::size_t>(level.height - 1 - j0) * level.width;
    const Rgba8* row1 = texels_.data() + level.offset + static_cast<std::size_t>(level.height - 1 - j1) * level.width;
    const glm::vec4 bottom = (1.0f - ax) * decode(row0[i0]) + ax * decode(row0[i1]);
    const glm::vec4 top = (1.0f - ax) * decode(row1[i0]) + ax * decode(row1[i1]);
    return (1.0f - ay) * bottom + ay * top;
}

glm::vec4 Texture2D::sample(glm::vec2 uv, const Sampler& sampler) const {
    if (empty()) return glm::vec4(1.0f);
    if (sampler.filter == TextureFilter::Nearest) return nearest(levels_.front(), uv, sampler);
    return bilinear(levels_.front(), uv, sampler);
}

glm::vec4 Texture2D::sample_lod(glm::vec2 uv, float lod, const Sampler& sampler) const {
    if (empty()) return glm::vec4(1.0f);
    if (sampler.filter != TextureFilter::Trilinear) return sample(uv, sampler);
    return trilinear(uv, lod, sampler);
}

glm::vec4 Texture2D::trilinear(glm::vec2 uv, float lod, const Sampler& sampler) const {
    if (!(lod > 0.0f) || levels_.size() == 1) return bilinear(levels_.front(), uv, sampler);  // magnification
    const float max_level = static_cast<float>(levels_.size() - 1);
    if (lod >= max_level) return bilinear(levels_.back(), uv, sampler);
    const float base = std::floor(lod);
    const float t = lod - base;
    const std::size_t l = static_cast<std::size_t>(base);
    const glm::vec4 fine = bilinear(levels_[l], uv, sampler);
    if (t == 0.0f) return fine;
    return (1.0f - t) * fine + t * bilinear(levels_[l + 1], uv, sampler);
}

float Texture2D::lod_from_derivatives(glm::vec2 duv_dx, glm::vec2 duv_dy) const {
    if (empty()) return 0.0f;
    const glm::vec2 size(static_cast<float>(levels_.front().width), static_cast<float>(levels_.front().height));
    const glm::vec2 dx = duv_dx * size, dy = duv_dy * size;
    const float rho2 = std::max(dx.x * dx.x + dx.y * dx.y, dy.x * dy.x + dy.y * dy.y);
    // 0.5 * log2(rho^2) = log2(rho); a zero or NaN footprint means magnification.
    if (!(rho2 > 0.0f)) return 0.0f;
    return 0.5f * std::log2(rho2);
}

glm::vec4 Texture2D::sample_grad(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy, const Sampler& sampler) const {
    if (sampler.filter != TextureFilter::Trilinear) return sample(uv, sampler);
    return sample_lod(uv, lod_from_derivatives(duv_dx, duv_dy), sampler);
}

}  // namespace raster
