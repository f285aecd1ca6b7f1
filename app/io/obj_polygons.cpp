// Ear clipping in double: the projected corners' cross products decide convexity, and float loses them for large
// or tiny coordinates.
#include "app/io/obj_polygons.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace app {

namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Inclusive of the edges: a vertex lying on a candidate diagonal must block that ear.
bool in_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return cross2(b - a, p - a) >= 0.0 && cross2(c - b, p - b) >= 0.0 && cross2(a - c, p - c) >= 0.0;
}

}  // namespace

std::vector<glm::uvec3> triangulate_polygon(std::span<const glm::vec3> polygon) {
    const std::size_t n = polygon.size();
    std::vector<glm::uvec3> out;
    if (n < 3) return out;
    out.reserve(n - 2);
    if (n == 3) {
        out.push_back({0u, 1u, 2u});
        return out;
    }
    // Newell's normal: robust for non-planar and concave polygons, and it points along the winding.
    glm::dvec3 normal(0.0);
    const glm::dvec3 origin = glm::dvec3(polygon[0]);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 a = glm::dvec3(polygon[i]) - origin, b = glm::dvec3(polygon[(i + 1) % n]) - origin;
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    std::vector<std::uint32_t> remaining(n);
    for (std::size_t i = 0; i < n; ++i) remaining[i] = static_cast<std::uint32_t>(i);
    const double normal_length = glm::length(normal);
    if (normal_length > 0.0 && std::isfinite(normal_length)) {
        // A right-handed basis (u, w) of the plane with u x w = normal: the polygon is counter-clockwise in it.
        const glm::dvec3 nz = normal / normal_length;
        const glm::dvec3 helper = std::abs(nz.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        const glm::dvec3 u = glm::normalize(glm::cross(helper, nz));
        const glm::dvec3 w = glm::cross(nz, u);
        std::vector<glm::dvec2> flat(n);
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec3 p = glm::dvec3(polygon[i]) - origin;
            flat[i] = {glm::dot(p, u), glm::dot(p, w)};
        }
        // Walk round the polygon cutting ears; a full lap without one means the rest is degenerate.
        std::size_t k = 0, misses = 0;
        while (remaining.size() > 3 && misses < remaining.size()) {
            const std::size_t m = remaining.size();
            const std::uint32_t prev = remaining[(k + m - 1) % m], cur = remaining[k % m], next = remaining[(k + 1) % m];
            const glm::dvec2 &a = flat[prev], &b = flat[cur], &c = flat[next];
            bool ear = cross2(b - a, c - b) > 0.0;
            for (std::size_t r = 0; ear && r < m; ++r) {
                const std::uint32_t q = remaining[r];
                if (q == prev || q == cur || q == next) continue;
                const glm::dvec2& p = flat[q];
                if (p == a || p == b || p == c) continue;  // a repeated corner touches the ear without crossing it
                ear = !in_triangle(p, a, b, c);
            }
            if (ear) {
                out.push_back({prev, cur, next});
                remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(k % m));
                k = k % m == 0 ? 0 : (k % m) - 1;  // re-examine the previous corner, which just changed
                misses = 0;
            } else {
                k = (k + 1) % m;
                ++misses;
            }
        }
    }
    for (std::size_t i = 1; i + 1 < remaining.size(); ++i) out.push_back({remaining[0], remaining[i], remaining[i + 1]});
    return out;
}

}  // namespace app
