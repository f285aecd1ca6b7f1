// Perspective-correct varyings: a checker on a receding plane, against the analytic value of u at each pixel centre.
#include "pipeline_fixtures.h"

#include <gtest/gtest.h>

using namespace fixtures;

namespace {

using probes::PlaneShader;

// v where the ray through pixel centre (x, y) meets the plane y = -1.
float analytic_v(const glm::mat4& projection, int x, int y, int size) {
    const glm::mat4 inv = glm::inverse(projection);
    const float nx = 2.0f * (x + 0.5f) / size - 1.0f, ny = 1.0f - 2.0f * (y + 0.5f) / size;
    glm::vec4 dir = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    const glm::vec3 d = glm::vec3(dir) / dir.w;
    const float t = -1.0f / d.y;  // ray from the eye: p = t d, p.y = -1
    return (-(t * d.z) - 1.0f) / 20.0f;
}

}  // namespace

TEST(Interpolation, PerspectiveCorrectVaryingsMatchTheAnalyticValue) {
    PlaneShader s;
    const int size = 128;
    raster::Framebuffer fb(size, size);
    fb.clear(raster::Color(0.0f));
    const std::vector<glm::uvec3> tris = {{0, 1, 2}, {0, 2, 3}};
    raster::DrawState state;
    state.cull = raster::Cull::None;
    raster::draw(s, 4, tris, state, fb);
    int checked = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (!(fb.depth(x, y) < 1.0f)) continue;
            const float expected = analytic_v(s.projection, x, y, size);
            if (expected < 0.0f || expected > 1.0f) continue;
            EXPECT_NEAR(fb.color(x, y).g, 255.0f * expected, 1.01f) << "pixel " << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 3000);
}

TEST(Interpolation, AffineModeDiffersFromPerspectiveOnARecedingPlane) {
    PlaneShader s;
    raster::Framebuffer correct(64, 64), affine(64, 64);
    correct.clear(raster::Color(0.0f));
    affine.clear(raster::Color(0.0f));
    const std::vector<glm::uvec3> tris = {{0, 1, 2}, {0, 2, 3}};
    raster::DrawState state;
    state.cull = raster::Cull::None;
    raster::draw(s, 4, tris, state, correct);
    state.perspective_correct = false;
    raster::draw(s, 4, tris, state, affine);
    int max_diff = 0;
    for (std::size_t i = 0; i < correct.color.size(); ++i)
        max_diff = std::max(max_diff, std::abs(correct.color.data()[i].g - affine.color.data()[i].g));
    EXPECT_GT(max_diff, 40);
}
