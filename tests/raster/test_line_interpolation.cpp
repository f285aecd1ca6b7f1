// The handout's line weights (raster/line_interpolation.h): alpha_k = |p_k - p_0| / |p_last - p_0| in float, from 0 to 1
// and monotone along a line, [0] for a one-pixel line, and the (1 - alpha) a + alpha b blend.
#include "raster/bresenham.h"
#include "raster/color.h"
#include "raster/line_interpolation.h"
#include "tests/raster/reference_raster.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

raster::LineDiscrete line_of(const glm::ivec2& p0, const glm::ivec2& p1) {
    raster::LineDiscrete line;
    raster::bresenham(p0, p1, line);
    return line;
}

TEST(LineInterpolationParameter, HandoutLineFrom5_5To12_9) {
    const raster::LineDiscrete line = line_of({5, 5}, {12, 9});
    const raster::LineInterpolationParameter alpha(line);
    ASSERT_EQ(alpha.size(), line.size());
    ASSERT_EQ(alpha.size(), 8u);
    EXPECT_EQ(alpha[0], 0.0f);
    EXPECT_EQ(alpha[7], 1.0f);
    const float length = std::sqrt(7.0f * 7.0f + 4.0f * 4.0f);
    for (std::size_t k = 0; k < line.size(); ++k) {
        const float dx = static_cast<float>(line[k].x - 5), dy = static_cast<float>(line[k].y - 5);
        EXPECT_EQ(alpha[k], std::sqrt(dx * dx + dy * dy) / length) << "k " << k;
        if (k > 0) {
            EXPECT_GT(alpha[k], alpha[k - 1]) << "k " << k;
        }
    }
    // Straight distance, not path length: the third pixel (7, 6) is sqrt(5) from the first, not 2 steps.
    EXPECT_FLOAT_EQ(alpha[2], std::sqrt(5.0f) / std::sqrt(65.0f));
}

TEST(LineInterpolationParameter, OnePixelLineIsZero) {
    const raster::LineInterpolationParameter alpha(line_of({3, 4}, {3, 4}));
    ASSERT_EQ(alpha.size(), 1u);
    EXPECT_EQ(alpha[0], 0.0f);
    EXPECT_TRUE(raster::LineInterpolationParameter(raster::LineDiscrete{}).alpha.empty());
}

TEST(LineInterpolationParameter, MonotoneFromZeroToOneInEveryDirection) {
    for (int y1 = -6; y1 <= 6; ++y1)
        for (int x1 = -6; x1 <= 6; ++x1) {
            if (x1 == 0 && y1 == 0) continue;
            const raster::LineDiscrete line = line_of({0, 0}, {x1, y1});
            const raster::LineInterpolationParameter alpha(line);
            ASSERT_EQ(alpha.size(), line.size());
            EXPECT_EQ(alpha[0], 0.0f);
            EXPECT_EQ(alpha[alpha.size() - 1], 1.0f);
            for (std::size_t k = 0; k < alpha.size(); ++k) {
                EXPECT_EQ(alpha[k], reference::alpha(line.front(), line.back(), line[k])) << x1 << "," << y1 << " k " << k;
                if (k > 0) {
                    EXPECT_GT(alpha[k], alpha[k - 1]) << x1 << "," << y1 << " k " << k;
                }
            }
        }
}

TEST(Interpolate, BlendsInTheHandoutOrder) {
    EXPECT_EQ(raster::interpolate(0.0f, 2.0f, 0.0f), 0.0f);
    EXPECT_EQ(raster::interpolate(0.0f, 2.0f, 1.0f), 2.0f);
    EXPECT_EQ(raster::interpolate(1.0f, 2.0f, 0.25f), 1.25f);
    const raster::Color c = raster::interpolate(raster::Color{1, 0, 0}, raster::Color{0, 0, 1}, 0.5f);
    EXPECT_EQ(c, (raster::Color{0.5f, 0.0f, 0.5f}));
    // (1 - t) a + t b, the handout's order (a + t (b - a) can round differently), so results match it bit for bit.
    const float a = 0.1f, b = 0.7f, t = 0.3f;
    EXPECT_EQ(raster::interpolate(a, b, t), (1.0f - t) * a + t * b);
}

}  // namespace
