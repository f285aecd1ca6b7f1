// Colours: linear float RGB in [0, 1] while rendering; bytes only at the very end.
// The one place where a float colour becomes 8 bits: round(255 * clamp(c, 0, 1)) (docs/conventions.md, "Colour
// rounding").
#pragma once

#include "raster/lanes.h"
#include "raster/vec3.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace raster {

using Color = glm::vec3;

inline std::uint8_t to_byte(float c) {
    // NaN fails both comparisons in clamp's favour only if tested first: map it to 0 explicitly.
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    // lround for a value in (0, 255): adding 0.5 in double is exact (a float has 24 bits), so truncation rounds half
    // up exactly as lround does, without the library call.
    return static_cast<std::uint8_t>(static_cast<double>(255.0f * c) + 0.5);
}

inline float from_byte(std::uint8_t b) { return static_cast<float>(b) / 255.0f; }

// Packed R, G, B, A bytes in memory order (0xAABBGGRR on little-endian), what OpenGL's GL_RGBA8 upload expects.
struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

inline Rgba8 to_rgba8(const Color& c) { return {to_byte(c.r), to_byte(c.g), to_byte(c.b), 255}; }

// to_byte on lanes, to the same byte: 255 c in float, rounded half up, in 32-bit lanes. The scalar's + 0.5 in double
// and truncation round half up exactly; so does this, as the fraction of scaled, scaled - trunc(scaled), is exact: it
// rounds up just when that fraction is >= 0.5. Two conversions, a subtraction and a compare, where the double took
// four conversions and two adds.
// c is clamped before it is converted, so every lane converted is in [0, 255] (to_int is undefined outside the int
// range) and no choice among three results follows the conversion. The bottom clamp comes first: its failing compare
// sends NaN to 0 with c <= 0, so the top clamp never sees a NaN. c >= 1 becomes 1 (255 c = 255, no fraction).
template <FloatVector F>
IntOf<F> to_byte(F c) {
    using I = IntOf<F>;
    const F above_zero = c > 0.0f ? c : F{};
    const F clamped = above_zero < 1.0f ? above_zero : F{} + 1.0f;
    const F scaled = 255.0f * clamped;
    const I whole = to_int(scaled);
    return whole - ((scaled - to_float(whole)) >= 0.5f);  // a true comparison is -1
}

// Lanes of colours as Rgba8 words (r in the low byte, alpha 255), ready to store.
template <FloatVector F>
IntOf<F> to_rgba8_words(const WideVec3<F>& c) {
    return to_byte(c.x) | (to_byte(c.y) << 8) | (to_byte(c.z) << 16) | static_cast<std::int32_t>(0xff000000u);
}
inline Color from_rgba8(const Rgba8& p) { return {from_byte(p.r), from_byte(p.g), from_byte(p.b)}; }

}  // namespace raster
