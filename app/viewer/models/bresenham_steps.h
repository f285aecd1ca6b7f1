// Bresenham's line as a list of steps, for the step-by-step view: each step is one turn of the handout's first-octant
// loop (emit (x, y); e += m; if e >= 0 then y += 1, e -= 2 dx), with the pixel both in the first octant and mapped back
// to the line's own octant. Pure data, no UI: tests check it against raster::bresenham.
#pragma once

#include <glm/vec2.hpp>

#include <string>
#include <vector>

namespace app::viewer {

struct BresenhamStep {
    glm::ivec2 first_octant;   // (x, y) the loop emits, in the first octant
    glm::ivec2 pixel;          // the same pixel mapped back by the inverse symmetry: the one drawn
    int e_before = 0;          // error term when the pixel is emitted
    int e_plus_m = 0;          // after e += m, the value the test e >= 0 looks at
    bool y_steps = false;      // e + m >= 0: y += 1 and e -= 2 dx
    int e_after = 0;           // error term at the end of the step (the next step's e_before)
};

struct BresenhamTrace {
    glm::ivec2 p0{0}, p1{0};
    int octant = 0;
    glm::ivec2 p0_first_octant{0}, p1_first_octant{0};  // symmetry_octant(p, octant)
    int dx = 0, dy = 0;        // first-octant differences: 0 <= dy <= dx
    int m = 0;                 // 2 dy
    int e_initial = 0;         // -dx
    std::vector<BresenhamStep> steps;  // dx + 1 of them, the first at p0 and the last at p1
};

// Longest line the step model accepts: one step is stored per pixel, and the step view draws them all.
inline constexpr int kMaxBresenhamSteps = 1 << 16;

// Throws std::invalid_argument when the line has more than kMaxBresenhamSteps pixels.
BresenhamTrace trace_bresenham(const glm::ivec2& p0, const glm::ivec2& p1);

// The handout's question 13: the first-octant loop run on p0 and p1 as they are, with no symmetry. Outside the first
// octant it goes wrong: x never runs backwards (dx < 0 draws nothing), y never steps up (dy < 0 gives a flat line),
// and y steps at most once per x (a steep line falls short of p1).
struct RawFirstOctantTrace {
    std::vector<BresenhamStep> steps;  // pixel == first_octant: nothing is mapped back
    std::vector<glm::ivec2> wrong;     // pixels it draws that the line does not have, in loop order
    std::vector<glm::ivec2> missing;   // pixels of the line it does not draw, in line order
};

// Throws std::invalid_argument as trace_bresenham does.
RawFirstOctantTrace trace_without_symmetry(const glm::ivec2& p0, const glm::ivec2& p1);

// The symmetry that maps octant `octant` onto the first one, and its inverse, as text: "(x, y) -> (y, -x)".
std::string symmetry_text(int octant);
std::string inverse_symmetry_text(int octant);

}  // namespace app::viewer
