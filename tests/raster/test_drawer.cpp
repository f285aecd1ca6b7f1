// The drawers (raster/drawer.h): clipping (drawing partly outside equals drawing on a larger image and cropping; wholly
// outside changes nothing), filled triangles against the brute-force scanline, and the z-buffer rules: order
// independence without ties, z outside [-1, 1] never drawn, z < stored to pass.
#include "raster/drawer.h"
#include "tests/raster/reference_raster.h"

#include <gtest/gtest.h>

#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace {

using raster::Color;
using raster::ColorImage;
using raster::DepthImage;

constexpr int kWidth = 40, kHeight = 25;
const Color kBackground{0.25f, 0.5f, 0.75f};

template <class T>
raster::Image<T> crop(const raster::Image<T>& big, const glm::ivec2& origin, int width, int height) {
    raster::Image<T> out(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) out(x, y) = big(origin.x + x, origin.y + y);
    return out;
}

// One primitive of every drawer, with random geometry: the same call is made on the small image and, shifted by
// an offset, on a large image that holds it whole.
struct Primitive {
    int kind;  // 0 point, 1 line, 2 two-colour line, 3 wireframe, 4 triangle, 5 three-colour triangle, 6.. depth-tested
    std::array<glm::ivec2, 3> p;
    std::array<Color, 3> c;
    std::array<float, 3> z;

    void draw(ColorImage& image, DepthImage& depth, const glm::ivec2& shift) const {
        const glm::ivec2 a = p[0] + shift, b = p[1] + shift, d = p[2] + shift;
        switch (kind) {
            case 0: raster::draw_point(image, a, c[0]); break;
            case 1: raster::draw_line(image, a, b, c[0]); break;
            case 2: raster::draw_line(image, a, b, c[0], c[1]); break;
            case 3: raster::draw_triangle_wireframe(image, a, b, d, c[0]); break;
            case 4: raster::draw_triangle(image, a, b, d, c[0]); break;
            case 5: raster::draw_triangle(image, a, b, d, c[0], c[1], c[2]); break;
            case 6: raster::draw_point(image, depth, a, z[0], c[0]); break;
            case 7: raster::draw_line(image, depth, a, b, z[0], z[1], c[0], c[1]); break;
            default: raster::draw_triangle(image, depth, a, b, d, z[0], z[1], z[2], c[0], c[1], c[2]); break;
        }
    }
};

Primitive random_primitive(std::mt19937& random, int lo, int hi) {
    std::uniform_int_distribution<int> kind(0, 8), coordinate(lo, hi);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), depth(-1.2f, 1.2f);
    Primitive prim{kind(random), {}, {}, {}};
    for (int i = 0; i < 3; ++i) {
        prim.p[i] = {coordinate(random), coordinate(random)};
        prim.c[i] = {unit(random), unit(random), unit(random)};
        prim.z[i] = depth(random);
    }
    return prim;
}

TEST(DrawerClipping, PartlyOutsideEqualsDrawingLargerAndCropping) {
    const glm::ivec2 shift{100, 100};
    std::mt19937 random(5);
    for (int trial = 0; trial < 300; ++trial) {
        ColorImage small(kWidth, kHeight, kBackground), large(240, 230, kBackground);
        DepthImage small_depth(kWidth, kHeight, 1.0f), large_depth(240, 230, 1.0f);
        std::vector<Primitive> drawn;
        for (int i = 0; i < 6; ++i) {
            drawn.push_back(random_primitive(random, -60, 100));
            ASSERT_NO_THROW(drawn.back().draw(small, small_depth, {0, 0}));
            drawn.back().draw(large, large_depth, shift);
        }
        ASSERT_TRUE(crop(large, shift, kWidth, kHeight) == small) << "trial " << trial << ", kinds " << drawn[0].kind << drawn[1].kind
                                                                  << drawn[2].kind << drawn[3].kind << drawn[4].kind << drawn[5].kind;
        ASSERT_TRUE(crop(large_depth, shift, kWidth, kHeight) == small_depth) << "trial " << trial;
    }
}

TEST(DrawerClipping, ShapesAroundTheImageCornersAndEdges) {
    // Hand-picked: each crosses one or two image borders, including the last row and column exactly.
    const glm::ivec2 shift{100, 100};
    const std::vector<std::array<glm::ivec2, 3>> shapes{
        {{{-5, -5}, {10, 3}, {3, 12}}},   {{{35, -4}, {44, 6}, {30, 10}}}, {{{39, 24}, {50, 30}, {30, 30}}},
        {{{-10, 12}, {50, 12}, {20, 13}}}, {{{20, -10}, {21, 40}, {19, 12}}}, {{{-3, 24}, {42, 24}, {20, 26}}},
    };
    for (const auto& s : shapes)
        for (int kind = 0; kind <= 8; ++kind) {
            const Primitive prim{kind, s, {Color{1, 0, 0}, Color{0, 1, 0}, Color{0, 0, 1}}, {-0.5f, 0.25f, 0.75f}};
            ColorImage small(kWidth, kHeight, kBackground), large(240, 230, kBackground);
            DepthImage small_depth(kWidth, kHeight, 1.0f), large_depth(240, 230, 1.0f);
            ASSERT_NO_THROW(prim.draw(small, small_depth, {0, 0}));
            prim.draw(large, large_depth, shift);
            EXPECT_TRUE(crop(large, shift, kWidth, kHeight) == small) << "kind " << kind << " at " << s[0].x << "," << s[0].y;
            EXPECT_TRUE(crop(large_depth, shift, kWidth, kHeight) == small_depth) << "kind " << kind;
            const bool is_point = kind == 0 || kind == 6;  // only p0, outside in most of these shapes
            if (!is_point) {
                EXPECT_FALSE(small == ColorImage(kWidth, kHeight, kBackground)) << "kind " << kind << ": the shape should reach the image";
            }
        }
}

TEST(DrawerClipping, WhollyOutsideChangesNothing) {
    constexpr int big = 1 << 27;
    const std::vector<std::array<glm::ivec2, 3>> outside{
        {{{40, 0}, {60, 24}, {45, 10}}},          {{{-1, -1}, {-30, 24}, {-5, 50}}},      {{{0, 25}, {39, 40}, {20, 60}}},
        {{{0, -1}, {39, -1}, {20, -30}}},         {{{-big, -big}, {big, -big}, {0, -1}}}, {{{big, -big}, {big, big}, {40, 0}}},
        {{{-big, 25}, {big, 25}, {0, big}}},      {{{-50, -50}, {-40, 100}, {-1, 30}}},   {{{41, -3}, {1000, 30}, {41, 28}}},
        // Around the image without touching it: the bounding box covers it, the triangle does not.
        {{{-1, 100}, {100, -1}, {500, 500}}},
    };
    for (const auto& s : outside)
        for (int kind = 0; kind <= 8; ++kind) {
            const Primitive prim{kind, s, {Color{1, 0, 0}, Color{0, 1, 0}, Color{0, 0, 1}}, {-0.5f, 0.25f, 0.75f}};
            ColorImage image(kWidth, kHeight, kBackground);
            DepthImage depth(kWidth, kHeight, 1.0f);
            ASSERT_NO_THROW(prim.draw(image, depth, {0, 0})) << "kind " << kind;
            EXPECT_TRUE(image == ColorImage(kWidth, kHeight, kBackground)) << "kind " << kind << " at " << s[0].x << "," << s[0].y;
            EXPECT_TRUE(depth == DepthImage(kWidth, kHeight, 1.0f)) << "kind " << kind;
        }
}

TEST(DrawerClipping, HugeTriangleAroundTheImageFillsEveryPixel) {
    constexpr int big = 1 << 27;
    ColorImage image(kWidth, kHeight, kBackground);
    const Color c{0.5f, 0.0f, 1.0f};
    ASSERT_NO_THROW(raster::draw_triangle(image, {-big, -big}, {big, 0}, {-big, big}, c));
    EXPECT_TRUE(image == ColorImage(kWidth, kHeight, c));
    DepthImage depth(kWidth, kHeight, 1.0f);
    ColorImage depth_tested(kWidth, kHeight, kBackground);
    ASSERT_NO_THROW(raster::draw_triangle(depth_tested, depth, {-big, -big}, {big, 0}, {-big, big}, 0.0f, 0.0f, 0.0f, c, c, c));
    EXPECT_TRUE(depth_tested == ColorImage(kWidth, kHeight, c));
    EXPECT_TRUE(depth == DepthImage(kWidth, kHeight, 0.0f));
}

// The pixels the reference fills for a triangle, and their reference colours.
std::map<std::pair<int, int>, Color> reference_triangle(const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p2, const Color& c0,
                                                        const Color& c1, const Color& c2) {
    std::map<std::pair<int, int>, Color> pixels;
    reference::for_each_triangle_pixel(p0, p1, p2, c0, c1, c2, [&](const glm::ivec2& p, const Color& c) { pixels[{p.x, p.y}] = c; });
    return pixels;
}

std::set<std::pair<int, int>> changed_pixels(const ColorImage& image, const Color& background) {
    std::set<std::pair<int, int>> changed;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (image(x, y) != background) changed.insert({x, y});
    return changed;
}

TEST(DrawTriangle, UniformPixelSetIsTheUnionOfTheSpans) {
    std::mt19937 random(9);
    std::uniform_int_distribution<int> coordinate(0, 59);
    std::vector<std::array<glm::ivec2, 3>> triangles{{{{15, 12}, {2, 17}, {6, 3}}}};
    for (int i = 0; i < 200; ++i)
        triangles.push_back({{{coordinate(random), coordinate(random)}, {coordinate(random), coordinate(random)}, {coordinate(random), coordinate(random)}}});
    const Color background{1, 1, 1}, c{0, 0, 0};
    for (const auto& t : triangles) {
        ColorImage image(60, 60, background);
        raster::draw_triangle(image, t[0], t[1], t[2], c);
        std::set<std::pair<int, int>> spans;
        for (const auto& [y, ends] : reference::scanline(t[0], t[1], t[2], 0.0f, 0.0f, 0.0f))
            for (int x = ends.left.x; x <= ends.right.x; ++x) spans.insert({x, y});
        ASSERT_EQ(changed_pixels(image, background), spans) << t[0].x << "," << t[0].y << " " << t[1].x << "," << t[1].y << " " << t[2].x
                                                            << "," << t[2].y;

        // The wireframe lies inside the filled triangle: every edge pixel is between its row's ends.
        ColorImage wire(60, 60, background);
        raster::draw_triangle_wireframe(wire, t[0], t[1], t[2], c);
        const auto edges = changed_pixels(wire, background);
        EXPECT_TRUE(std::includes(spans.begin(), spans.end(), edges.begin(), edges.end()));
    }
}

TEST(DrawTriangle, HandoutColourTriangleMatchesTheReferenceExactly) {
    const glm::ivec2 p0{15, 12}, p1{2, 17}, p2{6, 3};
    const Color red{1, 0, 0}, green{0, 1, 0}, blue{0, 0, 1}, background{1, 1, 1};
    ColorImage image(20, 20, background);
    raster::draw_triangle(image, p0, p1, p2, red, green, blue);
    const auto expected = reference_triangle(p0, p1, p2, red, green, blue);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
            const auto it = expected.find({x, y});
            EXPECT_EQ(image(x, y), it == expected.end() ? background : it->second) << x << "," << y;
        }
    EXPECT_EQ(image(15, 12), red);
    EXPECT_EQ(image(2, 17), green);
    EXPECT_EQ(image(6, 3), blue);
}

TEST(DrawLine, TwoColourLineMatchesTheReferenceExactly) {
    ColorImage image(kWidth, kHeight, kBackground);
    const Color c0{1, 0, 0}, c1{0, 0, 1};
    raster::draw_line(image, {5, 5}, {12, 9}, c0, c1);
    ColorImage expected(kWidth, kHeight, kBackground);
    reference::for_each_line_pixel(glm::ivec2{5, 5}, glm::ivec2{12, 9}, c0, c1, [&](const glm::ivec2& p, const Color& c) { expected(p.x, p.y) = c; });
    EXPECT_TRUE(image == expected);
    EXPECT_EQ(image(5, 5), c0);
    EXPECT_EQ(image(12, 9), c1);
}

// A uniform colour must come out as that colour: 0.3 and 0.7 sit exactly on an output rounding tie (76.5, 178.5),
// so a blend (1 - a) c + a c that is one ulp off turns into a different byte.
const Color kTieColour{0.5f, 0.3f, 0.7f};

std::set<std::pair<int, int>> pixels_not(const ColorImage& image, const Color& expected, const Color& background) {
    std::set<std::pair<int, int>> wrong;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (image(x, y) != background && image(x, y) != expected) wrong.insert({x, y});
    return wrong;
}

TEST(DrawLine, UniformColourIsExactlyThatColour) {
    // Pins a fixed bug: delegating to draw_line(..., c, c) made (1 - a) c + a c off
    // by an ulp at some pixels: on (3,4) -> (57,31), 3 of 55 pixels, the first (11, 8) with blue 0.699999928 instead
    // of 0.699999988, written 178 instead of 179.
    const Color background{0, 0, 0};
    ColorImage image(60, 60, background);
    raster::draw_line(image, {3, 4}, {57, 31}, kTieColour);
    raster::draw_triangle_wireframe(image, {5, 50}, {55, 38}, {30, 58}, kTieColour);
    EXPECT_GT(changed_pixels(image, background).size(), 100u);
    EXPECT_EQ(pixels_not(image, kTieColour, background).size(), 0u);
}

TEST(DrawTriangle, UniformColourIsExactlyThatColour) {
    // Pins a fixed bug: delegating to the three-colour version, whose blends
    // of c with itself are off by an ulp at some pixels: for (3,4) (57,20) (15,55), 154 of 1359 pixels, the first
    // (6, 5) with blue 0.699999928, written 178 instead of 179 (or green 76 instead of 77). The handout's uniform
    // fill (question 24) writes c itself.
    const Color background{0, 0, 0};
    ColorImage image(60, 60, background);
    raster::draw_triangle(image, {3, 4}, {57, 20}, {15, 55}, kTieColour);
    EXPECT_GT(changed_pixels(image, background).size(), 1000u);
    EXPECT_EQ(pixels_not(image, kTieColour, background).size(), 0u);
}

// Three mutually intersecting triangles (the picture of depth_triangles.json): each is in front somewhere and behind
// somewhere else, so the z-buffer, not the drawing order, decides what is seen.
struct DepthTriangle {
    std::array<glm::ivec2, 3> p;
    std::array<float, 3> z;
    Color c;
};
const std::array<DepthTriangle, 3> kCrossingTriangles{{
    {{{{4, 6}, {56, 18}, {14, 54}}}, {-0.8f, 0.7f, 0.3f}, Color{0.85f, 0.2f, 0.2f}},
    {{{{56, 4}, {44, 56}, {4, 28}}}, {-0.75f, 0.65f, 0.35f}, Color{0.2f, 0.8f, 0.35f}},
    {{{{30, 58}, {6, 10}, {58, 40}}}, {-0.7f, 0.6f, 0.4f}, Color{0.2f, 0.35f, 0.85f}},
}};

void draw_depth(ColorImage& image, DepthImage& depth, const DepthTriangle& t) {
    raster::draw_triangle(image, depth, t.p[0], t.p[1], t.p[2], t.z[0], t.z[1], t.z[2], t.c, t.c, t.c);
}

TEST(DepthBuffer, CrossingTrianglesDoNotDependOnDrawingOrder) {
    constexpr int size = 62;
    // Each triangle alone: its depth per pixel, to check there are no ties and that every pair really crosses.
    std::array<DepthImage, 3> alone;
    std::array<ColorImage, 3> alone_color;  // interpolated even when uniform: (1 - a) c + a c may differ from c by an ulp
    for (int i = 0; i < 3; ++i) {
        alone_color[i] = ColorImage(size, size, kBackground);
        alone[i] = DepthImage(size, size, 1.0f);
        draw_depth(alone_color[i], alone[i], kCrossingTriangles[i]);
    }
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
            int i_in_front = 0, j_in_front = 0;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const float zi = alone[i](x, y), zj = alone[j](x, y);
                    if (zi == 1.0f || zj == 1.0f) continue;  // not both covered
                    ASSERT_NE(zi, zj) << "a tie at " << x << "," << y << ": pick other depths";
                    (zi < zj ? i_in_front : j_in_front)++;
                }
            EXPECT_GT(i_in_front, 20) << i << " never in front of " << j;
            EXPECT_GT(j_in_front, 20) << j << " never in front of " << i;
        }

    std::array<int, 3> order{0, 1, 2};
    ColorImage first_color;
    DepthImage first_depth;
    int permutations = 0;
    do {
        ColorImage image(size, size, kBackground);
        DepthImage depth(size, size, 1.0f);
        for (int i : order) draw_depth(image, depth, kCrossingTriangles[i]);
        if (permutations++ == 0) {
            first_color = image;
            first_depth = depth;
            // The result is the nearest fragment of the three, colour and depth.
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    int nearest = -1;
                    float z = 1.0f;
                    for (int i = 0; i < 3; ++i)
                        if (alone[i](x, y) < z) z = alone[i](x, y), nearest = i;
                    EXPECT_EQ(depth(x, y), z) << x << "," << y;
                    EXPECT_EQ(image(x, y), nearest < 0 ? kBackground : alone_color[nearest](x, y)) << x << "," << y;
                }
        } else {
            EXPECT_TRUE(image == first_color) << "order " << order[0] << order[1] << order[2];
            EXPECT_TRUE(depth == first_depth) << "order " << order[0] << order[1] << order[2];
        }
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_EQ(permutations, 6);
}

TEST(DepthBuffer, DepthOutsideMinusOneToOneIsNeverDrawn) {
    // z runs from -3 to 3 across the triangle: only the band where the interpolated z is in [-1, 1) is drawn
    // (z = 1 fails z < 1 against a fresh buffer).
    const glm::ivec2 p0{0, 0}, p1{39, 0}, p2{20, 24};
    ColorImage image(kWidth, kHeight, kBackground);
    DepthImage depth(kWidth, kHeight, 1.0f);
    const Color c{1, 1, 0};
    raster::draw_triangle(image, depth, p0, p1, p2, -3.0f, 3.0f, 0.0f, c, c, c);
    int drawn = 0, rejected = 0;
    reference::for_each_triangle_pixel(p0, p1, p2, glm::vec4(c, -3.0f), glm::vec4(c, 3.0f), glm::vec4(c, 0.0f),
                                       [&](const glm::ivec2& p, const glm::vec4& v) {
                                           const bool visible = v.w >= -1.0f && v.w < 1.0f;
                                           (visible ? drawn : rejected)++;
                                           EXPECT_EQ(image(p.x, p.y), visible ? c : kBackground) << p.x << "," << p.y << " z " << v.w;
                                           EXPECT_EQ(depth(p.x, p.y), visible ? v.w : 1.0f) << p.x << "," << p.y;
                                       });
    EXPECT_GT(drawn, 50);
    EXPECT_GT(rejected, 50);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            EXPECT_GE(depth(x, y), -1.0f);
            EXPECT_LE(depth(x, y), 1.0f);
        }
}

TEST(DepthBuffer, PointTestIsInsideMinusOneToOneAndStrictlyNearer) {
    struct Case {
        float stored, z;
        bool drawn;
    };
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<Case> cases{
        {1.0f, 0.0f, true},          {1.0f, -1.0f, true},         {1.0f, 1.0f, false},         {2.0f, 1.0f, true},
        {2.0f, std::nextafter(1.0f, 2.0f), false}, {5.0f, -std::nextafter(1.0f, 2.0f), false}, {0.5f, 0.5f, false},
        {0.5f, std::nextafter(0.5f, 0.0f), true},  {1.0f, nan, false},            {1.0f, -1.5f, false},
    };
    for (const Case& t : cases) {
        ColorImage image(3, 3, kBackground);
        DepthImage depth(3, 3, t.stored);
        raster::draw_point(image, depth, {1, 1}, t.z, Color{1, 0, 0});
        EXPECT_EQ(image(1, 1) == Color(1, 0, 0), t.drawn) << "z " << t.z << " over " << t.stored;
        EXPECT_EQ(depth(1, 1), t.drawn ? t.z : t.stored);
        EXPECT_EQ(raster::depth_test_classic(t.z, t.stored), t.drawn);
    }
}

TEST(DepthBuffer, DepthLineInterpolatesZAndRespectsTheBuffer) {
    ColorImage image(kWidth, kHeight, kBackground);
    DepthImage depth(kWidth, kHeight, 1.0f);
    // A wall at z = 0 over the right half: the line from z = -1 to z = 1 passes in front, then behind it.
    for (int y = 0; y < kHeight; ++y)
        for (int x = 20; x < kWidth; ++x) depth(x, y) = 0.0f;
    raster::draw_line(image, depth, {0, 12}, {39, 12}, -1.0f, 1.0f, Color{1, 0, 0}, Color{0, 0, 1});
    reference::for_each_line_pixel(glm::ivec2{0, 12}, glm::ivec2{39, 12}, glm::vec4(1, 0, 0, -1), glm::vec4(0, 0, 1, 1),
                                   [&](const glm::ivec2& p, const glm::vec4& v) {
                                       const float wall = p.x >= 20 ? 0.0f : 1.0f;
                                       const bool visible = reference::depth_passes(v.w, wall);
                                       EXPECT_EQ(image(p.x, p.y), visible ? Color(v) : kBackground) << p.x;
                                       EXPECT_EQ(depth(p.x, p.y), visible ? v.w : wall) << p.x;
                                   });
    EXPECT_NE(image(0, 12), kBackground);
    EXPECT_EQ(image(39, 12), kBackground);
}

}  // namespace
