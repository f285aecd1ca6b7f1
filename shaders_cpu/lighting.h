// The handout's Phong model (docs/conventions.md), as pure functions shared by the per-vertex and per-fragment shaders:
//   c = (Ka + Kd <n, uL>) c + Ks <s, t>^es white,   <a, b> = clamp(dot(a, b), 0, 1)
// uL: unit vector to the light, s: its mirror about n, t: unit vector to the camera. Blinn-Phong replaces <s, t> by
// <n, h>, h = normalize(uL + t). The light colour scales the diffuse and specular terms.
// Each function is written once over a lane type F (raster/vec3.h): float for one point, Float8 or Float16 for lanes.
#pragma once

#include "raster/lanes.h"
#include "raster/vec3.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace shaders {

using raster::Float8;
using raster::Vec3;

struct PhongMaterial {
    float ka = 0.2f, kd = 0.8f, ks = 0.6f, shininess = 128.0f;
};

// 1 or 0 per term, so that showing a term alone (the handout's figure 5) costs a multiply, not a branch.
struct TermMask {
    float ambient = 1.0f, diffuse = 1.0f, specular = 1.0f;
};

struct PointLight {
    glm::vec3 position_view{0.0f};  // view space; the eye is at the origin
    glm::vec3 color{1.0f};
};

struct LightingUniforms {
    PhongMaterial material;
    TermMask terms;
    PointLight light;
};

template <class F = float>
F clamped_dot(const Vec3<F>& a, const Vec3<F>& b) {
    return raster::clamp01(raster::dot(a, b));
}

// pow(s, es) for s in [0, 1], es >= 0, as exp2(es log2 s) with both in polynomials, as llvmpipe and SwiftShader
// compute pow: plain float arithmetic, the same operations on one float and on 8 lanes, so the scalar and lane paths
// draw the same bytes (libm's exp2f and log2f, called lane by lane, were most of a highlight's cost). Within 1e-5
// relative of pow for es <= 1000 (a thousandth of an 8-bit level; tests/pipeline/test_shaders.cpp), and 0 below 2^-126.
namespace power {

inline std::int32_t bits_of(float v) { return std::bit_cast<std::int32_t>(v); }
template <raster::FloatVector F>
raster::IntOf<F> bits_of(F v) { return std::bit_cast<raster::IntOf<F>>(v); }
inline float float_of(std::int32_t bits) { return std::bit_cast<float>(bits); }
template <raster::IntVector I>
raster::FloatOf<I> float_of(I bits) { return std::bit_cast<raster::FloatOf<I>>(bits); }
inline float to_float(std::int32_t v) { return static_cast<float>(v); }
template <raster::IntVector I>
raster::FloatOf<I> to_float(I v) { return raster::to_float(v); }
inline std::int32_t to_int(float v) { return static_cast<std::int32_t>(v); }
template <raster::FloatVector F>
raster::IntOf<F> to_int(F v) { return raster::to_int(v); }

// log2 x for a normal x > 0: x = m 2^e with m in [sqrt(1/2), sqrt(2)), then log2 m = (2 / ln 2) atanh t with
// t = (m - 1) / (m + 1), |t| < 0.172, by its series to t^7 (the first term left out is below 5e-8).
template <class F>
F log2_normal(F x) {
    const auto bits = bits_of(x);
    const auto e = (bits - 0x3f3504f3) >> 23;  // 0x3f3504f3: sqrt(1/2)
    const F m = float_of(bits - (e << 23));
    const F t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
    F p = 0.41219858311113240f * t2 + 0.57707801635558536f;
    p = p * t2 + 0.96179669392597560f;
    p = p * t2 + 2.88539008177792681f;
    return to_float(e) + t * p;
}

// exp2 y for y in [-126, 0]: y = n + f with n the nearest integer, 2^f by its Taylor series to f^6 on [-1/2, 1/2]
// (within 2.5e-7), times 2^n made from its exponent bits. n is y rounded to an integer (ties to even) by adding and
// taking away 1.5 2^23, where floats are 1 apart: two adds, where floor(y + 0.5) took a conversion each way, a
// compare and three blends in lanes.
template <class F>
F exp2_nonpositive(F y) {
    constexpr float kRound = 0x1.8p23f;
    const F n = (y + kRound) - kRound;
    const F f = y - n;
    F p = 1.5403530393381609e-4f * f + 1.3333558146428443e-3f;
    p = p * f + 9.6181291076284772e-3f;
    p = p * f + 5.5504108664821580e-2f;
    p = p * f + 0.24022650695910071f;
    p = p * f + 0.69314718055994531f;
    p = p * f + 1.0f;
    return p * float_of((to_int(n) + 127) << 23);
}

}  // namespace power

// log2 s <= (s - 1) / ln 2: below that bound the power surely underflows (most of a shiny surface, whose highlight is
// small), and nothing need be computed.
inline bool power_underflows(float s, float es) { return es * (s - 1.0f) < -126.0f * 0.69314718f; }

inline float specular_power(float s, float es) {
    if (!(s > 0.0f)) return es > 0.0f ? 0.0f : 1.0f;  // pow(0, es), pow(0, 0) = 1
    if (power_underflows(s, es)) return 0.0f;
    const bool subnormal = s < 0x1p-126f;  // scaled up into the normals for log2
    const float y = es * (power::log2_normal(subnormal ? s * 0x1p23f : s) - (subnormal ? 23.0f : 0.0f));
    return y < -126.0f ? 0.0f : power::exp2_nonpositive(y);
}

// Lane by lane the same operations; a batch whose every lane underflows computes nothing.
template <raster::FloatVector F>
F specular_power(F s, float es) {
    using raster::select;
    using I = raster::IntOf<F>;
    const I underflows = es * (s - 1.0f) < -126.0f * 0.69314718f;
    if (raster::sign_bits(underflows) == (1u << raster::kWidthOf<F>) - 1u) return F{};
    const I positive = s > 0.0f, subnormal = s < 0x1p-126f;
    const F x = select(positive, select(subnormal, s * 0x1p23f, s), F{} + 1.0f);  // 1: a value log2 takes
    const F y = es * (power::log2_normal(x) - select(subnormal, F{} + 23.0f, F{}));
    const I tiny = y < -126.0f;
    const F p = select(tiny | underflows, F{}, power::exp2_nonpositive(select(tiny, F{}, y)));
    return select(positive, p, F{} + (es > 0.0f ? 0.0f : 1.0f));
}

enum class Specular { Phong, Blinn };

// The three weighted terms at a point: Ka, Kd <n, uL> and Ks <s, t>^es (Blinn: Ks <n, h>^es), each times its mask.
template <class F = float>
struct WeightedTerms {
    F ambient, diffuse, specular;
};

// n must be unit length (or zero); pos_view is the shaded point in view space. The model is uniform over a draw: the
// branch is taken once per 8 fragments, the same way all draw long, where a shader type per model built every Phong
// pipeline twice (docs/build.md).
template <class F = float>
WeightedTerms<F> lighting_terms(const Vec3<F>& n, const Vec3<F>& pos_view, const LightingUniforms& u, Specular model) {
    const Vec3<F> to_light = raster::normalize(Vec3<F>(u.light.position_view) - pos_view);
    const Vec3<F> to_eye = raster::normalize(-pos_view);
    F specular_base;
    if (model == Specular::Blinn) {
        specular_base = clamped_dot<F>(n, raster::normalize(to_light + to_eye));
    } else {
        const Vec3<F> mirrored = 2.0f * raster::dot(n, to_light) * n - to_light;
        specular_base = clamped_dot<F>(mirrored, to_eye);
    }
    return {F{} + u.terms.ambient * u.material.ka, u.terms.diffuse * u.material.kd * clamped_dot<F>(n, to_light),
            u.terms.specular * u.material.ks * specular_power(specular_base, u.material.shininess)};
}

// c = Ka c + Kd <n, uL> light c + Ks <s, t>^es light.
template <class F = float>
Vec3<F> lit(const Vec3<F>& n, const Vec3<F>& pos_view, const Vec3<F>& albedo, const LightingUniforms& u, Specular model = Specular::Phong) {
    const WeightedTerms<F> t = lighting_terms<F>(n, pos_view, u, model);
    const Vec3<F> light(u.light.color);
    return t.ambient * albedo + t.diffuse * light * albedo + t.specular * light;
}

inline glm::vec3 phong(const glm::vec3& n, const glm::vec3& pos_view, const glm::vec3& albedo, const LightingUniforms& u) {
    return lit(n, pos_view, albedo, u, Specular::Phong);
}
inline glm::vec3 blinn_phong(const glm::vec3& n, const glm::vec3& pos_view, const glm::vec3& albedo, const LightingUniforms& u) {
    return lit(n, pos_view, albedo, u, Specular::Blinn);
}

// The same model split for a texture that is fetched later (textured Gouraud and flat shading): the colour is
// albedo_scale * albedo + specular.
struct SplitLighting {
    glm::vec3 albedo_scale;  // (Ka + Kd <n, uL> light) per channel
    glm::vec3 specular;      // Ks <s, t>^es light
};

inline SplitLighting phong_split(const glm::vec3& n, const glm::vec3& pos_view, const LightingUniforms& u) {
    const WeightedTerms t = lighting_terms(n, pos_view, u, Specular::Phong);
    return {t.ambient + t.diffuse * u.light.color, t.specular * u.light.color};
}

// A zero vector (a degenerate normal) stays zero instead of becoming NaN.
inline glm::vec3 safe_normalize(const glm::vec3& v) {
    const float len2 = glm::dot(v, v);
    return len2 > 0.0f ? v / std::sqrt(len2) : glm::vec3(0.0f);
}
template <raster::FloatVector F>
raster::WideVec3<F> safe_normalize(const raster::WideVec3<F>& v) {
    const F len2 = raster::dot(v, v);
    return raster::select(len2 > 0.0f, v / raster::sqrt(len2), raster::WideVec3<F>(0.0f));
}

}  // namespace shaders
