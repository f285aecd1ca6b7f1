// Fixed-function state of a draw: culling, depth, interpolation, threads. Runtime flags are resolved once per draw
// into template parameters, never tested per pixel.
#pragma once

#include "raster/lanes.h"

#include <algorithm>

namespace raster {

enum class Cull { None, Back };

// The fast path's half-space rasterizer (OpenGL's coverage), or the handout's scanline rasterizer.
enum class Rasterizer { Halfspace, Scanline };

// How clip-space z becomes the stored depth. Standard: OpenGL's default, clip z in [-w, w], window depth
// z / w / 2 + 1 / 2 in [0, 1], near at 0. Reversed: reversed-Z as glClipControl(GL_ZERO_TO_ONE) with a greater-than
// test: clip z in [0, w], window depth z / w with near at 1 and far at 0, where floats are densest, so that far
// distances keep their precision. It is stored negated, -z / w: the pipeline's less-than test on the stored value is
// then the greater-than test on the depth, the depth buffer clears to 0 (the far plane), and negation is exact.
enum class DepthMode { Standard, Reversed };

// The value a depth buffer clears to: the far plane, as stored.
inline constexpr float far_depth(DepthMode mode) { return mode == DepthMode::Reversed ? 0.0f : 1.0f; }

// Window depth (as stored) of clip-space z over w, in double, held within the depth range. A clipped vertex lies on
// the near or far plane only up to rounding: a cut point that a later side plane moves to w ~ 1e-39 keeps a z that
// no longer matches: one vertex's z / w came out at -1.0e9 (found by tests/fuzz). OpenGL clamps depth to the range too.
// D: double, or Double8 for a vertex per lane.
template <class D>
D window_depth(D z_over_w, DepthMode mode) {
    return mode == DepthMode::Reversed ? clamp_to(-z_over_w, -1.0, 0.0) : clamp_to(z_over_w * 0.5 + 0.5, 0.0, 1.0);
}

struct PipelineState {
    Cull cull = Cull::Back;           // counter-clockwise is the front face, as in OpenGL and glTF
    bool depth_test = true;           // less-than on window depth, and depth writes
    DepthMode depth_mode = DepthMode::Standard;
    bool perspective_correct = true;  // false: screen-space (affine) varyings, as the handout
    int threads = 1;
};

// Every input triangle counts in triangles_in. One with an index out of range counts nowhere else. One dropped by
// clipping (wholly outside a plane, or non-finite) counts in triangles_clipped alone. One the clipper cuts counts in
// triangles_clipped and then in culled or drawn, or in neither when nothing of it can be divided (fewer than three
// vertices left, or one at w <= 0). Any other counts in exactly one of culled (back face or zero area) and drawn,
// except one with a vertex at w = 0 that no plane removed, which counts nowhere else.
struct DrawStats {
    unsigned long long triangles_in = 0, triangles_clipped = 0, triangles_culled = 0, triangles_drawn = 0;
    unsigned long long fragments_shaded = 0;

    DrawStats& operator+=(const DrawStats& o) {
        triangles_in += o.triangles_in;
        triangles_clipped += o.triangles_clipped;
        triangles_culled += o.triangles_culled;
        triangles_drawn += o.triangles_drawn;
        fragments_shaded += o.fragments_shaded;
        return *this;
    }
};

}  // namespace raster
