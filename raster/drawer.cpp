#include "raster/drawer.h"

#include "raster/bresenham.h"
#include "raster/line_interpolation.h"
#include "raster/triangle_scanline.h"

#include <glm/vec4.hpp>

#include <algorithm>

namespace raster {
namespace {

// Calls plot(pixel, value) for each pixel of the line p0 -> p1 inside the image, value interpolated from v0 to v1.
template <class T, class Plot>
void for_each_line_pixel(int width, int height, const glm::ivec2& p0, const glm::ivec2& p1, const T& v0, const T& v1, Plot plot) {
    const BresenhamWalk walk(p0, p1);
    const LineAlpha alpha(walk.front(), walk.back());
    const IndexRange inside = walk.range_inside(0, width - 1, 0, height - 1);
    for (std::int64_t k = inside.begin; k < inside.end; ++k) {
        const glm::ivec2 p = walk.pixel(k);
        plot(p, interpolate(v0, v1, alpha(p)));
    }
}

// Fills each row of the scanline table from its left to its right end, both included: the horizontal Bresenham line
// between them, with the handout's line weights, restricted to the image.
template <class T, class Plot>
void fill_scanline(int width, const TriangleScanline<T>& scanline, Plot plot) {
    for (const ScanlineRow<T>& row : scanline) {
        const LineAlpha alpha(row.left.coordinate, row.right.coordinate);
        const int x_begin = std::max(row.left.coordinate.x, 0), x_end = std::min(row.right.coordinate.x, width - 1);
        for (int x = x_begin; x <= x_end; ++x) {
            const glm::ivec2 p{x, row.y};
            plot(p, interpolate(row.left.parameter, row.right.parameter, alpha(p)));
        }
    }
}

template <class T>
TriangleScanline<T> visible_scanline(const ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2,
                                     const T& v0, const T& v1, const T& v2) {
    return TriangleScanline<T>(p0, p1, p2, v0, v1, v2, 0, image.height() - 1);
}

}  // namespace

void draw_point(ColorImage& image, const glm::ivec2& p, const Color& c) {
    if (image.contains(p.x, p.y)) image(p.x, p.y) = c;
}

// A uniform colour is written as given, as the handout's uniform fill does: blending c with itself, (1 - a) c + a c,
// can move it by one float step, and that step changes the byte where 255 c is a rounding tie.
void draw_line(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const Color& c) {
    for_each_line_pixel(image.width(), image.height(), p0, p1, 0.0f, 0.0f, [&](const glm::ivec2& p, float) { image(p.x, p.y) = c; });
}

void draw_line(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const Color& c0, const Color& c1) {
    for_each_line_pixel(image.width(), image.height(), p0, p1, c0, c1, [&](const glm::ivec2& p, const Color& c) { image(p.x, p.y) = c; });
}

void draw_triangle_wireframe(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const Color& c) {
    draw_line(image, p0, p1, c);
    draw_line(image, p1, p2, c);
    draw_line(image, p2, p0, c);
}

void draw_triangle(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const Color& c) {
    fill_scanline(image.width(), visible_scanline(image, p0, p1, p2, 0.0f, 0.0f, 0.0f),
                  [&](const glm::ivec2& p, float) { image(p.x, p.y) = c; });
}

void draw_triangle(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const Color& c0,
                   const Color& c1, const Color& c2) {
    fill_scanline(image.width(), visible_scanline(image, p0, p1, p2, c0, c1, c2),
                  [&](const glm::ivec2& p, const Color& c) { image(p.x, p.y) = c; });
}

void draw_point(ColorImage& image, DepthImage& zbuffer, const glm::ivec2& p, float z, const Color& c) {
    if (!image.contains(p.x, p.y)) return;
    float& stored = zbuffer(p.x, p.y);
    if (!depth_test_classic(z, stored)) return;
    stored = z;
    image(p.x, p.y) = c;
}

// Colour and depth travel together as one vec4 (r, g, b, z): each component is interpolated exactly as it would be alone.
void draw_line(ColorImage& image, DepthImage& zbuffer, const glm::ivec2& p0, const glm::ivec2& p1, float z0, float z1,
               const Color& c0, const Color& c1) {
    for_each_line_pixel(image.width(), image.height(), p0, p1, glm::vec4(c0, z0), glm::vec4(c1, z1),
                        [&](const glm::ivec2& p, const glm::vec4& v) { draw_point(image, zbuffer, p, v.w, Color(v)); });
}

void draw_triangle(ColorImage& image, DepthImage& zbuffer, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2,
                   float z0, float z1, float z2, const Color& c0, const Color& c1, const Color& c2) {
    fill_scanline(image.width(), visible_scanline(image, p0, p1, p2, glm::vec4(c0, z0), glm::vec4(c1, z1), glm::vec4(c2, z2)),
                  [&](const glm::ivec2& p, const glm::vec4& v) { draw_point(image, zbuffer, p, v.w, Color(v)); });
}

}  // namespace raster
