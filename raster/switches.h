// The depth test and perspective-correct varyings: a draw's two switches, fixed or read at run time.
// The hot path (and the scanline rasterizer with both on, which the benchmarks time) has them fixed, so the compiler
// folds them away. The handout's other settings (depth off, affine varyings) share one pipeline per rasterizer that
// reads them at run time: one branch per row of 8 on the halfspace path, per pixel on the scanline one. Four
// copies of the pipeline per shader fewer, which was most of its build time (docs/build.md).
#pragma once

namespace raster::detail {

template <bool kDepth, bool kPerspective>
struct FixedSwitches {
    static constexpr bool depth = kDepth, perspective = kPerspective;
    static constexpr bool kFixed = true, kMayTestDepth = kDepth;
    // The same switches with depth off: deferred shading's second pass and the multisampled shading pass test none.
    static constexpr FixedSwitches<false, kPerspective> without_depth() { return {}; }
};

struct RuntimeSwitches {
    bool depth = true, perspective = true;
    static constexpr bool kFixed = false, kMayTestDepth = true;
    constexpr RuntimeSwitches without_depth() const { return {false, perspective}; }
};

template <class Sw>
Sw switches_of(bool depth, bool perspective) {
    if constexpr (Sw::kFixed) return Sw{};
    else return Sw{depth, perspective};
}

}  // namespace raster::detail
