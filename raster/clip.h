// Clipping in homogeneous clip space, before the divide (Sutherland-Hodgman). The near and far planes are exact, as
// in OpenGL; the side planes form a guard band far outside the viewport that only keeps window coordinates inside the
// fixed-point range, so almost nothing is cut there. Distances are computed in double: a finite float vertex, however
// large, cannot overflow them.
#pragma once

#include <glm/vec4.hpp>

#include <array>
#include <cmath>

namespace raster {

template <int N>
struct ClipVertex {
    glm::vec4 pos;
    std::array<float, N> v;
};

inline constexpr int kClipPlaneCount = 6;
inline constexpr int kMaxClipVertices = 3 + kClipPlaneCount;

// The clip volume: the depth planes exact, the sides pushed out to the guard band.
struct ClipVolume {
    double x = 1.0, y = 1.0;  // clip where |x| > x * w or |y| > y * w
    double z_low = 1.0;       // clip where z < -z_low * w: -w in OpenGL's [-1, 1] depth, 0 in reversed-Z's [0, 1]
};

// Signed distance to plane `plane`, >= 0 inside: low depth z + z_low w, high depth w - z, then the four sides.
// D: double, or lanes of it (a vertex per lane).
template <class D>
D clip_distance(D x, D y, D z, D w, int plane, const ClipVolume& g) {
    switch (plane) {
        case 0: return z + g.z_low * w;
        case 1: return w - z;
        case 2: return g.x * w - x;
        case 3: return g.x * w + x;
        case 4: return g.y * w - y;
        default: return g.y * w + y;
    }
}
inline double clip_distance(const glm::vec4& p, int plane, const ClipVolume& g) {
    return clip_distance(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z), static_cast<double>(p.w), plane, g);
}

inline unsigned outcode(const glm::vec4& p, const ClipVolume& g) {
    unsigned code = 0;
    for (int plane = 0; plane < kClipPlaneCount; ++plane)
        if (!(clip_distance(p, plane, g) >= 0.0)) code |= 1u << plane;  // NaN counts as outside
    return code;
}

// The point where segment inside -> outside crosses the plane, always computed with the inside end first so that
// two triangles sharing the edge get bit-identical cut points (no crack along a clipped edge). The position is the
// distance-weighted mean (d_in out - d_out in) / (d_in - d_out), whose weights are both positive: lerping from one
// end, inside + t (outside - inside), cancels when that end is huge (z = 1e30 lost the cut point's z entirely and
// left a vertex behind the near plane, found by tests/fuzz).
template <int N>
ClipVertex<N> clip_intersection(const ClipVertex<N>& inside, double d_inside, const ClipVertex<N>& outside, double d_outside) {
    const double t = d_inside / (d_inside - d_outside);
    ClipVertex<N> r;
    for (int c = 0; c < 4; ++c)
        r.pos[c] = static_cast<float>((d_inside * double{outside.pos[c]} - d_outside * double{inside.pos[c]}) / (d_inside - d_outside));
    const float tf = static_cast<float>(t);
    for (int i = 0; i < N; ++i) r.v[i] = inside.v[i] + tf * (outside.v[i] - inside.v[i]);
    return r;
}

// Clips polygon `poly` (count vertices) against the planes in `planes_mask`; returns the new count (0 = gone).
template <int N>
int clip_polygon(std::array<ClipVertex<N>, kMaxClipVertices>& poly, int count, unsigned planes_mask, const ClipVolume& g) {
    std::array<ClipVertex<N>, kMaxClipVertices> out;
    for (int plane = 0; plane < kClipPlaneCount && count > 0; ++plane) {
        if (!(planes_mask & (1u << plane))) continue;
        int n = 0;
        for (int i = 0; i < count; ++i) {
            const ClipVertex<N>& a = poly[i];
            const ClipVertex<N>& b = poly[(i + 1) % count];
            const double da = clip_distance(a.pos, plane, g), db = clip_distance(b.pos, plane, g);
            const bool a_in = da >= 0.0, b_in = db >= 0.0;
            if (a_in) out[n++] = a;
            if (a_in && !b_in) out[n++] = clip_intersection(a, da, b, db);
            else if (!a_in && b_in) out[n++] = clip_intersection(b, db, a, da);
            if (n >= kMaxClipVertices) break;
        }
        count = n;
        poly = out;
    }
    return count;
}

}  // namespace raster
