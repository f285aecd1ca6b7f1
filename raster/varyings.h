// Varyings: a shader's plain struct of floats that the pipeline interpolates as a flat float array. The count is a
// compile-time constant, so a shader with no varyings (flat, depth) pays nothing per pixel.
#pragma once

#include <array>
#include <cstring>
#include <type_traits>

namespace raster {

template <class V>
concept VaryingBlock = std::is_trivially_copyable_v<V> && std::is_default_constructible_v<V> &&
                       (std::is_empty_v<V> || (sizeof(V) % sizeof(float) == 0 && alignof(V) == alignof(float)));

template <VaryingBlock V>
inline constexpr int kFloatCount = std::is_empty_v<V> ? 0 : static_cast<int>(sizeof(V) / sizeof(float));

template <VaryingBlock V>
using FloatArray = std::array<float, kFloatCount<V>>;

template <VaryingBlock V>
FloatArray<V> to_floats(const V& v) {
    FloatArray<V> f{};
    if constexpr (kFloatCount<V> > 0) std::memcpy(f.data(), &v, sizeof(V));
    return f;
}

template <VaryingBlock V>
V from_floats(const FloatArray<V>& f) {
    V v{};
    if constexpr (kFloatCount<V> > 0) std::memcpy(&v, f.data(), sizeof(V));
    return v;
}

// N floats with the vector operations the handout's scanline template needs (T * float, T + T).
template <int N>
struct FloatVec {
    std::array<float, N> v{};
    friend FloatVec operator+(const FloatVec& a, const FloatVec& b) {
        FloatVec r;
        for (int i = 0; i < N; ++i) r.v[i] = a.v[i] + b.v[i];
        return r;
    }
    friend FloatVec operator*(float s, const FloatVec& a) {
        FloatVec r;
        for (int i = 0; i < N; ++i) r.v[i] = s * a.v[i];
        return r;
    }
    friend FloatVec operator*(const FloatVec& a, float s) { return s * a; }
};

}  // namespace raster
