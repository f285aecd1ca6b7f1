// Lines and points through the pipeline: the handout's Bresenham pixels between the ends' pixels, homogeneous
// clipping (nothing behind the eye, no overflow), the depth test, colours along the line.
#include "raster/bresenham.h"
#include "raster/lines_points.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace {

using raster::ColoredClipVertex;

raster::Framebuffer frame(int w, int h) {
    raster::Framebuffer fb;
    fb.resize(w, h);
    fb.clear(raster::Color(0.0f));
    return fb;
}

std::set<std::pair<int, int>> lit(const raster::Framebuffer& fb) {
    std::set<std::pair<int, int>> pixels;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x)
            if (fb.color(x, y).r + fb.color(x, y).g + fb.color(x, y).b > 0) pixels.insert({x, y});
    return pixels;
}

// w = 1: NDC x in [-1, 1] spans pixels 0..W; y is flipped (NDC +1 is the top row).
glm::vec4 at_pixel_centre(double px, double py, int w, int h, float z = 0.0f) {
    return {static_cast<float>((px + 0.5) / w * 2.0 - 1.0), static_cast<float>(1.0 - (py + 0.5) / h * 2.0), z, 1.0f};
}

TEST(Lines, InsideTheViewAreTheHandoutsBresenhamPixelsWithColoursAlongThem) {
    raster::Framebuffer fb = frame(32, 24);
    const std::vector<ColoredClipVertex> v = {{at_pixel_centre(2, 3, 32, 24), {1, 0, 0}}, {at_pixel_centre(27, 17, 32, 24), {0, 0, 1}}};
    const std::vector<glm::uvec2> lines = {{0, 1}};
    const raster::DrawStats stats = raster::draw_lines(v, lines, true, fb);
    raster::LineDiscrete want;
    raster::bresenham({2, 3}, {27, 17}, want);
    std::set<std::pair<int, int>> want_pixels;
    for (const glm::ivec2& p : want) want_pixels.insert({p.x, p.y});
    EXPECT_EQ(lit(fb), want_pixels);
    EXPECT_EQ(stats.fragments_shaded, want.size());
    EXPECT_EQ(fb.color(2, 3), (raster::Rgba8{255, 0, 0, 255}));
    EXPECT_EQ(fb.color(27, 17), (raster::Rgba8{0, 0, 255, 255}));
    EXPECT_NEAR(fb.depth(14, 10), 0.5f, 1e-6f);  // z = 0 in NDC is window depth 0.5
}

TEST(Lines, CrossingTheEyePlaneDrawOnlyTheVisiblePart) {
    // From a point in front of the camera (w = 1) to one behind it (w = -1): only the part with w > 0 and inside the
    // frustum is drawn, and never its mirror image.
    raster::Framebuffer fb = frame(40, 40);
    const std::vector<ColoredClipVertex> v = {{{0.0f, 0.0f, 0.0f, 1.0f}, {1, 1, 1}}, {{4.0f, 0.0f, 0.0f, -1.0f}, {1, 1, 1}}};
    raster::draw_lines(v, std::vector<glm::uvec2>{{0, 1}}, true, fb);
    const auto pixels = lit(fb);
    ASSERT_FALSE(pixels.empty());
    for (const auto& [x, y] : pixels) {
        EXPECT_GE(x, 20) << "a pixel left of the centre belongs to the part behind the eye";
        EXPECT_EQ(y, 20);
    }
    // Wholly behind, or at huge finite coordinates: nothing, and no overflow.
    raster::Framebuffer empty = frame(40, 40);
    const std::vector<ColoredClipVertex> behind = {{{0.1f, 0.2f, 0.0f, -1.0f}, {1, 1, 1}}, {{-3.0f, 1e30f, 2.0f, -2.0f}, {1, 1, 1}}};
    raster::draw_lines(behind, std::vector<glm::uvec2>{{0, 1}}, true, empty);
    EXPECT_TRUE(lit(empty).empty());
    // Far outside on both sides: clipped to the whole row through the centre.
    const std::vector<ColoredClipVertex> wide = {{{-1e6f, 0.0f, 0.0f, 1.0f}, {1, 1, 1}}, {{1e6f, 0.0f, 0.0f, 1.0f}, {1, 1, 1}}};
    raster::draw_lines(wide, std::vector<glm::uvec2>{{0, 1}}, true, empty);
    EXPECT_EQ(lit(empty).size(), 40u);
    // At the float limit the clipped ends are only as good as double rounding, but stay on the line and in the image.
    raster::Framebuffer extreme = frame(40, 40);
    const std::vector<ColoredClipVertex> huge = {{{-3e38f, 0.0f, 0.0f, 1.0f}, {1, 1, 1}}, {{3e38f, 0.0f, 0.0f, 1.0f}, {1, 1, 1}}};
    raster::draw_lines(huge, std::vector<glm::uvec2>{{0, 1}}, true, extreme);
    for (const auto& [x, y] : lit(extreme)) EXPECT_EQ(y, 20);  // (possibly none: the ends may round to one point)
}

TEST(Lines, TheDepthTestHidesWhatIsBehind) {
    raster::Framebuffer fb = frame(16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) fb.depth(x, y) = 0.25f;
    const std::vector<ColoredClipVertex> v = {{at_pixel_centre(1, 8, 16, 16, 0.0f), {1, 1, 1}}, {at_pixel_centre(14, 8, 16, 16, 0.0f), {1, 1, 1}},
                                              {at_pixel_centre(1, 4, 16, 16, -0.9f), {1, 1, 1}}, {at_pixel_centre(14, 4, 16, 16, -0.9f), {1, 1, 1}}};
    raster::draw_lines(v, std::vector<glm::uvec2>{{0, 1}, {2, 3}}, true, fb);
    const auto pixels = lit(fb);
    EXPECT_EQ(pixels.size(), 14u);  // only the near line (window depth 0.05 < 0.25)
    for (const auto& [x, y] : pixels) EXPECT_EQ(y, 4);
}

TEST(Points, EachIsThePixelThatHoldsItAndNothingBehindTheEye) {
    raster::Framebuffer fb = frame(10, 10);
    const std::vector<ColoredClipVertex> v = {{at_pixel_centre(3, 7, 10, 10), {0, 1, 0}},
                                              {{0.0f, 0.0f, 0.0f, -1.0f}, {1, 1, 1}},   // behind the eye
                                              {{0.0f, 0.0f, 2.0f, 1.0f}, {1, 1, 1}},    // beyond far
                                              {{1.0f, -1.0f, 0.0f, 1.0f}, {1, 0, 0}}};  // the bottom right corner
    const raster::DrawStats stats = raster::draw_points(v, std::vector<std::uint32_t>{0, 1, 2, 3, 99}, true, fb);
    EXPECT_EQ(stats.fragments_shaded, 2u);
    EXPECT_EQ(lit(fb), (std::set<std::pair<int, int>>{{3, 7}, {9, 9}}));
    EXPECT_EQ(fb.color(3, 7), (raster::Rgba8{0, 255, 0, 255}));
}

}  // namespace
