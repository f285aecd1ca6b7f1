// raster::Texture2D: exact nearest and bilinear values on tiny textures, the three wrap modes, v = 0 at the bottom
// row, mip levels as area averages, trilinear blending and the level of detail from derivatives.
#include "raster/error.h"
#include "raster/texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using raster::Rgba8;
using raster::Sampler;
using raster::Texture2D;
using raster::TextureFilter;
using raster::TextureWrap;

constexpr float kEps = 1e-6f;

void expect_color(const glm::vec4& actual, const glm::vec4& expected, float eps = kEps) {
    EXPECT_NEAR(actual.r, expected.r, eps);
    EXPECT_NEAR(actual.g, expected.g, eps);
    EXPECT_NEAR(actual.b, expected.b, eps);
    EXPECT_NEAR(actual.a, expected.a, eps);
}

// Stored top row first: red green / blue white. With v = 0 at the bottom, blue is at uv (0.25, 0.25).
raster::Image<Rgba8> two_by_two() {
    raster::Image<Rgba8> image(2, 2);
    image(0, 0) = {255, 0, 0, 255};
    image(1, 0) = {0, 255, 0, 255};
    image(0, 1) = {0, 0, 255, 255};
    image(1, 1) = {255, 255, 255, 255};
    return image;
}

const glm::vec4 kRed(1, 0, 0, 1), kGreen(0, 1, 0, 1), kBlue(0, 0, 1, 1), kWhite(1, 1, 1, 1);

Sampler sampler(TextureFilter filter, TextureWrap wrap = TextureWrap::Repeat) { return {filter, wrap, wrap}; }

TEST(Texture, NearestPicksTheTexelUnderUvWithVUp) {
    const Texture2D t(two_by_two());
    const Sampler s = sampler(TextureFilter::Nearest);
    expect_color(t.sample({0.25f, 0.25f}, s), kBlue);
    expect_color(t.sample({0.75f, 0.25f}, s), kWhite);
    expect_color(t.sample({0.25f, 0.75f}, s), kRed);
    expect_color(t.sample({0.75f, 0.75f}, s), kGreen);
    // Texel boundaries: [0, 0.5) is the first column; v = 0 exactly is the bottom row (GL's floor(v * H) = 0).
    expect_color(t.sample({0.0f, 0.0f}, s), kBlue);
    expect_color(t.sample({0.4999f, 0.4999f}, s), kBlue);
    expect_color(t.sample({0.5f, 0.5f}, s), kGreen);
}

TEST(Texture, BilinearIsExactAtTexelCentresAndBetweenThem) {
    const Texture2D t(two_by_two());
    const Sampler s = sampler(TextureFilter::Bilinear, TextureWrap::ClampToEdge);
    expect_color(t.sample({0.25f, 0.25f}, s), kBlue);
    expect_color(t.sample({0.75f, 0.75f}, s), kGreen);
    expect_color(t.sample({0.5f, 0.5f}, s), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    expect_color(t.sample({0.5f, 0.25f}, s), glm::vec4(0.5f, 0.5f, 1.0f, 1.0f));   // blue .. white
    expect_color(t.sample({0.25f, 0.5f}, s), glm::vec4(0.5f, 0.0f, 0.5f, 1.0f));   // blue .. red
    // A quarter of the way from the blue centre to the white one.
    expect_color(t.sample({0.375f, 0.25f}, s), glm::vec4(0.25f, 0.25f, 1.0f, 1.0f));
}

TEST(Texture, WrapModesOnTheIndexGrid) {
    const Texture2D t(two_by_two());
    // u = 1.25 is texel column 2: repeat -> column 0 (blue), mirror -> column 1 (white), clamp -> column 1 (white).
    expect_color(t.sample({1.25f, 0.25f}, sampler(TextureFilter::Nearest, TextureWrap::Repeat)), kBlue);
    expect_color(t.sample({1.25f, 0.25f}, sampler(TextureFilter::Nearest, TextureWrap::MirroredRepeat)), kWhite);
    expect_color(t.sample({1.25f, 0.25f}, sampler(TextureFilter::Nearest, TextureWrap::ClampToEdge)), kWhite);
    expect_color(t.sample({-0.25f, 0.25f}, sampler(TextureFilter::Nearest, TextureWrap::Repeat)), kWhite);
    expect_color(t.sample({-0.25f, 0.25f}, sampler(TextureFilter::Nearest, TextureWrap::MirroredRepeat)), kBlue);
    expect_color(t.sample({-3.0f, 0.25f}, sampler(TextureFilter::Nearest, TextureWrap::ClampToEdge)), kBlue);
    // Mirrored repeat has period 2: u in [1, 2) reads the texture backwards, [2, 3) forwards again.
    expect_color(t.sample({2.25f, 0.25f}, sampler(TextureFilter::Nearest, TextureWrap::MirroredRepeat)), kBlue);
    // Many periods away keeps its fraction (the coordinate is reduced before scaling).
    expect_color(t.sample({1000.25f, 0.25f}, sampler(TextureFilter::Nearest, TextureWrap::Repeat)), kBlue);
    // Bilinear at the left edge: repeat blends with the right column, clamp and mirror stay on the edge texel.
    expect_color(t.sample({0.0f, 0.25f}, sampler(TextureFilter::Bilinear, TextureWrap::Repeat)), glm::vec4(0.5f, 0.5f, 1.0f, 1.0f));
    expect_color(t.sample({0.0f, 0.25f}, sampler(TextureFilter::Bilinear, TextureWrap::ClampToEdge)), kBlue);
    expect_color(t.sample({0.0f, 0.25f}, sampler(TextureFilter::Bilinear, TextureWrap::MirroredRepeat)), kBlue);
    // wrap_s and wrap_t are independent.
    const Sampler mixed{TextureFilter::Nearest, TextureWrap::ClampToEdge, TextureWrap::Repeat};
    expect_color(t.sample({5.0f, 1.25f}, mixed), kWhite);
}

TEST(Texture, NonFiniteCoordinatesReadTheOriginTexel) {
    const Texture2D t(two_by_two());
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::MirroredRepeat, TextureWrap::ClampToEdge}) {
        expect_color(t.sample({nan, nan}, sampler(TextureFilter::Nearest, wrap)), kBlue);
        expect_color(t.sample({inf, -inf}, sampler(TextureFilter::Nearest, wrap)), kBlue);
        const glm::vec4 c = t.sample_grad({nan, 0.5f}, {nan, nan}, {inf, 0.0f}, sampler(TextureFilter::Trilinear, wrap));
        EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
    }
}

TEST(Texture, EmptyTextureSamplesWhite) {
    const Texture2D empty;
    EXPECT_TRUE(empty.empty());
    expect_color(empty.sample({0.3f, 0.7f}, sampler(TextureFilter::Bilinear)), kWhite);
    expect_color(Texture2D(raster::Image<Rgba8>()).sample_lod({0.3f, 0.7f}, 2.0f, sampler(TextureFilter::Trilinear)), kWhite);
}

TEST(Texture, TexelAccessIsChecked) {
    const Texture2D t(two_by_two());
    EXPECT_EQ(t.texel_bytes(0, 1, 0), (Rgba8{0, 255, 0, 255}));
    EXPECT_THROW(t.texel(0, 2, 0), raster::ContractError);
    EXPECT_THROW(t.texel(5, 0, 0), raster::ContractError);
}

TEST(Texture, MipChainAveragesTwoByTwoBlocks) {
    // 4 x 4 grey levels 0, 16, ..., 240 row by row.
    raster::Image<Rgba8> image(4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const auto v = static_cast<std::uint8_t>(16 * (4 * y + x));
            image(x, y) = {v, v, v, 255};
        }
    const Texture2D t(image);
    ASSERT_EQ(t.level_count(), 3);
    EXPECT_EQ(t.width(1), 2);
    EXPECT_EQ(t.height(2), 1);
    // Level 1 texel (0, 0) averages 0, 16, 64, 80 -> 40; (1, 1) averages 160, 176, 224, 240 -> 200.
    EXPECT_EQ(t.texel_bytes(1, 0, 0).r, 40);
    EXPECT_EQ(t.texel_bytes(1, 1, 0).r, 72);
    EXPECT_EQ(t.texel_bytes(1, 0, 1).r, 168);
    EXPECT_EQ(t.texel_bytes(1, 1, 1).r, 200);
    EXPECT_EQ(t.texel_bytes(2, 0, 0).r, 120);
    EXPECT_EQ(t.texel_bytes(2, 0, 0).a, 255);
    EXPECT_EQ(Texture2D(image, raster::TexelEncoding::Linear, false).level_count(), 1);
}

TEST(Texture, OddSizesAverageByCoveredArea) {
    // 3 x 3 shrinks to 1 x 1: the plain mean of all nine texels.
    raster::Image<Rgba8> square(3, 3);
    int sum = 0;
    for (int i = 0; i < 9; ++i) {
        const auto v = static_cast<std::uint8_t>(10 * i);
        square.data()[i] = {v, v, v, 255};
        sum += 10 * i;
    }
    const Texture2D t(square);
    ASSERT_EQ(t.level_count(), 2);
    EXPECT_EQ(t.texel_bytes(1, 0, 0).r, static_cast<int>(std::lround(sum / 9.0)));
    // 5 x 1 shrinks to 2 x 1 with weights (0.4, 0.4, 0.2) and (0.2, 0.4, 0.4).
    raster::Image<Rgba8> row(5, 1);
    const std::uint8_t values[5] = {0, 50, 100, 150, 250};
    for (int x = 0; x < 5; ++x) row(x, 0) = {values[x], 0, 0, 255};
    const Texture2D r(row);
    EXPECT_EQ(r.texel_bytes(1, 0, 0).r, 40);   // 0.4*0 + 0.4*50 + 0.2*100
    EXPECT_EQ(r.texel_bytes(1, 1, 0).r, 180);  // 0.2*100 + 0.4*150 + 0.4*250
}

TEST(Texture, SrgbTexelsDecodeAndMipInLinearSpace) {
    raster::Image<Rgba8> checker(2, 2);
    checker(0, 0) = checker(1, 1) = {255, 255, 255, 255};
    checker(1, 0) = checker(0, 1) = {0, 0, 0, 255};
    const Texture2D srgb(checker, raster::TexelEncoding::Srgb);
    // Half the light of white is 0.5 linear, stored as sRGB 188, not the 128 a byte average would give.
    EXPECT_EQ(srgb.texel_bytes(1, 0, 0).r, 188);
    EXPECT_NEAR(srgb.texel(1, 0, 0).r, 0.5f, 0.003f);
    EXPECT_EQ(Texture2D(checker).texel_bytes(1, 0, 0).r, 128);
    raster::Image<Rgba8> grey(1, 1, Rgba8{128, 128, 128, 128});
    EXPECT_NEAR(Texture2D(grey, raster::TexelEncoding::Srgb).texel(0, 0, 0).r, raster::srgb_to_linear(128.0f / 255.0f), 1e-7f);
    EXPECT_NEAR(Texture2D(grey, raster::TexelEncoding::Srgb).texel(0, 0, 0).a, 128.0f / 255.0f, 1e-7f);  // alpha stays linear
    for (int i = 0; i < 256; ++i) {
        const float c = static_cast<float>(i) / 255.0f;
        EXPECT_EQ(raster::to_byte(raster::linear_to_srgb(raster::srgb_to_linear(c))), i);
    }
}

TEST(Texture, TrilinearBlendsLevelsByLod) {
    raster::Image<Rgba8> image(4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) image(x, y) = (x + y) % 2 == 0 ? Rgba8{255, 255, 255, 255} : Rgba8{0, 0, 0, 255};
    const Texture2D t(image);
    const Sampler tri = sampler(TextureFilter::Trilinear);
    const glm::vec2 uv(0.125f, 0.125f);  // centre of a level-0 texel
    const float level0 = t.sample_lod(uv, 0.0f, tri).r;
    const float level2 = t.sample_lod(uv, 2.0f, tri).r;
    EXPECT_NEAR(level2, 0.5f, 0.003f);                           // the 1 x 1 level is the mean
    EXPECT_NEAR(t.sample_lod(uv, 1.5f, tri).r, 0.5f * (t.sample_lod(uv, 1.0f, tri).r + level2), 1e-6f);
    EXPECT_NEAR(t.sample_lod(uv, 10.0f, tri).r, level2, 1e-6f);  // beyond the last level: the last level
    EXPECT_NEAR(t.sample_lod(uv, -1.0f, tri).r, level0, 1e-6f);  // magnification: level 0
    // Nearest and Bilinear ignore the lod: they have no mip chain (GL_NEAREST, GL_LINEAR).
    EXPECT_EQ(t.sample_lod(uv, 2.0f, sampler(TextureFilter::Bilinear)), t.sample(uv, sampler(TextureFilter::Bilinear)));
}

TEST(Texture, LodFromScreenSpaceDerivatives) {
    const Texture2D t(raster::Image<Rgba8>(256, 128));
    // One pixel step covers 1 texel: lod 0; 4 texels: lod 2; the longer axis wins.
    EXPECT_NEAR(t.lod_from_derivatives({1.0f / 256, 0.0f}, {0.0f, 1.0f / 128}), 0.0f, 1e-5f);
    EXPECT_NEAR(t.lod_from_derivatives({4.0f / 256, 0.0f}, {0.0f, 1.0f / 128}), 2.0f, 1e-5f);
    EXPECT_NEAR(t.lod_from_derivatives({0.0f, 0.0f}, {0.0f, 8.0f / 128}), 3.0f, 1e-5f);
    EXPECT_NEAR(t.lod_from_derivatives({3.0f / 256, 4.0f / 128}, {0.0f, 0.0f}), std::log2(5.0f), 1e-5f);
    EXPECT_EQ(t.lod_from_derivatives({0.0f, 0.0f}, {0.0f, 0.0f}), 0.0f);
    EXPECT_EQ(t.level_count(), 9);  // 256x128, 128x64, ..., 2x1, 1x1
    EXPECT_EQ(t.width(8), 1);
    EXPECT_EQ(t.height(7), 1);
}

}  // namespace
