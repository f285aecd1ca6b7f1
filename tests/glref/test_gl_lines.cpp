// raster/gl_line.h against OpenGL itself: random triangles drawn with glPolygonMode(GL_LINE) on llvmpipe, and their
// three edges drawn by rendu's line rule, must cover the same pixels, exactly. The vertices lie on grids of 1/2 to
// 1/65536 of a pixel, so that ends fall on pixel centres, diamond corners and edges, and between; their NDC values are
// exact in float, so both sides start from the same window coordinates.
#include "raster/gl_line.h"
#include "tests/glref/gl_reference.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace {

constexpr int kSize = 64;  // NDC = window / 32 - 1: exact in float for every grid below

class GlLines : public ::testing::TestWithParam<int> {};

TEST_P(GlLines, TriangleEdgesCoverWhatPolygonModeLineCovers) {
    auto created = glref::GlReference::create();
    if (!created.reference) GTEST_SKIP() << "no OpenGL reference: " << created.error;
    const int grid = GetParam();
    std::mt19937 random(static_cast<unsigned>(grid));
    std::uniform_int_distribution<int> coordinate(2 * grid, (kSize - 2) * grid);
    int triangles_differing = 0, pixels = 0;
    std::string first;
    for (int t = 0; t < 300; ++t) {
        glm::vec2 window[3];
        for (glm::vec2& p : window) p = {coordinate(random) / float(grid), coordinate(random) / float(grid)};
        if (t % 3 == 0) window[1].y = window[0].y;  // horizontal and vertical edges too
        if (t % 5 == 0) window[2].x = window[1].x;
        glref::GlScene scene;
        scene.width = scene.height = kSize;
        scene.wireframe = true;
        for (const glm::vec2& p : window) scene.positions.push_back({p.x / 32.0f - 1.0f, p.y / 32.0f - 1.0f, 0.0f});
        scene.indices = {0, 1, 2};
        const glref::Image gl = created.reference->render(scene);
        std::vector<bool> ours(kSize * kSize, false);
        for (int k = 0; k < 3; ++k) {  // v0 -> v1, v1 -> v2, v2 -> v0, as OpenGL walks a triangle's edges
            raster::GlLineQuad quad;
            if (raster::gl_line_quad(window[k], window[(k + 1) % 3], quad))
                raster::rasterize_gl_line(quad, {0, 0, kSize, kSize}, [&](int x, int y) { ours[x + kSize * y] = true; });
        }
        int differing = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const bool in_gl = gl.rgba[4 * (x + kSize * (kSize - 1 - y))] != 0;  // gl's rows are top first
                pixels += in_gl;
                if (in_gl == ours[x + kSize * y]) continue;
                if (differing++ == 0 && first.empty())
                    first = "triangle (" + std::to_string(window[0].x) + ", " + std::to_string(window[0].y) + ") (" +
                            std::to_string(window[1].x) + ", " + std::to_string(window[1].y) + ") (" + std::to_string(window[2].x) +
                            ", " + std::to_string(window[2].y) + "), pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") " +
                            (in_gl ? "GL only" : "rendu only");
            }
        triangles_differing += differing > 0;
    }
    std::printf("grid 1/%d: 300 triangles, %d line pixels, %d triangles differ\n", grid, pixels, triangles_differing);
    ASSERT_GT(pixels, 300 * 20) << "the lines drew almost nothing: the case tests nothing";
    EXPECT_EQ(triangles_differing, 0) << "first: " << first;
}

INSTANTIATE_TEST_SUITE_P(Grids, GlLines, ::testing::Values(2, 4, 64, 256, 1024, 65536),
                         [](const ::testing::TestParamInfo<int>& param_info) { return "grid_" + std::to_string(param_info.param); });

// The diamond-exit rule on lines whose ends sit on pixel centres, with no OpenGL needed: the start pixel is drawn, the
// end pixel is not, so a line and its reverse differ by their ends.
std::vector<glm::ivec2> pixels_of(glm::vec2 a, glm::vec2 b) {
    std::vector<glm::ivec2> out;
    raster::GlLineQuad quad;
    if (raster::gl_line_quad(a, b, quad)) raster::rasterize_gl_line(quad, {0, 0, 16, 16}, [&](int x, int y) { out.push_back({x, y}); });
    return out;
}

TEST(GlLineRule, AStartInsideItsDiamondIsDrawnAnEndInsideIsNot) {
    EXPECT_EQ(pixels_of({0.5f, 0.5f}, {4.5f, 0.5f}), (std::vector<glm::ivec2>{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
    EXPECT_EQ(pixels_of({4.5f, 0.5f}, {0.5f, 0.5f}), (std::vector<glm::ivec2>{{1, 0}, {2, 0}, {3, 0}, {4, 0}}));
    EXPECT_EQ(pixels_of({2.5f, 1.5f}, {2.5f, 4.5f}), (std::vector<glm::ivec2>{{2, 1}, {2, 2}, {2, 3}}));
    EXPECT_EQ(pixels_of({1.5f, 1.5f}, {4.5f, 4.5f}), (std::vector<glm::ivec2>{{1, 1}, {2, 2}, {3, 3}}));
}

TEST(GlLineRule, ALineWithNoLengthDrawsNothing) {
    EXPECT_TRUE(pixels_of({3.25f, 3.75f}, {3.25f, 3.75f}).empty());
}

}  // namespace
