// A 3-vector over a lane type, so that one shader source runs on one fragment (F = float: glm::vec3 itself, every
// operation exactly glm's) or on 8 or 16 at once (F = Float8, Float16: the same operations lane by lane, hence the same
// bits per lane).
#pragma once

#include "raster/lanes.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <type_traits>

namespace raster {

template <class F>
struct WideVec3 {
    F x, y, z;
    WideVec3() = default;
    WideVec3(F a, F b, F c) : x(a), y(b), z(c) {}
    explicit WideVec3(F s) : x(s), y(s), z(s) {}
    explicit WideVec3(float s) : x(F{} + s), y(F{} + s), z(F{} + s) {}
    WideVec3(const glm::vec3& v) : x(F{} + v.x), y(F{} + v.y), z(F{} + v.z) {}  // the same vector in every lane

    friend WideVec3 operator+(const WideVec3& a, const WideVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend WideVec3 operator-(const WideVec3& a, const WideVec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend WideVec3 operator*(const WideVec3& a, const WideVec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
    friend WideVec3 operator*(const WideVec3& a, F s) { return {a.x * s, a.y * s, a.z * s}; }
    friend WideVec3 operator*(F s, const WideVec3& a) { return {s * a.x, s * a.y, s * a.z}; }
    friend WideVec3 operator*(const WideVec3& a, float s) { return {a.x * s, a.y * s, a.z * s}; }
    friend WideVec3 operator*(float s, const WideVec3& a) { return {s * a.x, s * a.y, s * a.z}; }
    friend WideVec3 operator/(const WideVec3& a, F s) { return {a.x / s, a.y / s, a.z / s}; }
    friend WideVec3 operator+(const WideVec3& a, float s) { return {a.x + s, a.y + s, a.z + s}; }
    friend WideVec3 operator-(const WideVec3& a) { return {-a.x, -a.y, -a.z}; }
};

template <class F>
using Vec3 = std::conditional_t<std::is_same_v<F, float>, glm::vec3, WideVec3<F>>;

// A clip-space position over lanes: only built and read lane by lane, so no arithmetic of its own.
template <class F>
struct WideVec4 {
    F x, y, z, w;
};

// Texture coordinates over lanes: only stored and read lane by lane, so no arithmetic of its own. The constructors
// keep it trivial and let `{}` zero it (GCC rejects that for an aggregate of vector-typed members).
template <class F>
struct WideVec2 {
    F x, y;
    WideVec2() = default;
    WideVec2(F a, F b) : x(a), y(b) {}
};

template <class F>
using Vec2 = std::conditional_t<std::is_same_v<F, float>, glm::vec2, WideVec2<F>>;

// glm's dot and normalize, in glm's order of operations.
inline float dot(const glm::vec3& a, const glm::vec3& b) { return glm::dot(a, b); }
template <FloatVector F>
F dot(const WideVec3<F>& a, const WideVec3<F>& b) {
    const WideVec3<F> t = a * b;
    return t.x + t.y + t.z;
}
inline glm::vec3 normalize(const glm::vec3& v) { return glm::normalize(v); }
template <FloatVector F>
WideVec3<F> normalize(const WideVec3<F>& v) { return v * (1.0f / sqrt(dot(v, v))); }

inline float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }
template <FloatVector F>
F clamp01(F v) { return select(v < 0.0f, F{}, select(1.0f < v, F{} + 1.0f, v)); }

inline glm::vec3 select(bool mask, const glm::vec3& a, const glm::vec3& b) { return mask ? a : b; }
template <FloatVector F>
WideVec3<F> select(IntOf<F> mask, const WideVec3<F>& a, const WideVec3<F>& b) {
    return {select(mask, a.x, b.x), select(mask, a.y, b.y), select(mask, a.z, b.z)};
}

}  // namespace raster
