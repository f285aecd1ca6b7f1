// The front end of a draw, for one chunk of triangles: primitive assembly -> clip (homogeneous) -> divide + viewport
// -> cull -> setup, in submission order. Chunks are independent, so every thread runs the front end; what comes out
// (the set-up triangles and their tile spans) does not depend on how the triangles were chunked.
#pragma once

#include "raster/clip.h"
#include "raster/lanes.h"
#include "raster/pipeline_state.h"
#include "raster/prefetch.h"
#include "raster/scanline_raster.h"
#include "raster/scratch.h"
#include "raster/shader_contract.h"
#include "raster/tiles.h"
#include "raster/triangle_setup.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>

namespace raster {

namespace detail {

struct NoPlanes {};

// The scanline rasterizer has no attribute planes of its own; a shader that wants derivatives gets them from these.
template <int N>
struct DerivativePlanes {
    Plane inv_w;
    std::array<Plane, N> v;
};

// A triangle ready for the back end: what the rasterizer and the fragment stage read, nothing else.
template <int N, class Face, Rasterizer R, bool kDerivatives>
struct Prepared {
    std::conditional_t<R == Rasterizer::Halfspace, TriangleSetup<N>, ScanlineTriangle<N>> tri;
    [[no_unique_address]] Face face;
    [[no_unique_address]] std::conditional_t<R == Rasterizer::Scanline && kDerivatives, DerivativePlanes<N>, NoPlanes> planes;
};

inline bool all_finite(const glm::vec4& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
}

inline glm::ivec2 pixel_of_snapped(std::int64_t x, std::int64_t y) {
    return {static_cast<int>(x >> kSubpixelBits), static_cast<int>(y >> kSubpixelBits)};
}

// The pixels a triangle's wireframe may touch, inside the viewport (empty when none).
inline PixelRect edge_rect(const TriangleEdges& e, const PixelRect& viewport) {
    if (e.gl_lines) {  // a line reaches at most a pixel past its ends' pixels
        const auto [x_lo, x_hi] = std::minmax({e.window_up[0].x, e.window_up[1].x, e.window_up[2].x});
        const auto [y_lo, y_hi] = std::minmax({e.window_up[0].y, e.window_up[1].y, e.window_up[2].y});
        // Window coordinates are held within the guard band, so the pixel numbers fit an int.
        const auto pixel = [](float v) { return static_cast<int>(std::floor(v)); };
        return {std::max(pixel(x_lo) - 1, viewport.x0), std::max(viewport.y1 - pixel(y_hi) - 2, viewport.y0),
                std::min(pixel(x_hi) + 2, viewport.x1), std::min(viewport.y1 - pixel(y_lo) + 1, viewport.y1)};
    }
    const int x0 = std::min({e.pixel[0].x, e.pixel[1].x, e.pixel[2].x}), x1 = std::max({e.pixel[0].x, e.pixel[1].x, e.pixel[2].x}) + 1;
    const int y0 = std::min({e.pixel[0].y, e.pixel[1].y, e.pixel[2].y}), y1 = std::max({e.pixel[0].y, e.pixel[1].y, e.pixel[2].y}) + 1;
    return {std::max(x0, viewport.x0), std::max(y0, viewport.y0), std::min(x1, viewport.x1), std::min(y1, viewport.y1)};
}

inline PixelRect union_of(const PixelRect& a, const PixelRect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

// What a chunk's front end produces, on buffers kept from draw to draw.
template <class Item>
struct ChunkOutput {
    ScratchVector<Item> items;
    ScratchVector<TileSpan> spans;
    ScratchVector<TriangleEdges> edges;  // filled only when the wireframe is drawn
    DrawStats stats;
};

// A vertex after the divide and the viewport, computed once per vertex and shared by the triangles that use it.
// A triangle whose three vertices are inside every clip plane takes these values as they are.
template <int N>
struct ProjectedVertex {
    WindowVertex win;
    std::array<float, N> vary;  // the varyings, divided by w when perspective-correct
    unsigned outcode;           // clip planes outside (clip.h), or kNotFinite
    bool usable;                // w > 0: it can be divided
};
inline constexpr unsigned kNotFinite = 1u << 31;

inline ClipVolume clip_volume_of(const PixelRect& viewport, DepthMode depth) {
    return {kGuardBandPixels / std::max(1, viewport.x1), kGuardBandPixels / std::max(1, viewport.y1), depth == DepthMode::Reversed ? 0.0 : 1.0};
}

// A clip-space vertex after the divide and the viewport: window x, y and depth, 1/w, and the varyings over w. F is
// float for one vertex, Float8 for a vertex per lane; D the double (lanes) it is computed in.
inline double to_double_of(float v) { return static_cast<double>(v); }
inline Double8 to_double_of(Float8 v) { return to_double8(v); }
inline float to_float_of(double v) { return static_cast<float>(v); }
inline Float8 to_float_of(Double8 v) { return to_float8(v); }
template <class F, int N>
struct WindowOf {
    using D = decltype(to_double_of(F{}));
    D x, y;
    F z, inv_w;
    std::array<F, N> vary;
};

// Divide and viewport, in double, written once for one vertex and for a vertex per lane: the same operations.
template <bool kPerspective, int N, class F>
WindowOf<F, N> window_of(F px, F py, F pz, F pw, const std::array<F, N>& v, int width, int height, DepthMode depth) {
    using D = typename WindowOf<F, N>::D;
    const D inv_w = 1.0 / to_double_of(pw);
    const D x = to_double_of(px), y = to_double_of(py), z = to_double_of(pz);
    // Held within the guard band, where every vertex inside the clip volume already is. One the clipper cut again and
    // again near the eye can be outside it by a rounding error that 1 / w magnifies: at w = 3.5e-44, x / w was 6e9
    // against a guard band of 27,594, and the edge functions overflowed 64 bits (found by tests/fuzz).
    const auto in_guard_band = [](D window) { return clamp_to(window, -kGuardBandPixels, kGuardBandPixels); };
    WindowOf<F, N> r;
    r.x = in_guard_band((x * inv_w + 1.0) * 0.5 * static_cast<double>(width));
    r.y = in_guard_band((1.0 - y * inv_w) * 0.5 * static_cast<double>(height));
    r.z = to_float_of(window_depth(z * inv_w, depth));
    r.inv_w = to_float_of(inv_w);
    for (int k = 0; k < N; ++k) r.vary[k] = kPerspective ? to_float_of(to_double_of(v[k]) * inv_w) : v[k];
    return r;
}

template <int N, bool kPerspective>
void project_vertex(const glm::vec4& p, const std::array<float, N>& v, int width, int height, DepthMode depth, WindowVertex& win,
                    std::array<float, N>& vary) {
    const WindowOf<float, N> r = window_of<kPerspective, N>(p.x, p.y, p.z, p.w, v, width, height, depth);
    win = {r.x, r.y, r.z, r.inv_w};
    vary = r.vary;
}

template <bool kPerspective, class V>
ProjectedVertex<kFloatCount<V>> project(const VertexOut<V>& out, const PixelRect& viewport, DepthMode depth) {
    ProjectedVertex<kFloatCount<V>> p;
    if (!all_finite(out.pos_clip)) {
        p.outcode = kNotFinite;
        p.usable = false;
        return p;
    }
    p.outcode = outcode(out.pos_clip, clip_volume_of(viewport, depth));
    p.usable = out.pos_clip.w > 0.0f;
    if (p.usable)
        project_vertex<kFloatCount<V>, kPerspective>(out.pos_clip, to_floats(out.varyings), viewport.x1, viewport.y1, depth, p.win, p.vary);
    return p;
}

// project() on the 8 vertices of a lane vertex stage, into out[0..7]: lane j gives the bits project() gives for the
// vertex in lane j, the clip planes and the divide in the same double operations.
template <bool kPerspective, class V, class L>
void project_lanes(const LaneVertexOut<L>& lanes, const PixelRect& viewport, DepthMode depth, ProjectedVertex<kFloatCount<V>>* out) {
    constexpr int N = kFloatCount<V>;
    const WideVec4<Float8>& c = lanes.pos_clip;
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    // std::isfinite: neither infinite nor NaN, whose comparisons are false.
    const Int8 finite = (abs(c.x) < kInfinity) & (abs(c.y) < kInfinity) & (abs(c.z) < kInfinity) & (abs(c.w) < kInfinity);
    const Double8 x = to_double8(c.x), y = to_double8(c.y), z = to_double8(c.z), w = to_double8(c.w);
    const ClipVolume g = clip_volume_of(viewport, depth);
    Int8 code{};
    for (int plane = 0; plane < kClipPlaneCount; ++plane) {
        const unsigned outside = ~sign_bits(clip_distance(x, y, z, w, plane, g) >= 0.0) & 0xffu;  // NaN counts as outside
        code |= lanes_of(outside) & static_cast<std::int32_t>(1u << plane);
    }
    code = select(finite, code, Int8{} + static_cast<std::int32_t>(kNotFinite));
    const unsigned usable = sign_bits(finite & (c.w > 0.0f));
    std::array<Float8, N> v;
    std::memcpy(v.data(), &lanes.varyings, sizeof v);
    const WindowOf<Float8, N> r = window_of<kPerspective, N>(c.x, c.y, c.z, c.w, v, viewport.x1, viewport.y1, depth);
    for (int j = 0; j < kLanes; ++j) {
        ProjectedVertex<N>& p = out[j];
        p.outcode = static_cast<unsigned>(code[j]);
        p.usable = (usable >> j & 1u) != 0;
        if (!p.usable) continue;
        p.win = {r.x[j], r.y[j], r.z[j], r.inv_w[j]};
        for (int k = 0; k < N; ++k) p.vary[k] = r.vary[k][j];
    }
}

// What the front end needs of the draw's state.
struct FrontEndState {
    Cull cull = Cull::Back;
    DepthMode depth = DepthMode::Standard;
    bool wireframe = false;    // also keep each triangle's edges
    bool multisample = false;  // bounds reach every pixel any of whose samples a triangle may cover
};

// Runs the front end over triangles [begin, end) into out. A triangle that crosses a clip plane runs the vertex shader
// again for its corners (it is a pure function of the vertex), so that the vertex stage stores only the projected
// vertices: the clip-space ones were 40% of its writes, and it is bound by its writes.
template <class S, Rasterizer R, class Sw, class Item>
void run_front_end(const S& shader, Sw sw, const ProjectedVertex<kFloatCount<typename S::Varyings>>* projected,
                   std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, std::uint32_t first_triangle, const PixelRect& viewport,
                   const FrontEndState& state, ChunkOutput<Item>& out) {
    const Cull cull = state.cull;
    const bool wireframe = state.wireframe;
    constexpr int N = kFloatCount<typename S::Varyings>;
    constexpr bool kDerivatives = WantsDerivatives<S>;
    const int width = viewport.x1, height = viewport.y1;
    const ClipVolume guard = clip_volume_of(viewport, state.depth);
    DrawStats& stats = out.stats;
    // Fetched ahead: a triangle's vertices, shaded on any core, and the slot of a set-up triangle still to come.
    constexpr std::size_t kTrianglesAhead = 8, kItemsAhead = 4;
    for (const glm::uvec3& t : triangles) {
        if (static_cast<std::size_t>(triangles.data() + triangles.size() - &t) > kTrianglesAhead) {
            const glm::uvec3& next = (&t)[kTrianglesAhead];
            for (const std::uint32_t i : {next.x, next.y, next.z})
                if (i < vertex_count) prefetch_lines(projected[i]);
        }
        ++stats.triangles_in;
        if (t.x >= vertex_count || t.y >= vertex_count || t.z >= vertex_count) continue;
        const ProjectedVertex<N>* corner[3] = {&projected[t.x], &projected[t.y], &projected[t.z]};
        const unsigned oc0 = corner[0]->outcode, oc1 = corner[1]->outcode, oc2 = corner[2]->outcode;
        if ((oc0 | oc1 | oc2) & kNotFinite) { ++stats.triangles_clipped; continue; }
        if (oc0 & oc1 & oc2) { ++stats.triangles_clipped; continue; }
        int count = 3;
        bool clipped = false;
        std::array<WindowVertex, kMaxClipVertices> win;
        std::array<std::array<float, N>, kMaxClipVertices> vary;
        if (oc0 | oc1 | oc2) {
            clipped = true;
            ++stats.triangles_clipped;
            std::array<ClipVertex<N>, kMaxClipVertices> poly;
            const std::uint32_t index[3] = {t.x, t.y, t.z};
            for (int i = 0; i < 3; ++i) {
                const VertexOut<typename S::Varyings> corner_out = shader.vertex(index[i]);
                poly[i] = {corner_out.pos_clip, to_floats(corner_out.varyings)};
            }
            count = clip_polygon(poly, count, oc0 | oc1 | oc2, guard);
            if (count < 3) continue;
            bool usable = true;
            for (int i = 0; i < count && usable; ++i) {
                usable = poly[i].pos.w > 0.0f;
                if (!usable) break;
                if (sw.perspective) project_vertex<N, true>(poly[i].pos, poly[i].v, width, height, state.depth, win[i], vary[i]);
                else project_vertex<N, false>(poly[i].pos, poly[i].v, width, height, state.depth, win[i], vary[i]);
            }
            if (!usable) continue;
        } else {
            if (!(corner[0]->usable && corner[1]->usable && corner[2]->usable)) continue;
            for (int i = 0; i < 3; ++i) {
                win[i] = corner[i]->win;
                vary[i] = corner[i]->vary;
            }
        }

        bool any_drawn = false;
        for (int k = 1; k + 1 < count; ++k) {  // fan around vertex 0
            std::array<int, 3> id = {0, k, k + 1};
            // Which edges belong to the input polygon (edge j joins vertex j and j + 1); the fan's inner edges do not.
            const unsigned edge_mask = clipped ? ((k == 1 ? 1u : 0u) | 2u | (k + 2 == count ? 4u : 0u)) : 7u;
            std::array<WindowVertex, 3> w3 = {win[id[0]], win[id[1]], win[id[2]]};
            // Orientation from the rasterizer's own vertices, so that culling agrees with what would be drawn.
            double area;
            std::array<std::int64_t, 3> X{}, Y{};
            std::array<glm::ivec2, 3> classic_p{};
            if constexpr (R == Rasterizer::Halfspace) {
                for (int i = 0; i < 3; ++i) { X[i] = snap(w3[i].x); Y[i] = snap(w3[i].y); }
                area = static_cast<double>(doubled_area(X, Y));
            } else {
                for (int i = 0; i < 3; ++i) classic_p[i] = classic_pixel(w3[i].x, w3[i].y);
                area = (w3[1].x - w3[0].x) * (w3[2].y - w3[0].y) - (w3[1].y - w3[0].y) * (w3[2].x - w3[0].x);
            }
            if (area == 0.0 || std::isnan(area)) continue;
            // Counter-clockwise in OpenGL's y-up window is counter-clockwise on screen too: a negative area in y-down.
            const bool front = area < 0.0;
            if (!front && cull == Cull::Back) continue;
            const std::array<WindowVertex, 3> given = w3;  // OpenGL draws the edges in this order
            unsigned mask = edge_mask;
            if (front) {  // the rasterizer wants positive area: (v0, v2, v1), which swaps edges 0 and 2
                std::swap(id[1], id[2]);
                std::swap(w3[1], w3[2]);
                std::swap(X[1], X[2]);
                std::swap(Y[1], Y[2]);
                std::swap(classic_p[1], classic_p[2]);
                mask = (edge_mask & 2u) | ((edge_mask & 1u) << 2) | ((edge_mask & 4u) >> 2);
            }
            Item item;
            PixelRect reach;
            if constexpr (R == Rasterizer::Halfspace) {
                const std::array<std::array<float, N>, 3> v3 = {vary[id[0]], vary[id[1]], vary[id[2]]};
                // One that covers no pixel centre fills nothing, but its edges are still drawn.
                if (!setup_snapped_triangle<N>(w3, X, Y, v3, viewport, item.tri, state.multisample)) {
                    if (!wireframe) continue;
                    item.tri = {};
                }
                reach = item.tri.bounds;
            } else {
                item.tri.p = classic_p;
                if constexpr (kDerivatives) {
                    const std::array<double, 3> px = {0.0, w3[1].x - w3[0].x, w3[2].x - w3[0].x};
                    const std::array<double, 3> py = {0.0, w3[1].y - w3[0].y, w3[2].y - w3[0].y};
                    const double det = px[1] * py[2] - py[1] * px[2];
                    item.planes.inv_w = make_plane(px, py, {w3[0].inv_w, w3[1].inv_w, w3[2].inv_w}, det);
                    for (int c = 0; c < N; ++c) item.planes.v[c] = make_plane(px, py, {vary[id[0]][c], vary[id[1]][c], vary[id[2]][c]}, det);
                }
                for (int i = 0; i < 3; ++i) {
                    item.tri.values[i].v[0] = w3[i].z;
                    item.tri.values[i].v[1] = w3[i].inv_w;
                    for (int c = 0; c < N; ++c) item.tri.values[i].v[c + 2] = vary[id[i]][c];
                }
                const auto [xl, xh] = std::minmax({classic_p[0].x, classic_p[1].x, classic_p[2].x});
                const auto [yl, yh] = std::minmax({classic_p[0].y, classic_p[1].y, classic_p[2].y});
                reach = {std::max(xl, 0), std::max(yl, 0), std::min(xh + 1, width), std::min(yh + 1, height)};
            }
            item.tri.front_facing = front;
            if constexpr (HasFace<S>) item.face = face_of(shader, t, first_triangle + static_cast<std::uint32_t>(&t - triangles.data()));
            TriangleEdges e;
            if (wireframe) {
                if constexpr (R == Rasterizer::Halfspace) {
                    for (int i = 0; i < 3; ++i) {
                        e.window_up[i] = {static_cast<float>(given[i].x), static_cast<float>(viewport.y1 - given[i].y)};
                        e.z[i] = given[i].z;
                    }
                    e.mask = edge_mask;
                    e.gl_lines = true;
                } else {
                    for (int i = 0; i < 3; ++i) {
                        e.pixel[i] = classic_p[i];
                        e.z[i] = w3[i].z;
                    }
                    e.mask = mask;
                }
                reach = union_of(reach, edge_rect(e, viewport));
            }
            any_drawn = true;
            if (reach.empty()) continue;  // a scanline triangle wholly off screen: it reached the rasterizer, drew nothing
            out.items.push_back(item);
            out.items.prefetch_for_write(kItemsAhead);
            out.spans.push_back(tile_span(reach));
            if (wireframe) out.edges.push_back(e);
        }
        // Culled counts back faces and triangles of zero area on screen alike: neither reaches the rasterizer.
        if (any_drawn) ++stats.triangles_drawn;
        else ++stats.triangles_culled;
    }
}

}  // namespace detail
}  // namespace raster
