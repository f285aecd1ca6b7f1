// OpenGL's one-pixel-wide line, as Mesa's llvmpipe draws it: the fast pipeline's wireframe edges, so that they cover
// the pixels OpenGL's glPolygonMode(GL_LINE) covers (tests/glref/test_gl_lines.cpp and test_vs_gl.cpp hold them to it).
//
// The diamond-exit rule decides whether each end pixel is drawn. Where the line's own extent would decide otherwise,
// that end moves by up to half a pixel along the major axis. The line is then a parallelogram one pixel across its minor
// axis, snapped to the 1/256 grid and filled by the triangle fill rule, so that a pixel is drawn when its centre is
// inside. Everything is computed in float, in the order llvmpipe computes it, because its decisions compare floats
// against 0 and 1. Coordinates are OpenGL's window coordinates: y up, pixel centres at + 0.5. Rows are the caller's
// to flip.
#pragma once

#include "raster/triangle_setup.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace raster {

// The parallelogram: four corners on the 1/256 grid with the half pixel taken off (pixel centres at integers), the
// four edges as half-planes, and the pixels (y up) it may cover.
struct GlLineQuad {
    std::array<std::int64_t, 4> x{}, y{};
    std::array<std::int64_t, 4> a{}, b{}, c{};  // edge k: a x + b y + c > 0 inside, for a pixel centre in 1/256 units
    PixelRect bounds;
};

namespace detail {

// To the 1/256 grid, halves away from zero: a line's corners round as llvmpipe rounds them, not as it snaps a
// triangle's vertices (ties to even).
inline std::int64_t snap_float(float f) {
    f *= 256.0f;  // exact
    return f >= 0.0f ? static_cast<std::int64_t>(f + 0.5f) : static_cast<std::int64_t>(f - 0.5f);
}
inline float frac(float f) { return f - std::floor(f); }
inline bool non_negative(float f) { return f >= 0.0f; }

// Whether the diamond-exit rule draws the first and the last pixel, and how far each end moves so that the
// parallelogram agrees. d1 and d2 are where v1 and v2 sit in their pixels, from the centre; dx, dy = v1 - v2. The
// y-major rules are llvmpipe's own, not the x-major ones mirrored, and the comparisons with 0 are its exactly.
struct LineEnds {
    glm::vec2 start_offset{0.0f}, end_offset{0.0f};  // (x, y) added to the first and the last corner pair
    bool swapped = false;                             // the corners run from v2 to v1
};

inline LineEnds x_major_ends(glm::vec2 v1, glm::vec2 v2, glm::vec2 d1, glm::vec2 d2, float dx, float dy) {
    const float dydx = dy / dx;
    if (d2.y == -0.5f && dy < 0.0f) d2.y = 0.5f;
    bool draw_start, draw_end;
    if (std::abs(d1.x) + std::abs(d1.y) < 0.5f) draw_start = true;  // the start is inside its pixel's diamond
    else if (non_negative(d1.x) == non_negative(-dx)) draw_start = false;
    else if (non_negative(-d1.y) != non_negative(dy)) draw_start = true;
    else {
        const float y_at_exit = frac(v1.y) + d1.x * dydx;
        draw_start = y_at_exit < 1.0f && y_at_exit > 0.0f;
    }
    if (std::abs(d2.x) + std::abs(d2.y) < 0.5f) draw_end = false;  // the end is inside its pixel's diamond
    else if (non_negative(d2.x) != non_negative(-dx)) draw_end = false;
    else if (non_negative(-d2.y) == non_negative(dy)) draw_end = true;
    else {
        const float y_at_exit = frac(v2.y) + d2.x * dydx;
        draw_end = y_at_exit < 1.0f && y_at_exit > 0.0f;
    }
    LineEnds e;
    const auto along = [dydx](float x_offset) { return glm::vec2(x_offset, x_offset * dydx); };
    if (dx < 0.0f) {  // v1 left of v2: the corners run from v2
        e.swapped = true;
        if ((d1.x <= 0.0f) != draw_start) e.end_offset = along(-d1.x - 0.5f);  // whether the fill alone draws it
        if ((d2.x >= 0.0f) != draw_end) e.start_offset = along(-d2.x - 0.5f);
    } else {
        if ((d1.x > 0.0f) != draw_start) e.start_offset = along(-d1.x + 0.5f);
        if ((d2.x <= 0.0f) != draw_end) e.end_offset = along(-d2.x + 0.5f);
    }
    return e;
}

inline LineEnds y_major_ends(glm::vec2 v1, glm::vec2 v2, glm::vec2 d1, glm::vec2 d2, float dx, float dy) {
    const float dxdy = dx / dy;
    if (d2.x == -0.5f && dx < 0.0f) d2.x = 0.5f;
    bool draw_start, draw_end;
    if (std::abs(d1.x) + std::abs(d1.y) < 0.5f) draw_start = true;
    else if (non_negative(-d1.y) == non_negative(dy)) draw_start = false;
    else if (non_negative(d1.x) != non_negative(-dx)) draw_start = true;
    else {
        const float x_at_exit = frac(v1.x) + d1.y * dxdy;
        draw_start = x_at_exit < 1.0f && x_at_exit > 0.0f;
    }
    if (std::abs(d2.x) + std::abs(d2.y) < 0.5f) draw_end = false;
    else if (non_negative(-d2.y) != non_negative(dy)) draw_end = false;
    else if (non_negative(d2.x) == non_negative(-dx)) draw_end = true;
    else {
        const float x_at_exit = frac(v2.x) + d2.y * dxdy;
        draw_end = x_at_exit < 1.0f && x_at_exit >= 0.0f;
    }
    LineEnds e;
    const auto along = [dxdy](float y_offset) { return glm::vec2(y_offset * dxdy, y_offset); };
    if (dy > 0.0f) {  // v1 above v2: the corners run from v2
        e.swapped = true;
        if ((d1.y >= 0.0f) != draw_start) e.end_offset = along(-d1.y + 0.5f);
        if ((d2.y <= 0.0f) != draw_end) e.start_offset = along(-d2.y + 0.5f);
    } else {
        if ((d1.y < 0.0f) != draw_start) e.start_offset = along(-d1.y - 0.5f);
        if ((d2.y >= 0.0f) != draw_end) e.end_offset = along(-d2.y - 0.5f);
    }
    return e;
}

}  // namespace detail

// The line from v1 to v2 in window coordinates (y up); false when it has no length and draws nothing.
inline bool gl_line_quad(glm::vec2 v1, glm::vec2 v2, GlLineQuad& q) {
    const float dx = v1.x - v2.x, dy = v1.y - v2.y;
    if (dx * dx + dy * dy == 0.0f) return false;
    // Where each end sits in its pixel, from the pixel's centre.
    const glm::vec2 d1{v1.x - std::floor(v1.x) - 0.5f, v1.y - std::floor(v1.y) - 0.5f};
    const glm::vec2 d2{v2.x - std::floor(v2.x) - 0.5f, v2.y - std::floor(v2.y) - 0.5f};
    const bool x_major = std::abs(dx) >= std::abs(dy);
    const detail::LineEnds ends = x_major ? detail::x_major_ends(v1, v2, d1, d2, dx, dy) : detail::y_major_ends(v1, v2, d1, d2, dx, dy);
    const glm::vec2 first = ends.swapped ? v2 : v1, last = ends.swapped ? v1 : v2;
    const auto snap = [](float v, float offset) { return detail::snap_float(v + offset - 0.5f); };  // centres at integers
    const std::int64_t x0 = snap(first.x, ends.start_offset.x), x1 = snap(last.x, ends.end_offset.x);
    const std::int64_t y0 = snap(first.y, ends.start_offset.y), y1 = snap(last.y, ends.end_offset.y);
    constexpr std::int64_t half = 128;  // half a pixel across the minor axis
    if (x_major) {
        q.x = {x0, x1, x1, x0};
        q.y = {y0 - half, y1 - half, y1 + half, y0 + half};
    } else {
        q.x = {x0 - half, x1 - half, x1 + half, x0 + half};
        q.y = {y0, y1, y1, y0};
    }
    // The corners run clockwise (y up). Edge k runs from corner k to k + 1; a centre on an edge is inside when the
    // edge is a left one, or horizontal and run right to left (the top of the parallelogram in llvmpipe's rows).
    for (int k = 0; k < 4; ++k) {
        const int j = (k + 1) % 4;
        const std::int64_t dcdx = q.y[k] - q.y[j], dcdy = q.x[k] - q.x[j];
        std::int64_t bias = 0;
        if (dcdx < 0 || (dcdx == 0 && dcdy > 0)) bias = 1;
        q.a[k] = -dcdx;
        q.b[k] = dcdy;
        q.c[k] = dcdx * q.x[k] - dcdy * q.y[k] + bias;
    }
    const auto [x_lo, x_hi] = std::minmax({q.x[0], q.x[1], q.x[2], q.x[3]});
    const auto [y_lo, y_hi] = std::minmax({q.y[0], q.y[1], q.y[2], q.y[3]});
    q.bounds = {static_cast<int>((x_lo + 255) >> 8), static_cast<int>((y_lo + 255) >> 8), static_cast<int>((x_hi + 255) >> 8),
                static_cast<int>((y_hi + 255) >> 8)};
    return true;
}

namespace detail {
inline std::int64_t floor_div(std::int64_t n, std::int64_t d) {  // d > 0
    return n >= 0 ? n / d : -((-n + d - 1) / d);
}
}  // namespace detail

// Calls plot(x, y) for each pixel of the line inside rect, both y up, row by row: each row's run solves the four
// half-planes for x, so a long line costs its pixels, not its bounding box.
template <class Plot>
void rasterize_gl_line(const GlLineQuad& q, const PixelRect& rect, Plot&& plot) {
    const int x_begin = std::max(q.bounds.x0, rect.x0), x_end = std::min(q.bounds.x1, rect.x1);
    const int y_begin = std::max(q.bounds.y0, rect.y0), y_end = std::min(q.bounds.y1, rect.y1);
    for (int y = y_begin; y < y_end; ++y) {
        std::int64_t lo = x_begin, hi = x_end;  // [lo, hi)
        const std::int64_t py = std::int64_t{y} * 256;
        for (int k = 0; k < 4 && lo < hi; ++k) {
            const std::int64_t rest = q.b[k] * py + q.c[k];  // inside: 256 a x + rest > 0
            if (q.a[k] == 0) {
                if (rest <= 0) hi = lo;
            } else if (q.a[k] > 0) {
                lo = std::max(lo, detail::floor_div(-rest, 256 * q.a[k]) + 1);
            } else {
                hi = std::min(hi, -detail::floor_div(-rest, -256 * q.a[k]));  // x < rest / (256 |a|): up to its ceiling
            }
        }
        for (std::int64_t x = lo; x < hi; ++x) plot(static_cast<int>(x), y);
    }
}

}  // namespace raster
