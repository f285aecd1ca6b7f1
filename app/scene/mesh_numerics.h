// Float-range helpers shared by the mesh operations that sum, bake and fit in double: models arrive with coordinates
// from 1e-40 to 3e38 (the bad/ corpus), where float cross products overflow or vanish.
#pragma once

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <limits>

namespace app::mesh_numerics {

inline bool is_finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

inline glm::dvec3 to_double(const glm::vec3& p) { return glm::dvec3(p); }

// double -> float without undefined behaviour for values beyond the float range (they become +-inf).
inline float to_float(double d) {
    constexpr double kMax = std::numeric_limits<float>::max();
    if (d > kMax) return std::numeric_limits<float>::infinity();
    if (d < -kMax) return -std::numeric_limits<float>::infinity();
    return static_cast<float>(d);
}
inline glm::vec3 to_float(const glm::dvec3& d) { return {to_float(d.x), to_float(d.y), to_float(d.z)}; }

// Normals by the inverse transpose of the linear part, written with the cofactor matrix (cofactor = det * M^-T) so
// that a singular matrix still gives a direction; the sign of det keeps it pointing the same way as M^-T.
struct NormalTransform {
    glm::dmat3 cofactor;
    double sign;
    explicit NormalTransform(const glm::mat4& m) {
        const glm::dvec3 a(m[0]), b(m[1]), c(m[2]);
        cofactor = glm::dmat3(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b));
        sign = glm::dot(a, glm::cross(b, c)) < 0.0 ? -1.0 : 1.0;
    }
    glm::vec3 operator()(const glm::vec3& n) const {
        const glm::dvec3 t = sign * (cofactor * glm::dvec3(n));
        const double len = glm::length(t);
        return len > 0.0 && std::isfinite(len) ? glm::vec3(t / len) : n;
    }
};

inline double determinant3(const glm::mat4& m) {
    const glm::dvec3 a(m[0]), b(m[1]), c(m[2]);
    return glm::dot(a, glm::cross(b, c));
}

}  // namespace app::mesh_numerics
