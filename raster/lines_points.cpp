#include "raster/lines_points.h"

#include "raster/bresenham.h"
#include "raster/line_interpolation.h"
#include "raster/triangle_setup.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace raster {
namespace {

// Signed distances to the six clip planes, -w <= x, y <= w and the depth range (-w or 0) <= z <= w: inside where all
// are >= 0. Double, so that large finite coordinates do not overflow.
std::array<double, 6> plane_distances(const glm::vec4& p, DepthMode depth) {
    const double x = static_cast<double>(p.x), y = static_cast<double>(p.y), z = static_cast<double>(p.z), w = static_cast<double>(p.w);
    return {w + x, w - x, w + y, w - y, depth == DepthMode::Reversed ? z : w + z, w - z};
}

struct WindowPoint {
    glm::ivec2 pixel;
    float depth;
};

// The pixel that holds a clipped point, as the half-space rasterizer maps and snaps a vertex (y down, 8 sub-pixel
// bits, the pixel a wireframe edge starts from); NDC +1 on the far edge belongs to the last pixel.
WindowPoint to_window(const glm::dvec4& p, int width, int height, DepthMode depth) {
    const double inv_w = 1.0 / p.w;
    const double x = (p.x * inv_w + 1.0) * 0.5 * width, y = (1.0 - p.y * inv_w) * 0.5 * height;
    const int px = std::clamp(static_cast<int>(snap(x) >> kSubpixelBits), 0, width - 1);
    const int py = std::clamp(static_cast<int>(snap(y) >> kSubpixelBits), 0, height - 1);
    return {{px, py}, static_cast<float>(window_depth(p.z * inv_w, depth))};
}

bool finite(const glm::vec4& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w); }

// Writes one fragment; returns whether it passed.
bool plot(Framebuffer& fb, int x, int y, float depth, const Color& color, bool depth_test) {
    float& stored = fb.depth.row(y)[static_cast<std::size_t>(x)];
    if (depth_test && !(depth < stored)) return false;
    fb.color.row(y)[static_cast<std::size_t>(x)] = to_rgba8(color);
    if (depth_test) stored = depth;
    return true;
}

}  // namespace

DrawStats draw_lines(std::span<const ColoredClipVertex> vertices, std::span<const glm::uvec2> lines, bool depth_test,
                     Framebuffer& fb, DepthMode depth_mode) {
    DrawStats stats;
    const int width = fb.width(), height = fb.height();
    if (width == 0 || height == 0) return stats;
    for (const glm::uvec2& line : lines) {
        if (line.x >= vertices.size() || line.y >= vertices.size()) continue;
        const ColoredClipVertex& a = vertices[line.x];
        const ColoredClipVertex& b = vertices[line.y];
        if (!finite(a.clip) || !finite(b.clip)) continue;
        // Liang-Barsky: the part of the segment inside every plane is [t0, t1]. Each end keeps 1 - t as well, computed
        // from the distances (s = -db / (da - db)): the point is then s pa + t pb, which a huge end does not cancel as
        // pa + t (pb - pa) does (the triangle clipper's cut points, clip.h, had that bug).
        const std::array<double, 6> da = plane_distances(a.clip, depth_mode), db = plane_distances(b.clip, depth_mode);
        double t0 = 0.0, s0 = 1.0, t1 = 1.0, s1 = 0.0;
        bool outside = false;
        for (int i = 0; i < 6 && !outside; ++i) {
            if (da[i] < 0.0 && db[i] < 0.0) {
                outside = true;
            } else if (da[i] < 0.0) {
                const double t = da[i] / (da[i] - db[i]);
                if (t > t0) t0 = t, s0 = -db[i] / (da[i] - db[i]);
            } else if (db[i] < 0.0) {
                const double t = da[i] / (da[i] - db[i]);
                if (t < t1) t1 = t, s1 = -db[i] / (da[i] - db[i]);
            }
        }
        if (outside || t0 > t1) continue;
        const glm::dvec4 pa(a.clip), pb(b.clip);
        const glm::dvec4 c0 = s0 * pa + t0 * pb, c1 = s1 * pa + t1 * pb;
        if (!(c0.w > 0.0) || !(c1.w > 0.0)) continue;  // the segment only grazes the eye
        // The colours at the visible ends (in clip space), then along the line by the handout's line weights, in
        // screen space as its lines are: OpenGL would interpolate perspective-correctly, which differs only on lines
        // that recede steeply.
        const Color color0 = interpolate(a.color, b.color, static_cast<float>(t0));
        const Color color1 = interpolate(a.color, b.color, static_cast<float>(t1));
        const WindowPoint w0 = to_window(c0, width, height, depth_mode), w1 = to_window(c1, width, height, depth_mode);
        const BresenhamWalk walk(w0.pixel, w1.pixel);
        const LineAlpha alpha(walk.front(), walk.back());
        for (std::int64_t k = 0; k < walk.size(); ++k) {
            const glm::ivec2 p = walk.pixel(k);
            const float s = alpha(p);
            stats.fragments_shaded += plot(fb, p.x, p.y, interpolate(w0.depth, w1.depth, s), interpolate(color0, color1, s), depth_test);
        }
    }
    return stats;
}

DrawStats draw_points(std::span<const ColoredClipVertex> vertices, std::span<const std::uint32_t> points, bool depth_test,
                      Framebuffer& fb, DepthMode depth_mode) {
    DrawStats stats;
    const int width = fb.width(), height = fb.height();
    if (width == 0 || height == 0) return stats;
    for (std::uint32_t i : points) {
        if (i >= vertices.size() || !finite(vertices[i].clip)) continue;
        const std::array<double, 6> d = plane_distances(vertices[i].clip, depth_mode);
        if (std::any_of(d.begin(), d.end(), [](double v) { return v < 0.0; }) || !(vertices[i].clip.w > 0.0f)) continue;
        const WindowPoint w = to_window(glm::dvec4(vertices[i].clip), width, height, depth_mode);
        stats.fragments_shaded += plot(fb, w.pixel.x, w.pixel.y, w.depth, vertices[i].color, depth_test);
    }
    return stats;
}

}  // namespace raster
