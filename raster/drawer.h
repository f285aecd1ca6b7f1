// The handout's drawing functions (drawer.cpp in the original): points, lines, wireframe and filled triangles,
// with uniform or interpolated colours, and their depth-tested versions. Everything is clipped to the image:
// pixels outside it are skipped, never an error, and the pixels inside are exactly the classic ones.
#pragma once

#include "raster/image.h"

#include <glm/vec2.hpp>

namespace raster {

void draw_point(ColorImage& image, const glm::ivec2& p, const Color& c);
void draw_line(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const Color& c);
void draw_line(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const Color& c0, const Color& c1);
void draw_triangle_wireframe(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const Color& c);
void draw_triangle(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const Color& c);
void draw_triangle(ColorImage& image, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const Color& c0,
                   const Color& c1, const Color& c2);

// Depth-tested: a fragment is kept when z is in [-1, 1] and z < zbuffer(x, y); it then writes colour and depth.
void draw_point(ColorImage& image, DepthImage& zbuffer, const glm::ivec2& p, float z, const Color& c);
void draw_line(ColorImage& image, DepthImage& zbuffer, const glm::ivec2& p0, const glm::ivec2& p1, float z0, float z1,
               const Color& c0, const Color& c1);
void draw_triangle(ColorImage& image, DepthImage& zbuffer, const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2,
                   float z0, float z1, float z2, const Color& c0, const Color& c1, const Color& c2);

inline bool depth_test_classic(float z, float stored) { return z >= -1.0f && z <= 1.0f && z < stored; }

}  // namespace raster
