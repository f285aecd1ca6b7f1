// The handout's scanline table of a triangle: trace the edges p0->p1, p1->p2, p2->p0 with Bresenham, each edge pixel
// carrying (1 - alpha) a + alpha b of its edge's end values, and keep per row y the leftmost and the rightmost pixel.
// A candidate replaces an end only when strictly further out, so ties keep the first pixel traced
// (docs/conventions.md, "Scanline ends").
// T is any value with T * float and T + T: float, Color, any GLM vector.
#pragma once

#include "raster/bresenham.h"
#include "raster/line_interpolation.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace raster {

template <class T>
struct ScanlineEnd {
    glm::ivec2 coordinate;
    T parameter;
};

template <class T>
struct ScanlineRow {
    int y = 0;
    ScanlineEnd<T> left, right;
};

template <class T>
class TriangleScanline {
public:
    // Only rows in [y_lo, y_hi] are kept: a triangle far larger than the image costs what its visible rows cost.
    TriangleScanline(const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const T& param0, const T& param1,
                     const T& param2, int y_lo = std::numeric_limits<int>::min(), int y_hi = std::numeric_limits<int>::max()) {
        const int top = std::max(y_lo, std::min({p0.y, p1.y, p2.y}));
        const int bottom = std::min(y_hi, std::max({p0.y, p1.y, p2.y}));
        if (top > bottom) return;
        first_y_ = top;
        rows_.resize(static_cast<std::size_t>(bottom - top + 1));
        seen_.assign(rows_.size(), false);
        const std::array<glm::ivec2, 3> p = {p0, p1, p2};
        const std::array<const T*, 3> param = {&param0, &param1, &param2};
        for (int edge = 0; edge < 3; ++edge)
            trace_edge(p[edge], p[(edge + 1) % 3], *param[edge], *param[(edge + 1) % 3], top, bottom);
    }

    auto begin() const { return rows_.begin(); }
    auto end() const { return rows_.end(); }
    std::size_t size() const { return rows_.size(); }
    bool empty() const { return rows_.empty(); }
    const ScanlineRow<T>& operator[](std::size_t i) const { return rows_[i]; }

private:
    void trace_edge(const glm::ivec2& a, const glm::ivec2& b, const T& value_a, const T& value_b, int top, int bottom) {
        const BresenhamWalk walk(a, b);
        const LineAlpha alpha(walk.front(), walk.back());
        auto visit = [&](std::int64_t k) {
            const glm::ivec2 q = walk.pixel(k);
            add({q, interpolate(value_a, value_b, alpha(q))});
        };
        const IndexRange visible = walk.range_in_rows(top, bottom);
        // Only the first and the last pixel of an edge's run in a row can be an end of that row; a long, flat edge
        // therefore visits two pixels per row, found by bisection, instead of its whole run.
        const bool long_runs = visible.end - visible.begin > 4 * static_cast<std::int64_t>(bottom - top + 1) + 64;
        if (!long_runs) {
            for (std::int64_t k = visible.begin; k < visible.end; ++k) visit(k);
            return;
        }
        const int y_first = walk.pixel(visible.begin).y, y_last = walk.pixel(visible.end - 1).y;
        const int step = y_last >= y_first ? 1 : -1;
        for (int y = y_first;; y += step) {
            const IndexRange run = walk.range_in_rows(y, y);
            if (!run.empty()) {
                visit(run.begin);
                if (run.end - 1 != run.begin) visit(run.end - 1);
            }
            if (y == y_last) break;
        }
    }

    void add(const ScanlineEnd<T>& candidate) {
        const std::size_t i = static_cast<std::size_t>(candidate.coordinate.y - first_y_);
        ScanlineRow<T>& row = rows_[i];
        if (!seen_[i]) {
            row = {candidate.coordinate.y, candidate, candidate};
            seen_[i] = true;
            return;
        }
        if (candidate.coordinate.x < row.left.coordinate.x) row.left = candidate;
        if (candidate.coordinate.x > row.right.coordinate.x) row.right = candidate;
    }

    int first_y_ = 0;
    std::vector<ScanlineRow<T>> rows_;
    std::vector<bool> seen_;
};

// Deduces T from the vertex values, as the handout's factory does.
template <class T>
TriangleScanline<T> triangle_scanline_factory(const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const T& param0,
                                              const T& param1, const T& param2) {
    return TriangleScanline<T>(p0, p1, p2, param0, param1, param2);
}

}  // namespace raster
