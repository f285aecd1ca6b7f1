// The handout's Phong model (docs/conventions.md), as pure functions shared by the per-vertex and per-fragment shaders:
//   c = (Ka + Kd <n, uL>) c + Ks <s, t>^es white,   <a, b> = clamp(dot(a, b), 0, 1)
// uL: unit vector to the light, s: its mirror about n, t: unit vector to the camera. Blinn-Phong replaces <s, t> by
// <n, h>, h = normalize(uL + t). The light colour scales the diffuse and specular terms.
// Each function is written once over a lane type F (raster/vec3.h): float for one point, Float8 for eight.
#pragma once

#include "raster/lanes.h"
#include "raster/vec3.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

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

// pow(s, es) for s in [0, 1], es >= 0, as exp2(es log2 s) (within 1e-5 relative for es <= 1000: a thousandth of an
// 8-bit level), and 0 below 2^-126.
// std::powf takes libm's underflow path there (errno included): that was a fifth of a Phong fragment's cost, for a
// term worth nothing.
inline float specular_power(float s, float es) {
    if (!(s > 0.0f)) return es > 0.0f ? 0.0f : 1.0f;  // pow(0, es), pow(0, 0) = 1
    // log2 s <= (s - 1) / ln 2: below that bound the power surely underflows, and log2 need not be called (most of a
    // shiny surface, whose highlight is small).
    if (es * (s - 1.0f) < -126.0f * 0.69314718f) return 0.0f;
    const float exponent = es * std::log2(s);
    return exponent < -126.0f ? 0.0f : std::exp2(exponent);
}

// Lane by lane the same: the lanes that the cheap bound leaves (a highlight, or s <= 0) call the scalar function, so
// every lane gets libm's very bits; the others, most of a surface, are 0 without a call.
inline Float8 specular_power(Float8 s, float es) {
    const unsigned slow = ~raster::sign_bits(es * (s - 1.0f) < -126.0f * 0.69314718f) & 0xffu;
    Float8 p{};
    for (unsigned m = slow; m; m &= m - 1) {
        const int i = __builtin_ctz(m);
        p[i] = specular_power(s[i], es);
    }
    return p;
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
inline raster::WideVec3<Float8> safe_normalize(const raster::WideVec3<Float8>& v) {
    const Float8 len2 = raster::dot(v, v);
    return raster::select(len2 > 0.0f, v / raster::sqrt(len2), raster::WideVec3<Float8>(0.0f));
}

}  // namespace shaders
