// raster::Image (raster/image.h) and the colour bytes (raster/color.h): row-major storage, checked access whose error
// names the pixel and the size (the handout's question 7), and the single rounding rule round(255 * clamp(c, 0, 1)).
#include "raster/color.h"
#include "raster/error.h"
#include "raster/framebuffer.h"
#include "raster/image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace {

std::string access_error(const raster::ColorImage& image, int x, int y) {
    try {
        (void)image(x, y);
    } catch (const raster::ContractError& e) {
        return e.what();
    }
    return "no error";
}

TEST(Image, CheckedAccessNamesThePixelAndTheSize) {
    raster::ColorImage image(40, 25);
    EXPECT_EQ(access_error(image, 91, 10), "pixel (91, 10) outside image 40 x 25");
    EXPECT_THROW((image(91, 10) = raster::Color{1, 0, 0}), raster::ContractError);
    EXPECT_EQ(access_error(image, -1, 0), "pixel (-1, 0) outside image 40 x 25");
    EXPECT_EQ(access_error(image, 0, -1), "pixel (0, -1) outside image 40 x 25");
    EXPECT_EQ(access_error(image, 40, 0), "pixel (40, 0) outside image 40 x 25");
    EXPECT_EQ(access_error(image, 0, 25), "pixel (0, 25) outside image 40 x 25");
    EXPECT_EQ(access_error(image, 39, 24), "no error");
    EXPECT_EQ(access_error(image, 0, 0), "no error");
}

TEST(Image, ResizingKeepsItsMemoryUnlessUnderAQuarterIsNeeded) {
    raster::Image<float> image(1000, 1000);
    const float* first = image.data();
    image.resize(500, 500);  // a quarter: kept, no new allocation
    EXPECT_EQ(image.data(), first);
    EXPECT_EQ(image.capacity(), 1000u * 1000u);
    image.resize(1000, 1000, 2.0f);
    EXPECT_EQ(image.data(), first);
    EXPECT_EQ(image(999, 999), 2.0f);
    image.resize(499, 500, 3.0f);  // under a quarter: given back
    EXPECT_EQ(image.capacity(), 499u * 500u);
    EXPECT_EQ(image(498, 499), 3.0f);
    image.resize(0, 0);
    EXPECT_EQ(image.capacity(), 0u);
}

TEST(Image, ContractErrorCarriesAStackTrace) {
    const raster::ColorImage image(4, 4);
    try {
        (void)image(4, 0);
        FAIL() << "no error";
    } catch (const raster::ContractError& e) {
        EXPECT_GT(e.frame_count(), 0);
        EXPECT_NE(e.frames()[0], nullptr);
    }
}

TEST(Image, StorageIsRowMajorFromTheTopLeft) {
    raster::Image<int> image(5, 3, -1);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) image(x, y) = 10 * y + x;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) {
            EXPECT_EQ(image.data()[x + 5 * y], 10 * y + x);
            EXPECT_EQ(image.row(y)[static_cast<std::size_t>(x)], 10 * y + x);
        }
    EXPECT_EQ(image.size(), 15u);
    EXPECT_EQ(image.width(), 5);
    EXPECT_EQ(image.height(), 3);
}

TEST(Image, FillResizeAndNegativeSizes) {
    raster::Image<float> image(2, 2, 1.0f);
    EXPECT_EQ(image(1, 1), 1.0f);
    image.fill(0.5f);
    EXPECT_EQ(image(0, 1), 0.5f);
    image.resize(3, 1, 2.0f);
    EXPECT_EQ(image.width(), 3);
    EXPECT_EQ(image(2, 0), 2.0f);
    EXPECT_THROW(image.resize(-1, 4), raster::ContractError);
    EXPECT_THROW(raster::ColorImage(3, -2), raster::ContractError);
    EXPECT_FALSE(image.contains(3, 0));
    EXPECT_TRUE(image.contains(2, 0));
}

TEST(Color, BytesRoundAfterClamping) {
    EXPECT_EQ(raster::to_byte(0.0f), 0);
    EXPECT_EQ(raster::to_byte(1.0f), 255);
    EXPECT_EQ(raster::to_byte(-0.5f), 0);
    EXPECT_EQ(raster::to_byte(7.0f), 255);
    EXPECT_EQ(raster::to_byte(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(raster::to_byte(std::numeric_limits<float>::infinity()), 255);
    // Rounds, where the handout's writer truncates: 0.05 * 255 = 12.75 becomes 13, not 12.
    EXPECT_EQ(raster::to_byte(0.05f), 13);
    EXPECT_EQ(raster::to_byte(0.5f), 128);  // 127.5 rounds away from zero
    for (int b = 0; b < 256; ++b) EXPECT_EQ(raster::to_byte(raster::from_byte(static_cast<std::uint8_t>(b))), b);
    EXPECT_EQ(raster::to_rgba8({1.0f, 0.5f, 0.0f}), (raster::Rgba8{255, 128, 0, 255}));
}

// to_byte adds 0.5 in double instead of calling lround: every float of (0, 1) gives lround's byte. The floats next to
// each half-level boundary are the ones a float addition would get wrong; all 2^23 floats of [0.5, 1) and those near
// each boundary below are checked.
TEST(Color, BytesAreLroundForEveryFloatNearAHalfLevel) {
    auto want = [](float c) { return static_cast<int>(std::lround(255.0f * c)); };
    int wrong = 0;
    for (float c = 0.5f; c < 1.0f; c = std::nextafter(c, 2.0f)) wrong += raster::to_byte(c) != want(c);
    for (int level = 0; level < 255; ++level) {
        float c = (static_cast<float>(level) + 0.5f) / 255.0f;
        for (int i = 0; i < 64; ++i) c = std::nextafter(c, 0.0f);
        for (int i = 0; i < 128; ++i, c = std::nextafter(c, 1.0f)) wrong += raster::to_byte(c) != want(c);
    }
    EXPECT_EQ(wrong, 0);
}

TEST(Framebuffer, ClearSetsEveryPixelOnAnyThreadCount) {
    // Sizes whose rows do not fill the last band of 16, and a single row.
    for (const auto& size : {std::pair{37, 53}, std::pair{1, 1}, std::pair{200, 16}, std::pair{5, 17}}) {
        for (const int threads : {1, 2, 3}) {
            raster::Framebuffer fb(size.first, size.second);
            for (int y = 0; y < fb.height(); ++y)
                for (int x = 0; x < fb.width(); ++x) {
                    fb.color.row(y)[static_cast<std::size_t>(x)] = {static_cast<std::uint8_t>(x), 7, static_cast<std::uint8_t>(y), 9};
                    fb.depth.row(y)[static_cast<std::size_t>(x)] = 0.25f;
                }
            fb.clear(raster::Color(0.2f, 0.4f, 1.0f), threads);
            const raster::Rgba8 want = raster::to_rgba8(raster::Color(0.2f, 0.4f, 1.0f));
            int wrong = 0;
            for (int y = 0; y < fb.height(); ++y)
                for (int x = 0; x < fb.width(); ++x)
                    wrong += !(fb.color.row(y)[static_cast<std::size_t>(x)] == want) || fb.depth.row(y)[static_cast<std::size_t>(x)] != 1.0f;
            EXPECT_EQ(wrong, 0) << size.first << "x" << size.second << " on " << threads << " threads";
        }
    }
    raster::Framebuffer empty;
    empty.clear(raster::Color(0.5f), 2);  // nothing to clear, and no fault
    EXPECT_EQ(empty.width(), 0);
}

}  // namespace
