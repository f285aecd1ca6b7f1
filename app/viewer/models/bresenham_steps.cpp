#include "app/viewer/models/bresenham_steps.h"

#include "raster/bresenham.h"
#include "raster/bresenham_octant.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace app::viewer {
namespace {

// How a first-octant point (x, y) is written in terms of the original one, found by applying the map to the unit
// vectors: the text then cannot drift from raster's switch statements.
std::string map_text(glm::ivec2 (*map)(const glm::ivec2&, int), int octant) {
    auto coordinate = [&](int axis) {
        const glm::ivec2 from_x = map({1, 0}, octant), from_y = map({0, 1}, octant);
        const int a = from_x[axis], b = from_y[axis];
        if (a != 0) return std::string(a > 0 ? "x" : "-x");
        return std::string(b > 0 ? "y" : "-y");
    };
    return "(x, y) -> (" + coordinate(0) + ", " + coordinate(1) + ")";
}

}  // namespace

BresenhamTrace trace_bresenham(const glm::ivec2& p0, const glm::ivec2& p1) {
    // The same range check as raster::bresenham, so that both fail on the same input.
    for (const glm::ivec2& p : {p0, p1})
        if (std::abs(p.x) > raster::kMaxClassicCoordinate || std::abs(p.y) > raster::kMaxClassicCoordinate)
            throw std::invalid_argument("point outside the classic coordinate range");
    BresenhamTrace t;
    t.p0 = p0;
    t.p1 = p1;
    t.octant = raster::octant_number(p0, p1);
    t.p0_first_octant = raster::symmetry_octant(p0, t.octant);
    t.p1_first_octant = raster::symmetry_octant(p1, t.octant);
    t.dx = t.p1_first_octant.x - t.p0_first_octant.x;
    t.dy = t.p1_first_octant.y - t.p0_first_octant.y;
    if (t.dx + 1 > kMaxBresenhamSteps)
        throw std::invalid_argument("line of " + std::to_string(t.dx + 1) + " pixels, the step view takes at most " +
                                    std::to_string(kMaxBresenhamSteps));
    t.m = 2 * t.dy;
    t.e_initial = -t.dx;
    t.steps.reserve(static_cast<std::size_t>(t.dx) + 1);
    int e = t.e_initial;
    int y = t.p0_first_octant.y;
    for (int x = t.p0_first_octant.x; x <= t.p1_first_octant.x; ++x) {
        BresenhamStep s;
        s.first_octant = {x, y};
        s.pixel = raster::symmetry_octant_inverse(s.first_octant, t.octant);
        s.e_before = e;
        e += t.m;
        s.e_plus_m = e;
        s.y_steps = e >= 0;
        if (s.y_steps) {
            ++y;
            e -= 2 * t.dx;
        }
        s.e_after = e;
        t.steps.push_back(s);
    }
    return t;
}

RawFirstOctantTrace trace_without_symmetry(const glm::ivec2& p0, const glm::ivec2& p1) {
    const BresenhamTrace line = trace_bresenham(p0, p1);  // the range checks, and the pixels it should draw
    RawFirstOctantTrace raw;
    const int dx = p1.x - p0.x, dy = p1.y - p0.y, m = 2 * dy;
    int e = -dx, y = p0.y;
    for (int x = p0.x; x <= p1.x; ++x) {
        BresenhamStep s;
        s.first_octant = s.pixel = {x, y};
        s.e_before = e;
        e += m;
        s.e_plus_m = e;
        s.y_steps = e >= 0;
        if (s.y_steps) {
            ++y;
            e -= 2 * dx;
        }
        s.e_after = e;
        raw.steps.push_back(s);
    }
    auto drawn_by = [](const std::vector<BresenhamStep>& steps, const glm::ivec2& p) {
        return std::any_of(steps.begin(), steps.end(), [&](const BresenhamStep& s) { return s.pixel == p; });
    };
    for (const BresenhamStep& s : raw.steps)
        if (!drawn_by(line.steps, s.pixel)) raw.wrong.push_back(s.pixel);
    for (const BresenhamStep& s : line.steps)
        if (!drawn_by(raw.steps, s.pixel)) raw.missing.push_back(s.pixel);
    return raw;
}

std::string symmetry_text(int octant) { return map_text(raster::symmetry_octant, octant); }
std::string inverse_symmetry_text(int octant) { return map_text(raster::symmetry_octant_inverse, octant); }

}  // namespace app::viewer
