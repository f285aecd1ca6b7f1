// Bresenham's discrete line, the handout's way: the first-octant loop plus the octant symmetries.
// A line starts at p0 and ends at p1, is 8-connected, and depends on its direction (docs/conventions.md,
// "Bresenham lines").
#pragma once

#include "raster/line_discrete.h"

#include <cstdint>
#include <glm/vec2.hpp>

namespace raster {

// p0 and p1 are already in the first octant; each pixel is mapped back to `octant` as it is stored.
void bresenham_first_octant(const glm::ivec2& p0, const glm::ivec2& p1, LineDiscrete& line, int octant);
void bresenham(const glm::ivec2& p0, const glm::ivec2& p1, LineDiscrete& line);

struct IndexRange {
    std::int64_t begin = 0, end = 0;
    bool empty() const { return end <= begin; }
};

// The same pixels as bresenham(), with random access: after k steps of the first-octant loop the error term has
// crossed zero floor((2 dy k + dx) / (2 dx)) times, so pixel k needs no walk. Clipped drawing uses it to visit only
// the pixels inside the image, whatever the length of the line.
class BresenhamWalk {
public:
    BresenhamWalk(const glm::ivec2& p0, const glm::ivec2& p1);

    std::int64_t size() const { return dx_ + 1; }
    int octant() const { return octant_; }
    glm::ivec2 pixel(std::int64_t k) const;
    glm::ivec2 front() const { return pixel(0); }
    glm::ivec2 back() const { return pixel(dx_); }

    // Steps k whose pixel has x in [x_lo, x_hi] and y in [y_lo, y_hi]: one interval, since both coordinates are
    // monotone along the line.
    IndexRange range_inside(int x_lo, int x_hi, int y_lo, int y_hi) const;
    IndexRange range_in_rows(int y_lo, int y_hi) const;

private:
    glm::ivec2 p0_first_octant_;
    std::int64_t dx_ = 0, dy_ = 0;
    int octant_ = 0;
};

// Classic coordinates stay well inside int: their differences and the doubled error terms must not overflow.
inline constexpr int kMaxClassicCoordinate = 1 << 28;

}  // namespace raster
