// OBJ faces with more than three corners, as triangles.
#pragma once

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace app {

// Triangulates one polygon (n >= 3 corners) by ear clipping in its best-fit plane (Newell's normal), so concave
// polygons come out right; the triangles keep the polygon's winding. Degenerate input (collinear or repeated
// corners) still gives n - 2 triangles, from a fan over what ear clipping could not cut. Indices into `polygon`.
std::vector<glm::uvec3> triangulate_polygon(std::span<const glm::vec3> polygon);

}  // namespace app
