#include "app/render/trace.h"

#include "app/render/handout_print.h"
#include "raster/bresenham.h"
#include "raster/line_interpolation.h"
#include "raster/triangle_scanline.h"

#include <glm/vec4.hpp>

#include <ostream>

namespace app {
namespace {

std::ostream& operator<<(std::ostream& out, const glm::ivec2& p) { return out << '(' << p.x << ',' << p.y << ')'; }
std::ostream& operator<<(std::ostream& out, const glm::vec3& c) { return out << '(' << c.r << ',' << c.g << ',' << c.b << ')'; }

void trace_line(std::ostream& out, const char* label, const glm::ivec2& p0, const glm::ivec2& p1) {
    raster::LineDiscrete line;
    raster::bresenham(p0, p1, line);
    const raster::LineInterpolationParameter alpha(line);
    out << label << ' ' << p0 << " -> " << p1 << ": octant " << raster::BresenhamWalk(p0, p1).octant() << ", " << line.size()
        << " pixels\n";
    for (std::size_t k = 0; k < line.size(); ++k) out << "  " << k << ' ' << line[k] << " alpha=" << alpha[k] << '\n';
}

// A line draw's pixels with the colour and depth each one gets, (1 - alpha) v0 + alpha v1 as raster's draw_line
// computes them; a uniform colour is the colour itself.
void trace_line(std::ostream& out, const LineDraw& d) {
    raster::LineDiscrete line;
    raster::bresenham(d.p0, d.p1, line);
    const raster::LineInterpolationParameter alpha(line);
    out << "line " << d.p0 << " -> " << d.p1 << ": octant " << raster::BresenhamWalk(d.p0, d.p1).octant() << ", " << line.size()
        << " pixels\n";
    for (std::size_t k = 0; k < line.size(); ++k) {
        out << "  " << k << ' ' << line[k] << " alpha=" << alpha[k];
        if (d.z) {
            const glm::vec4 v = raster::interpolate(glm::vec4(d.c0, (*d.z)[0]), glm::vec4(d.c1, (*d.z)[1]), alpha[k]);
            out << " c=" << glm::vec3(v) << " z=" << v.w;
        } else {
            out << " c=" << (d.c0 == d.c1 ? d.c0 : raster::interpolate(d.c0, d.c1, alpha[k]));
        }
        out << '\n';
    }
}

template <class T>
void trace_scanline(std::ostream& out, const std::array<glm::ivec2, 3>& p, const T& v0, const T& v1, const T& v2) {
    const auto scanline = raster::triangle_scanline_factory(p[0], p[1], p[2], v0, v1, v2);
    out << "triangle " << p[0] << ' ' << p[1] << ' ' << p[2] << ": scanline, " << scanline.size() << " rows\n" << scanline;
}

struct TraceVisitor {
    std::ostream& out;
    std::size_t index;

    void operator()(const PointDraw& d) const {
        out << "point " << d.p << ' ' << d.c;
        if (d.z) out << " z=" << *d.z;
        out << '\n';
    }
    void operator()(const LineDraw& d) const { trace_line(out, d); }
    void operator()(const WireframeDraw& d) const {
        for (int e = 0; e < 3; ++e) trace_line(out, "wireframe edge", d.p[e], d.p[(e + 1) % 3]);
        if (d.values) trace_scanline(out, d.p, (*d.values)[0], (*d.values)[1], (*d.values)[2]);
    }
    void operator()(const TriangleDraw& d) const {
        if (d.values) trace_scanline(out, d.p, (*d.values)[0], (*d.values)[1], (*d.values)[2]);
        else if (d.z) trace_scanline(out, d.p, glm::vec4(d.c[0], (*d.z)[0]), glm::vec4(d.c[1], (*d.z)[1]), glm::vec4(d.c[2], (*d.z)[2]));
        else trace_scanline(out, d.p, d.c[0], d.c[1], d.c[2]);
    }
};

}  // namespace

void print_trace(const Scene& scene, std::ostream& out) {
    for (std::size_t i = 0; i < scene.draws.size(); ++i) {
        out << "draw[" << i << "] ";
        std::visit(TraceVisitor{out, i}, scene.draws[i]);
    }
}

}  // namespace app
