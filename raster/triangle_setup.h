// Triangle setup for the half-space rasterizer: window coordinates snapped to 8 sub-pixel bits, integer edge
// functions with the fill rule folded in, and planes for depth, 1/w and each varying.
// Window space: x right, y down, row 0 at the top, pixel centres at (x + 0.5, y + 0.5) (docs/conventions.md).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixelScale = 1 << kSubpixelBits;
// Window coordinates stay within +-2^21 pixels (the guard band), so snapped values fit 30 bits and every edge
// function product fits comfortably in 64 bits.
inline constexpr double kGuardBandPixels = double(1 << 21);

// Which pixels on an edge belong to the triangle, seen in rendu's y-down image. OpenGL through Mesa's llvmpipe draws
// into a y-up framebuffer with the top-left rule there, which the row flip turns into the bottom-left rule here.
enum class FillRule { TopLeft, BottomLeft };
inline constexpr FillRule kFillRule = FillRule::BottomLeft;

// An attribute plane f(x, y) = f0 + dx (x - x0) + dy (y - y0), anchored at the first pixel centre of the triangle's
// bounding box so that large window coordinates lose no precision.
struct Plane {
    float f0 = 0.0f, dx = 0.0f, dy = 0.0f;
    // At one pixel (float offsets), or at lanes of pixels (raster/lanes.h): the same expression, so the same bits in
    // every lane as at one pixel.
    template <class X, class Y>
    auto at(X ox, Y oy) const {
        static_assert(!std::is_same_v<X, double> && !std::is_same_v<Y, double>, "float arithmetic, as the lanes do");
        return along_row(along_column(ox), oy);
    }
    // at() from its two products, dx ox and dy oy, found by the caller: planes that share their gradients (a
    // triangle's depth moved to each sample) share them too. The same operations in the same order as at().
    template <class X, class Y>
    auto from_products(X dx_ox, Y dy_oy) const { return (f0 + dx_ox) + dy_oy; }
    // at() in its two steps, for the rows of a block that share their columns: f0 + dx ox once per column, then + dy oy
    // per row. The same operations in the same order, so the same bits.
    template <class X>
    auto along_column(X ox) const { return f0 + dx * ox; }
    template <class C, class Y>
    auto along_row(C column, Y oy) const { return column + dy * oy; }
};

// Window depth: the plane held within the triangle's vertex depths. Every pixel centre (or sample) drawn is inside the
// snapped triangle, where the exact plane stays between them; the float plane of a sliver, whose gradients are huge,
// can stray outside them, and OpenGL clamps a fragment's depth to the depth range.
struct DepthPlane : Plane {
    float lo = 0.0f, hi = 1.0f;
    template <class X, class Y>
    auto at(X ox, Y oy) const { return clamped(Plane::at(ox, oy)); }
    template <class C, class Y>
    auto along_row(C column, Y oy) const { return clamped(Plane::along_row(column, oy)); }
    template <class X, class Y>
    auto from_products(X dx_ox, Y dy_oy) const { return clamped(Plane::from_products(dx_ox, dy_oy)); }
    template <class Z>
    Z clamped(Z z) const { return z < lo ? Z{} + lo : (z > hi ? Z{} + hi : z); }
};

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};

struct WindowVertex {
    double x, y;   // window pixels
    float z;       // window depth in [0, 1]
    float inv_w;   // 1 / w_clip
};

// Edge steps fit 32 bits: snapped coordinates stay within +-2^29, so their differences within +-2^30.
// What the rasterizer reads for every pixel; the wireframe's data is apart (TriangleEdges), read only when drawn.
template <int N>
struct TriangleSetup {
    std::array<std::int32_t, 3> edge_a, edge_b;          // E(X, Y) = a X + b Y + c in fixed point, >= 0 inside
    std::array<std::int64_t, 3> edge_c;
    PixelRect bounds;                                    // pixels whose centre may be covered
    float area = 0.0f;  // in pixels: how much shading the triangle may cost a tile (beside bounds and z, which the
                        // back end's choice of deferred shading reads with it, in the same cache lines)
    DepthPlane z;
    Plane inv_w;
    std::array<Plane, N> v;                              // v or v / w (perspective), per varying float
    bool front_facing = true;
    // |a| + |b| < 2^20 on every edge: an edge crossing an 8x8 block then takes values within +-2^31 there, so the
    // block rasterizer may step it in 32-bit lanes (triangles up to 4096 pixels across; larger ones step in 64 bits).
    bool narrow = true;
};

// A triangle's edges as the wireframe draws them. With the halfspace rasterizer, OpenGL's lines (raster/gl_line.h)
// between the vertices' window positions, each edge in the direction the triangle was given, as glPolygonMode(GL_LINE)
// draws them (a line's end pixels depend on its direction). With the handout's scanline rasterizer, Bresenham between
// the pixels holding its vertices.
struct TriangleEdges {
    std::array<glm::ivec2, 3> pixel;     // scanline
    std::array<glm::vec2, 3> window_up;  // halfspace: OpenGL's window coordinates, y up, in float as OpenGL holds them
    std::array<float, 3> z;
    unsigned mask = 7;  // the edges that belong to the original polygon (a clipped polygon's fan adds inner ones)
    bool gl_lines = false;
};

inline constexpr std::int64_t kNarrowEdgeLimit = std::int64_t{1} << 20;

// Snapped coordinates are within +-2^29 by the guard band; the 30-bit bound keeps edge steps in 32 bits.
// Round to nearest, ties to even (llrint in the default rounding mode), as llvmpipe snaps.
inline std::int64_t snap(double window_coordinate) { return std::llrint(window_coordinate * kSubpixelScale); }

// 2 x the signed area of the snapped triangle in y-down window space: > 0 when it runs clockwise on screen. A front
// face (counter-clockwise, as OpenGL sees it) is negative and is reordered before setup.
inline std::int64_t doubled_area(const std::array<std::int64_t, 3>& X, const std::array<std::int64_t, 3>& Y) {
    return (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
}

// Plane through three (x, y, f) points given relative to the anchor, in double: f at the anchor, d/dx and d/dy; det is
// the doubled area in the same units.
struct PlaneTerms {
    double f0, dx, dy;
};
inline PlaneTerms plane_terms(const std::array<double, 3>& x, const std::array<double, 3>& y, double f0, double f1, double f2, double det) {
    const double a = ((f1 - f0) * (y[2] - y[0]) - (f2 - f0) * (y[1] - y[0])) / det;
    const double b = ((x[1] - x[0]) * (f2 - f0) - (x[2] - x[0]) * (f1 - f0)) / det;
    return {f0 - a * x[0] - b * y[0], a, b};
}
inline Plane to_plane(const PlaneTerms& t) { return {static_cast<float>(t.f0), static_cast<float>(t.dx), static_cast<float>(t.dy)}; }
inline Plane make_plane(const std::array<double, 3>& x, const std::array<double, 3>& y, const std::array<double, 3>& f, double det) {
    return to_plane(plane_terms(x, y, f[0], f[1], f[2], det));
}

// Builds the setup of a triangle whose vertices run clockwise on screen (positive doubled area), or returns false when
// it covers no pixel centre of `viewport`. `vary` holds the three vertices' interpolated values (v/w when perspective).
// multisample: the bounds hold every pixel whose square the triangle's box meets, as a sample anywhere in the pixel
// may be covered (multisample.h); the edge functions stay those of the pixel centre.
// X, Y: the vertices snapped (snap()), which the front end has already found to tell the triangle's facing.
template <int N>
bool setup_snapped_triangle(const std::array<WindowVertex, 3>& w, const std::array<std::int64_t, 3>& X, const std::array<std::int64_t, 3>& Y,
                            const std::array<std::array<float, N>, 3>& vary, const PixelRect& viewport, TriangleSetup<N>& s,
                            bool multisample = false) {
    const std::int64_t area = doubled_area(X, Y);
    if (area <= 0) return false;

    // Pixel centre P = (256 px + 128, 256 py + 128) may be covered when it lies inside the snapped bounding box.
    constexpr std::int64_t half = kSubpixelScale / 2;
    auto first_centre = [](std::int64_t v) { return static_cast<int>(std::max<std::int64_t>(0, (v - half + kSubpixelScale - 1) >> kSubpixelBits) ); };
    auto last_centre = [](std::int64_t v) { return static_cast<int>((v - half) >> kSubpixelBits); };
    const std::int64_t min_x = std::min({X[0], X[1], X[2]}), max_x = std::max({X[0], X[1], X[2]});
    const std::int64_t min_y = std::min({Y[0], Y[1], Y[2]}), max_y = std::max({Y[0], Y[1], Y[2]});
    if (multisample) {
        if (max_x < 0 || max_y < 0) return false;
        auto first_pixel = [](std::int64_t v) { return static_cast<int>(std::max<std::int64_t>(0, v >> kSubpixelBits)); };
        auto last_pixel = [](std::int64_t v) { return static_cast<int>(v >> kSubpixelBits); };
        s.bounds = {std::max(viewport.x0, first_pixel(min_x)), std::max(viewport.y0, first_pixel(min_y)),
                    std::min(viewport.x1, last_pixel(max_x) + 1), std::min(viewport.y1, last_pixel(max_y) + 1)};
    } else {
        if (max_x < half || max_y < half) return false;
        s.bounds = {std::max(viewport.x0, first_centre(min_x)), std::max(viewport.y0, first_centre(min_y)),
                    std::min(viewport.x1, last_centre(max_x) + 1), std::min(viewport.y1, last_centre(max_y) + 1)};
    }
    if (s.bounds.empty()) return false;
    s.area = static_cast<float>(static_cast<double>(area) / (2.0 * kSubpixelScale * kSubpixelScale));

    s.narrow = true;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        const std::int64_t dx = X[j] - X[i], dy = Y[j] - Y[i];
        // E(P) = dx (Py - Yi) - dy (Px - Xi): a = -dy, b = dx, c = dy Xi - dx Yi.
        s.edge_a[i] = static_cast<std::int32_t>(-dy);
        s.edge_b[i] = static_cast<std::int32_t>(dx);
        s.narrow = s.narrow && std::abs(dx) + std::abs(dy) < kNarrowEdgeLimit;
        s.edge_c[i] = dy * X[i] - dx * Y[i];
        // Inside is E > 0, or E == 0 on the edges the fill rule owns. E is an integer, so both become E' >= 0 with
        // E' = E - 1 on the other edges, and the rasterizer tests three sign bits at once.
        const bool left = dy < 0;
        const bool horizontal_owned = kFillRule == FillRule::TopLeft ? (dy == 0 && dx > 0) : (dy == 0 && dx < 0);
        if (!(left || horizontal_owned)) s.edge_c[i] -= 1;
    }

    // Attribute planes from the snapped positions, relative to the first pixel centre of the bounds.
    const double ox = s.bounds.x0 + 0.5, oy = s.bounds.y0 + 0.5;
    std::array<double, 3> px, py;
    for (int i = 0; i < 3; ++i) {
        px[i] = static_cast<double>(X[i]) / kSubpixelScale - ox;
        py[i] = static_cast<double>(Y[i]) / kSubpixelScale - oy;
    }
    const double det = static_cast<double>(area) / (double(kSubpixelScale) * kSubpixelScale);
    // The planes of z, 1 / w and the varyings, value by value so that the compiler finds two or four of them at once in
    // vector lanes: their divisions were most of a small triangle's setup.
    constexpr int M = N + 2;
    std::array<std::array<double, M>, 3> f;
    for (int i = 0; i < 3; ++i) {
        f[i][0] = w[i].z;
        f[i][1] = w[i].inv_w;
        for (int k = 0; k < N; ++k) f[i][k + 2] = vary[i][k];
    }
    std::array<PlaneTerms, M> planes;
    for (int m = 0; m < M; ++m) planes[m] = plane_terms(px, py, f[0][m], f[1][m], f[2][m], det);
    s.z = {to_plane(planes[0]), std::min({w[0].z, w[1].z, w[2].z}), std::max({w[0].z, w[1].z, w[2].z})};
    s.inv_w = to_plane(planes[1]);
    for (int k = 0; k < N; ++k) s.v[k] = to_plane(planes[k + 2]);
    return true;
}

template <int N>
bool setup_triangle(const std::array<WindowVertex, 3>& w, const std::array<std::array<float, N>, 3>& vary,
                    const PixelRect& viewport, TriangleSetup<N>& s, bool multisample = false) {
    std::array<std::int64_t, 3> X, Y;
    for (int i = 0; i < 3; ++i) {
        X[i] = snap(w[i].x);
        Y[i] = snap(w[i].y);
    }
    return setup_snapped_triangle<N>(w, X, Y, vary, viewport, s, multisample);
}

}  // namespace raster
