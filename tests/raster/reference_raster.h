// Brute-force reference versions of the classic algorithms, written from docs/conventions.md alone (no raster/ code),
// so that the tests compare raster/ against an independent reading of the rules: the e/m loop of Bresenham, the octant
// table, the line weights, the scanline table (full edge traces) and the painting of lines and triangles.
#pragma once

#include <glm/vec2.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <vector>

namespace reference {

// Octant of p0 -> p1, y down, exactly the table of docs/conventions.md.
inline int octant_of(const glm::ivec2& p0, const glm::ivec2& p1) {
    const std::int64_t dx = std::int64_t{p1.x} - p0.x, dy = std::int64_t{p1.y} - p0.y;
    if (dy >= 0) {
        if (dx >= 0) return dx >= dy ? 0 : 1;
        return -dx >= dy ? 3 : 2;
    }
    if (dx >= 0) return dx >= -dy ? 7 : 6;
    return -dx >= -dy ? 4 : 5;
}

// The symmetries as 2x2 integer matrices {a, b, c, d}: (x, y) -> (a x + b y, c x + d y).
// Forward: 0:(x,y) 1:(y,x) 2:(y,-x) 3:(-x,y) 4:(-x,-y) 5:(-y,-x) 6:(-y,x) 7:(x,-y).
inline constexpr std::array<std::array<int, 4>, 8> kToFirstOctant = {{
    {1, 0, 0, 1}, {0, 1, 1, 0}, {0, 1, -1, 0}, {-1, 0, 0, 1}, {-1, 0, 0, -1}, {0, -1, -1, 0}, {0, -1, 1, 0}, {1, 0, 0, -1},
}};
// Inverse: the same except 2:(-y,x) and 6:(y,-x).
inline constexpr std::array<std::array<int, 4>, 8> kFromFirstOctant = {{
    {1, 0, 0, 1}, {0, 1, 1, 0}, {0, -1, 1, 0}, {-1, 0, 0, 1}, {-1, 0, 0, -1}, {0, -1, -1, 0}, {0, 1, -1, 0}, {1, 0, 0, -1},
}};

inline glm::ivec2 apply(const std::array<int, 4>& m, std::int64_t x, std::int64_t y) {
    return {static_cast<int>(m[0] * x + m[1] * y), static_cast<int>(m[2] * x + m[3] * y)};
}
inline glm::ivec2 to_first_octant(const glm::ivec2& p, int octant) { return apply(kToFirstOctant[octant], p.x, p.y); }
inline glm::ivec2 from_first_octant(const glm::ivec2& p, int octant) { return apply(kFromFirstOctant[octant], p.x, p.y); }

// The handout's first-octant loop, simulated step by step: e = -dx, m = 2 dy; emit, e += m, if e >= 0 step y.
inline std::vector<glm::ivec2> line(const glm::ivec2& p0, const glm::ivec2& p1) {
    const int octant = octant_of(p0, p1);
    const glm::ivec2 a = to_first_octant(p0, octant), b = to_first_octant(p1, octant);
    const std::int64_t dx = std::int64_t{b.x} - a.x, dy = std::int64_t{b.y} - a.y;
    std::int64_t e = -dx;
    const std::int64_t m = 2 * dy;
    std::int64_t y = a.y;
    std::vector<glm::ivec2> pixels;
    pixels.reserve(static_cast<std::size_t>(dx + 1));
    for (std::int64_t x = a.x; x <= b.x; ++x) {
        pixels.push_back(from_first_octant({static_cast<int>(x), static_cast<int>(y)}, octant));
        e += m;
        if (e >= 0) {
            ++y;
            e -= 2 * dx;
        }
    }
    return pixels;
}

// Pixel k of the same loop without walking it: after k steps y has moved round-half-up(k dy / dx) times, i.e.
// floor((2 dy k + dx) / (2 dx)). Checked against line() on short lines, used on lines too long to list.
struct ClosedFormLine {
    int octant;
    glm::ivec2 a;  // p0 in the first octant
    std::int64_t dx, dy;

    ClosedFormLine(const glm::ivec2& p0, const glm::ivec2& p1)
        : octant(octant_of(p0, p1)), a(to_first_octant(p0, octant)) {
        const glm::ivec2 b = to_first_octant(p1, octant);
        dx = std::int64_t{b.x} - a.x;
        dy = std::int64_t{b.y} - a.y;
    }
    std::int64_t size() const { return dx + 1; }
    glm::ivec2 pixel(std::int64_t k) const {
        const std::int64_t steps = dx == 0 ? 0 : (2 * dy * k + dx) / (2 * dx);
        return apply(kFromFirstOctant[octant], a.x + k, a.y + steps);
    }
};

// alpha_k = |p_k - p_0| / |p_last - p_0| in float, the handout's formula; 0 for a one-pixel line.
inline float alpha(const glm::ivec2& first, const glm::ivec2& last, const glm::ivec2& p) {
    const float lx = static_cast<float>(last.x) - static_cast<float>(first.x);
    const float ly = static_cast<float>(last.y) - static_cast<float>(first.y);
    const float length = std::sqrt(lx * lx + ly * ly);
    if (length == 0.0f) return 0.0f;
    const float px = static_cast<float>(p.x) - static_cast<float>(first.x);
    const float py = static_cast<float>(p.y) - static_cast<float>(first.y);
    return std::sqrt(px * px + py * py) / length;
}

template <class T>
T blend(const T& a, const T& b, float t) {
    return (1.0f - t) * a + t * b;
}

template <class T>
struct RowEnds {
    glm::ivec2 left, right;
    T left_value, right_value;
};

// The scanline table by brute force: every pixel of the three edges, in trace order, competes for its row's ends;
// only a strictly further pixel replaces an end.
template <class T>
std::map<int, RowEnds<T>> scanline(const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const T& v0, const T& v1,
                                   const T& v2) {
    std::map<int, RowEnds<T>> rows;
    const std::array<glm::ivec2, 3> p = {p0, p1, p2};
    const std::array<T, 3> v = {v0, v1, v2};
    for (int edge = 0; edge < 3; ++edge) {
        const glm::ivec2 a = p[edge], b = p[(edge + 1) % 3];
        const std::vector<glm::ivec2> pixels = line(a, b);
        for (const glm::ivec2& q : pixels) {
            const T value = blend(v[edge], v[(edge + 1) % 3], alpha(pixels.front(), pixels.back(), q));
            auto [it, inserted] = rows.try_emplace(q.y, RowEnds<T>{q, q, value, value});
            if (inserted) continue;
            if (q.x < it->second.left.x) it->second.left = q, it->second.left_value = value;
            if (q.x > it->second.right.x) it->second.right = q, it->second.right_value = value;
        }
    }
    return rows;
}

// Calls plot(p, value) for every pixel of the filled triangle, row by row from left to right.
template <class T, class Plot>
void for_each_triangle_pixel(const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const T& v0, const T& v1,
                             const T& v2, Plot plot) {
    for (const auto& [y, ends] : scanline(p0, p1, p2, v0, v1, v2))
        for (int x = ends.left.x; x <= ends.right.x; ++x)
            plot(glm::ivec2{x, y}, blend(ends.left_value, ends.right_value, alpha(ends.left, ends.right, {x, y})));
}

template <class T, class Plot>
void for_each_line_pixel(const glm::ivec2& p0, const glm::ivec2& p1, const T& v0, const T& v1, Plot plot) {
    const std::vector<glm::ivec2> pixels = line(p0, p1);
    for (const glm::ivec2& q : pixels) plot(q, blend(v0, v1, alpha(pixels.front(), pixels.back(), q)));
}

// docs/conventions.md, "Classic depth": drawn when z is in [-1, 1] and z < zbuffer; the z-buffer starts at +1.
inline bool depth_passes(float z, float stored) { return z >= -1.0f && z <= 1.0f && z < stored; }

}  // namespace reference
