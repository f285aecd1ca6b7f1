#include "raster/bresenham.h"

#include "raster/bresenham_octant.h"
#include "raster/error.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace raster {

void bresenham_first_octant(const glm::ivec2& p0, const glm::ivec2& p1, LineDiscrete& line, int octant) {
    const int dx = p1.x - p0.x, dy = p1.y - p0.y;
    int e = -dx;
    const int m = 2 * dy;
    int y = p0.y;
    for (int x = p0.x; x <= p1.x; ++x) {
        line.push_back(symmetry_octant_inverse({x, y}, octant));
        e += m;
        if (e >= 0) {
            ++y;
            e -= 2 * dx;
        }
    }
}

static void check_classic_range(const glm::ivec2& p) {
    if (std::abs(p.x) > kMaxClassicCoordinate || std::abs(p.y) > kMaxClassicCoordinate)
        throw ContractError("point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                            ") outside the classic coordinate range +-" + std::to_string(kMaxClassicCoordinate));
}

void bresenham(const glm::ivec2& p0, const glm::ivec2& p1, LineDiscrete& line) {
    check_classic_range(p0);
    check_classic_range(p1);
    const int octant = octant_number(p0, p1);
    bresenham_first_octant(symmetry_octant(p0, octant), symmetry_octant(p1, octant), line, octant);
}

BresenhamWalk::BresenhamWalk(const glm::ivec2& p0, const glm::ivec2& p1) {
    check_classic_range(p0);
    check_classic_range(p1);
    octant_ = octant_number(p0, p1);
    p0_first_octant_ = symmetry_octant(p0, octant_);
    const glm::ivec2 p1_first_octant = symmetry_octant(p1, octant_);
    dx_ = std::int64_t{p1_first_octant.x} - p0_first_octant_.x;
    dy_ = std::int64_t{p1_first_octant.y} - p0_first_octant_.y;
}

glm::ivec2 BresenhamWalk::pixel(std::int64_t k) const {
    const std::int64_t y_steps = dx_ == 0 ? 0 : (2 * dy_ * k + dx_) / (2 * dx_);  // both operands >= 0: '/' is floor
    return symmetry_octant_inverse({p0_first_octant_.x + static_cast<int>(k), p0_first_octant_.y + static_cast<int>(y_steps)},
                                   octant_);
}

// Steps k in [0, n) where lo <= f(k) <= hi, for f monotone (either way) on [0, n).
template <class F>
static IndexRange monotone_range(F f, std::int64_t n, int lo, int hi) {
    auto first_where = [n](auto pred) {
        std::int64_t a = 0, b = n;
        while (a < b) {
            const std::int64_t mid = a + (b - a) / 2;
            if (pred(mid)) b = mid; else a = mid + 1;
        }
        return a;
    };
    IndexRange r;
    if (f(n - 1) >= f(0)) {
        r.begin = first_where([&](std::int64_t k) { return f(k) >= lo; });
        r.end = first_where([&](std::int64_t k) { return f(k) > hi; });
    } else {
        r.begin = first_where([&](std::int64_t k) { return f(k) <= hi; });
        r.end = first_where([&](std::int64_t k) { return f(k) < lo; });
    }
    r.end = std::max(r.begin, r.end);
    return r;
}

IndexRange BresenhamWalk::range_in_rows(int y_lo, int y_hi) const {
    return monotone_range([this](std::int64_t k) { return pixel(k).y; }, size(), y_lo, y_hi);
}

IndexRange BresenhamWalk::range_inside(int x_lo, int x_hi, int y_lo, int y_hi) const {
    const IndexRange in_x = monotone_range([this](std::int64_t k) { return pixel(k).x; }, size(), x_lo, x_hi);
    const IndexRange in_y = range_in_rows(y_lo, y_hi);
    IndexRange r{std::max(in_x.begin, in_y.begin), std::min(in_x.end, in_y.end)};
    r.end = std::max(r.begin, r.end);
    return r;
}

}  // namespace raster
