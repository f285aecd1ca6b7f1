// The handout's `std::cout << line`, `std::cout << interpolation` and `std::cout << scanline` (§3, §3.4, §4.1). They
// live in app/ because raster/ does no I/O, and in namespace raster so that argument-dependent lookup finds them for
// raster's types, as the handout's code finds its own. --trace prints through them.
#pragma once

#include "raster/line_discrete.h"
#include "raster/line_interpolation.h"
#include "raster/triangle_scanline.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <ostream>

namespace raster {

namespace print {
inline void value(std::ostream& out, const glm::ivec2& p) { out << '(' << p.x << ',' << p.y << ')'; }
inline void value(std::ostream& out, float v) { out << v; }
inline void value(std::ostream& out, const glm::vec3& c) { out << '(' << c.r << ',' << c.g << ',' << c.b << ')'; }
// A colour with its depth, as the depth-tested primitives interpolate them together.
inline void value(std::ostream& out, const glm::vec4& v) { out << '(' << v.r << ',' << v.g << ',' << v.b << ") z=" << v.w; }
}  // namespace print

// "(5,5) (6,6) ... (12,9)": the pixels in order, first pixel first.
inline std::ostream& operator<<(std::ostream& out, const LineDiscrete& line) {
    for (std::size_t k = 0; k < line.size(); ++k) {
        if (k > 0) out << ' ';
        print::value(out, line[k]);
    }
    return out;
}

// "0 0.14 ... 1": alpha_k for each pixel.
inline std::ostream& operator<<(std::ostream& out, const LineInterpolationParameter& alpha) {
    for (std::size_t k = 0; k < alpha.size(); ++k) out << (k > 0 ? " " : "") << alpha[k];
    return out;
}

// "  y=12  left (5,12) 0.4  right (15,12) 0": one scanline row, its left and right end with their values.
template <class T>
std::ostream& operator<<(std::ostream& out, const ScanlineRow<T>& row) {
    out << "  y=" << row.y << "  left ";
    print::value(out, row.left.coordinate);
    out << ' ';
    print::value(out, row.left.parameter);
    out << "  right ";
    print::value(out, row.right.coordinate);
    out << ' ';
    print::value(out, row.right.parameter);
    return out;
}

// The table, one row per line, in increasing y.
template <class T>
std::ostream& operator<<(std::ostream& out, const TriangleScanline<T>& scanline) {
    for (const ScanlineRow<T>& row : scanline) out << row << '\n';
    return out;
}

}  // namespace raster
