// Lanes of int32 or float as GCC vector types: 8 of them are one AVX register where the build targets AVX, two SSE
// registers on baseline x86-64, plain code elsewhere. Lane arithmetic is IEEE, lane by lane, so a lane computes exactly what the
// same expression computes on one float (the build turns off FMA contraction, which would change the rounding).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace raster {

inline constexpr int kLanes = 8;  // the back end's width: one row of an 8x8 block

// W lanes of int32 and of float. The operations below are written once over the width, so that one shader source
// runs on 8 lanes (one AVX register) or 16 (one AVX-512 register).
template <int W>
struct LaneVectors {
    // typedef, not using: GCC drops a dependent vector_size from an alias declaration.
    typedef std::int32_t Int __attribute__((vector_size(4 * W)));
    typedef float Float __attribute__((vector_size(4 * W)));
};
template <int W> using IntLanes = typename LaneVectors<W>::Int;
template <int W> using FloatLanes = typename LaneVectors<W>::Float;
using Int8 = IntLanes<8>;
using Float8 = FloatLanes<8>;
using Int16 = IntLanes<16>;
using Float16 = FloatLanes<16>;

template <class L> inline constexpr int kWidthOf = static_cast<int>(sizeof(L) / 4);

// 8 lanes of double, and the 64-bit integer lanes their comparisons give: the vertex stage's divide and viewport, in
// double as one vertex's are. Long8 is the comparison's own type (GCC's lanes of long, Clang's of long long), so that
// sign_bits takes it with no conversion to choose.
typedef double Double8 __attribute__((vector_size(64)));
using Long8 = decltype(Double8{} < Double8{});
static_assert(sizeof(Long8) == 64);
template <class F> concept FloatVector = std::is_same_v<F, Float8> || std::is_same_v<F, Float16>;
template <class I> concept IntVector = std::is_same_v<I, Int8> || std::is_same_v<I, Int16>;
template <class F> using IntOf = IntLanes<kWidthOf<F>>;    // a comparison's result on F
template <class I> using FloatOf = FloatLanes<kWidthOf<I>>;

inline constexpr Int8 kLaneIndex = {0, 1, 2, 3, 4, 5, 6, 7};

// Bit i is set when lane i is negative (for a comparison's result, when lane i is true).
inline unsigned sign_bits(Int8 v) {
#if defined(__AVX__)
    return static_cast<unsigned>(_mm256_movemask_ps(reinterpret_cast<__m256>(v)));
#elif defined(__SSE2__)
    __m128 half[2];
    std::memcpy(half, &v, sizeof v);
    return static_cast<unsigned>(_mm_movemask_ps(half[0]) | (_mm_movemask_ps(half[1]) << 4));
#else
    unsigned bits = 0;
    for (int i = 0; i < kLanes; ++i) bits |= (v[i] < 0 ? 1u : 0u) << i;
    return bits;
#endif
}
inline unsigned sign_bits(Int16 v) {
    const Int8 low = __builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7);
    const Int8 high = __builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15);
    return sign_bits(low) | sign_bits(high) << 8;
}

// Lane-wise choice: where mask is all ones, a; elsewhere b. Comparisons make such masks.
template <FloatVector F>
F select(IntOf<F> mask, F a, F b) { return mask ? a : b; }
template <IntVector I>
I select(I mask, I a, I b) { return mask ? a : b; }

template <IntVector I>
FloatOf<I> to_float(I v) { return __builtin_convertvector(v, FloatOf<I>); }
// Towards zero, as static_cast<int> (lanes outside the int range are undefined, as there).
template <FloatVector F>
IntOf<F> to_int(F v) { return __builtin_convertvector(v, IntOf<F>); }
inline Float8 to_float8(Int8 v) { return to_float(v); }
inline Int8 to_int8(Float8 v) { return to_int(v); }

template <FloatVector F>
F abs(F v) { return reinterpret_cast<F>(reinterpret_cast<IntOf<F>>(v) & 0x7fffffff); }

// std::floor lane by lane, signed zeros, NaN and infinities included. Below 2^23 in magnitude a float has a fraction:
// truncate, then step down where that went up; from 2^23 on every float is an integer.
template <FloatVector F>
F floor(F v) {
    const F t = to_float(to_int(select(abs(v) < 8388608.0f, v, F{})));
    const F down = select(t > v, t - 1.0f, t);
    return select(abs(v) < 8388608.0f, select(v == 0.0f, v, down), v);
}

inline Float8 load8(const float* p) {
    Float8 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// The first `count` lanes from p, the rest `fill`: for the last, partial block of a row.
inline Float8 load_partial8(const float* p, int count, float fill) {
    Float8 v = Float8{} + fill;
    for (int i = 0; i < count; ++i) v[i] = p[i];
    return v;
}

// Lanes [0, count) of an 8-bit mask.
inline unsigned first_lanes(int count) { return count >= kLanes ? 0xffu : (1u << count) - 1u; }

// An 8-bit mask as lanes: all ones where bit i is set, as a comparison gives.
inline Int8 lanes_of(unsigned mask) {
    constexpr Int8 kBit = {1, 2, 4, 8, 16, 32, 64, 128};
    return ((Int8{} + static_cast<std::int32_t>(mask)) & kBit) != 0;
}

// Stores the lanes of v that mask selects to p[0..7], keeping the others: a load, a blend and a store instead of a
// store per lane. All 8 of p's places are read and written back, so they must be the caller's own (inside its tile).
// The mask is lanes, all ones where selected (a comparison's result), or bits (the overload after this one).
template <class T, class L>
void store_selected(T* p, L v, IntOf<L> mask) {
    static_assert(sizeof(L) == kLanes * sizeof(T));
    L old;
    std::memcpy(&old, p, sizeof old);
    const L merged = select(mask, v, old);
    std::memcpy(p, &merged, sizeof merged);
}
template <class T, class L>
void store_selected(T* p, L v, unsigned mask) { store_selected(p, v, lanes_of(mask)); }

// compact's permutations: row m lists the set bits of m in increasing order.
inline constexpr auto kCompactIndex = [] {
    std::array<std::array<std::int32_t, kLanes>, 1 << kLanes> index{};
    for (unsigned m = 0; m < index.size(); ++m) {
        int n = 0;
        for (int i = 0; i < kLanes; ++i)
            if (m >> i & 1u) index[m][static_cast<std::size_t>(n++)] = i;
    }
    return index;
}();

// Bit i is set when lane i is negative (for a comparison's result, when lane i is true).
inline unsigned sign_bits(Long8 v) { return sign_bits(__builtin_convertvector(v, Int8)); }
inline Double8 to_double8(Float8 v) { return __builtin_convertvector(v, Double8); }
// Rounded to nearest, as static_cast<float> of each lane.
inline Float8 to_float8(Double8 v) { return __builtin_convertvector(v, Float8); }
// std::clamp's order, min(max(v, lo), hi), on a double or lane by lane on Double8, so that a NaN stays NaN: the
// window arithmetic is written once for a vertex and for a vertex per lane.
template <class D>
D clamp_to(D v, double lo, double hi) {
    const D at_least = v < lo ? D{} + lo : v;
    return hi < at_least ? D{} + hi : at_least;
}

// Lane i of the result is lane index[i] of v, for indices in [0, 8): one vpermps or vpermd in the AVX2 copy. Clang
// (the fuzz tree) has no variable shuffle builtin, so it takes the lanes one by one.
template <class L>
L permute(L v, Int8 index) {
    static_assert(kWidthOf<L> == kLanes);
#if defined(__clang__)
    L r = v;
    for (int i = 0; i < kLanes; ++i) r[i] = v[index[i] & (kLanes - 1)];
    return r;
#else
    return __builtin_shuffle(v, index);
#endif
}

// The lanes that an 8-bit mask selects, moved to the front in their order (the lanes after them are unspecified):
// with it a queue takes a row's chosen pixels in one permute and one store (vpermps in the AVX2 copy), not a store
// per pixel.
template <class L>
L compact(L v, unsigned mask) {
    static_assert(kWidthOf<L> == kLanes);
    Int8 index;
    std::memcpy(&index, kCompactIndex[mask].data(), sizeof index);
    return permute(v, index);
}

// IEEE square root, correctly rounded, as std::sqrt is. Written lane by lane so that the compiler vectorises it for
// the function it lands in: one 256-bit vsqrtps in the AVX2 copy of the back end (an SSE intrinsic there took two
// halves and the moves between them), two 128-bit ones in the baseline copy.
template <FloatVector F>
F sqrt(F v) {
    for (int i = 0; i < kWidthOf<F>; ++i) v[i] = __builtin_sqrtf(v[i]);
    return v;
}

}  // namespace raster
