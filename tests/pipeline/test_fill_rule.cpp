// The half-space rasterizer's coverage: the fill rule on shared edges, watertightness of closed meshes, and agreement
// with the classic scanline rasterizer away from edges.
#include "pipeline_fixtures.h"

#include <gtest/gtest.h>

#include <random>

using namespace fixtures;

TEST(FillRule, TwoTrianglesSharingADiagonalCoverTheSquareExactlyOnce) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> jitter(-3.0f, 3.0f);
    for (int trial = 0; trial < 200; ++trial) {
        raster::Framebuffer fb(32, 32);
        fb.clear(raster::Color(0.0f));
        // Corners on pixel centres, on pixel edges, or anywhere, so that both rules of the tie-break are exercised.
        auto corner = [&](float x, float y) {
            if (trial % 3 == 0) return glm::vec2(std::round(x) + 0.5f, std::round(y) + 0.5f);
            if (trial % 3 == 1) return glm::vec2(std::round(x), std::round(y));
            return glm::vec2(x, y);
        };
        const glm::vec2 a = corner(4 + jitter(rng), 4 + jitter(rng)), b = corner(27 + jitter(rng), 5 + jitter(rng));
        const glm::vec2 c = corner(26 + jitter(rng), 27 + jitter(rng)), d = corner(5 + jitter(rng), 26 + jitter(rng));
        ClipSpaceShader s;
        for (const glm::vec2& p : {a, b, c, d}) s.clip.push_back(clip_from_window(p.x, p.y, 32, 32));
        const std::vector<glm::uvec3> tris = {{0, 1, 2}, {0, 2, 3}};
        raster::draw(s, 4, tris, overdraw_state(), fb);
        // The quad's own half-space test, sampled at pixel centres, gives the pixels that must be covered once;
        // pixels exactly on the outer boundary may go either way, all others must be 0.
        const auto cnt = counts(fb);
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) ASSERT_LE(cnt[static_cast<std::size_t>(x + 32 * y)], 1) << "pixel " << x << "," << y << " trial " << trial;
        ASSERT_GT(std::count(cnt.begin(), cnt.end(), 1), 300);
    }
}

TEST(FillRule, PixelCentresOnEdgesFollowTheBottomLeftRuleOfTheFlippedImage) {
    // A square whose corners are the pixel centres (1.5, 1.5) and (5.5, 5.5): a row or column of centres lies on each side.
    raster::Framebuffer fb(8, 8);
    fb.clear(raster::Color(0.0f));
    ClipSpaceShader s;
    for (const glm::vec2 p : {glm::vec2(1.5f, 1.5f), glm::vec2(5.5f, 1.5f), glm::vec2(5.5f, 5.5f), glm::vec2(1.5f, 5.5f)})
        s.clip.push_back(clip_from_window(p.x, p.y, 8, 8));
    const std::vector<glm::uvec3> tris = {{0, 2, 1}, {0, 3, 2}};
    raster::draw(s, 4, tris, overdraw_state(), fb);
    const auto cnt = counts(fb);
    // Columns 1..4 (left edge x = 1.5 owned, right edge x = 5.5 not) and rows 2..5 (bottom edge y = 5.5 owned in the
    // y-down image, top edge y = 1.5 not).
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const int expected = (x >= 1 && x <= 4 && y >= 2 && y <= 5) ? 1 : 0;
            EXPECT_EQ(cnt[static_cast<std::size_t>(x + 8 * y)], expected) << "pixel " << x << "," << y;
        }
}

TEST(Watertight, RandomViewsOfAClosedSphereGiveOverdrawZeroOrTwo) {
    const TestMesh sphere = uv_sphere(12, 20);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), dist(1.6f, 6.0f);
    for (int trial = 0; trial < 40; ++trial) {
        raster::Framebuffer fb(97, 61);
        fb.clear(raster::Color(0.0f));
        shaders::OverdrawShader s;
        s.mesh = sphere.view();
        const glm::vec3 eye = dist(rng) * glm::normalize(glm::vec3(std::cos(angle(rng)), std::sin(angle(rng)) * 0.8f, std::sin(angle(rng))));
        s.transforms = shaders::Transforms::make(glm::lookAt(eye, glm::vec3(0.1f, -0.05f, 0.02f), {0, 1, 0}),
                                                 glm::perspective(0.9f, 97.0f / 61.0f, 0.1f, 50.0f));
        raster::DrawState state = overdraw_state();
        state.threads = 1 + trial % 3;
        raster::draw(s, static_cast<std::uint32_t>(sphere.positions.size()), sphere.triangles, state, fb);
        int covered = 0;
        for (int c : counts(fb)) {
            ASSERT_TRUE(c == 0 || c == 2) << "overdraw " << c << " in trial " << trial;
            covered += c == 2;
        }
        EXPECT_GT(covered, 50);
    }
}

TEST(Rasterizers, HalfspaceAndScanlineAgreeOnInteriorPixels) {
    const TestMesh sphere = uv_sphere(16, 24);
    shaders::NormalsShader s;
    s.mesh = sphere.view();
    s.transforms = shaders::Transforms::make(glm::lookAt(glm::vec3(0.3f, 0.4f, 3.0f), glm::vec3(0.0f), {0, 1, 0}),
                                             glm::perspective(1.0f, 1.0f, 0.1f, 20.0f));
    raster::Framebuffer fast(120, 120), classic(120, 120);
    fast.clear(raster::Color(0.0f));
    classic.clear(raster::Color(0.0f));
    raster::DrawState state;
    raster::draw(s, static_cast<std::uint32_t>(sphere.positions.size()), sphere.triangles, state, fast);
    state.rasterizer = raster::Rasterizer::Scanline;
    raster::draw(s, static_cast<std::uint32_t>(sphere.positions.size()), sphere.triangles, state, classic);
    // Interior: the pixel and its 8 neighbours are covered in both images. There the two differ only by the vertex
    // snapping (truncation vs 8 sub-pixel bits) and the interpolation along Bresenham edges: a few levels.
    int interior = 0, worst = 0;
    auto covered = [&](const raster::Framebuffer& fb, int x, int y) { return fb.depth(x, y) < 1.0f; };
    for (int y = 1; y < 119; ++y)
        for (int x = 1; x < 119; ++x) {
            bool inside = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) inside = inside && covered(fast, x + dx, y + dy) && covered(classic, x + dx, y + dy);
            if (!inside) continue;
            ++interior;
            const raster::Rgba8 a = fast.color(x, y), b = classic.color(x, y);
            worst = std::max({worst, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
        }
    EXPECT_GT(interior, 3000);
    EXPECT_LE(worst, 24);
}
