#include "raster/triangle_edges.h"

#include "raster/bresenham.h"
#include "raster/gl_line.h"
#include "raster/line_interpolation.h"

#include <algorithm>
#include <cmath>

namespace raster::detail {
namespace {

// A wireframe edge: Bresenham between the pixels holding the two vertices, depth interpolated by the line weights.
template <class Plot>
void draw_edge(glm::ivec2 a, glm::ivec2 b, float za, float zb, const PixelRect& rect, Plot&& plot) {
    const BresenhamWalk walk(a, b);
    const LineAlpha alpha(walk.front(), walk.back());
    const IndexRange inside = walk.range_inside(rect.x0, rect.x1 - 1, rect.y0, rect.y1 - 1);
    for (std::int64_t k = inside.begin; k < inside.end; ++k) {
        const glm::ivec2 p = walk.pixel(k);
        plot(p.x, p.y, interpolate(za, zb, alpha(p)));
    }
}

// One of OpenGL's lines (gl_line.h) over rect, in rendu's rows; depth interpolated along the major axis, as OpenGL
// interpolates a line's attributes.
template <class Plot>
void draw_gl_edge(glm::vec2 a, glm::vec2 b, float za, float zb, const PixelRect& rect, int height, Plot&& plot) {
    GlLineQuad quad;
    if (!gl_line_quad(a, b, quad)) return;
    const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
    const float from = x_major ? a.x : a.y, span = x_major ? b.x - a.x : b.y - a.y;
    const PixelRect rows_up{rect.x0, height - rect.y1, rect.x1, height - rect.y0};
    rasterize_gl_line(quad, rows_up, [&](int x, int y_up) {
        const float centre = x_major ? static_cast<float>(x) + 0.5f : static_cast<float>(y_up) + 0.5f;
        const float t = std::clamp((centre - from) / span, 0.0f, 1.0f);
        plot(x, height - 1 - y_up, za + t * (zb - za));
    });
}

}  // namespace

void draw_triangle_edges(const TriangleEdges& e, const PixelRect& rect, bool over_fill, Rgba8 color, DepthMode depth_mode,
                         Framebuffer& fb) {
    const float far = far_depth(depth_mode), least_slack = depth_mode == DepthMode::Reversed ? 0.0f : 1e-5f;
    const auto plot = [&](int x, int y, float zl) {
        const float stored = fb.depth.row(y)[static_cast<std::size_t>(x)];
        if (over_fill && !(zl <= stored + 2e-3f * std::abs(far - stored) + least_slack)) return;
        fb.color.row(y)[static_cast<std::size_t>(x)] = color;
    };
    for (int k = 0; k < 3; ++k) {
        if (!(e.mask & (1u << k))) continue;
        const int j = (k + 1) % 3;
        if (e.gl_lines) draw_gl_edge(e.window_up[k], e.window_up[j], e.z[k], e.z[j], rect, fb.color.height(), plot);
        else draw_edge(e.pixel[k], e.pixel[j], e.z[k], e.z[j], rect, plot);
    }
}

}  // namespace raster::detail
