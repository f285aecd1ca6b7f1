// The handout's eight octants, and the symmetry that maps each onto the first (0 <= dy <= dx), y down.
// Rules of docs/conventions.md, "Bresenham lines".
#pragma once

#include <glm/vec2.hpp>

namespace raster {

inline int octant_number(const glm::ivec2& p0, const glm::ivec2& p1) {
    const int dx = p1.x - p0.x, dy = p1.y - p0.y;
    if (dy >= 0) return dx >= 0 ? (dx >= dy ? 0 : 1) : (-dx >= dy ? 3 : 2);
    return dx >= 0 ? (dx >= -dy ? 7 : 6) : (-dx >= -dy ? 4 : 5);
}

// Maps a point of octant `octant` into the first octant.
inline glm::ivec2 symmetry_octant(const glm::ivec2& p, int octant) {
    switch (octant) {
        case 1: return {p.y, p.x};
        case 2: return {p.y, -p.x};
        case 3: return {-p.x, p.y};
        case 4: return {-p.x, -p.y};
        case 5: return {-p.y, -p.x};
        case 6: return {-p.y, p.x};
        case 7: return {p.x, -p.y};
        default: return p;
    }
}

// Maps a first-octant point back into octant `octant`: the same maps except 2 and 6, which are each other's inverse.
inline glm::ivec2 symmetry_octant_inverse(const glm::ivec2& p, int octant) {
    switch (octant) {
        case 2: return {-p.y, p.x};
        case 6: return {p.y, -p.x};
        default: return symmetry_octant(p, octant);
    }
}

}  // namespace raster
