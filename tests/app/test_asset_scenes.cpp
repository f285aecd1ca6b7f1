// Every 2D asset scene (assets/scenes/*.json, listed below, no glob): rendered and compared with its golden PNG in
// tests/golden/, then checked for the property its handout picture is about. RENDU_UPDATE_GOLDEN=1 rewrites the
// goldens from the current code (look at them, enlarged, before committing them).
#include "app/io/image_io.h"
#include "app/io/scene_json.h"
#include "app/render/render_2d.h"
#include "tests/raster/reference_raster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace {
namespace fs = std::filesystem;

const std::vector<std::string> kAssetScenes{
    "gradient_column", "skeleton_main",    "lines_octants",   "wireframe",          "triangle_uniform", "triangle_colors",
    "depth_triangles", "line_handout",     "line_one_pixel",  "scanline_values",    "depth_lines_points",
};

fs::path scene_path(const std::string& name) { return fs::path(RENDU_ASSET_SCENE_DIR) / (name + ".json"); }

app::Frame2D render_asset(const std::string& name) { return app::render_2d(app::load_scene(scene_path(name))); }

bool updating_goldens() {
    const char* update = std::getenv("RENDU_UPDATE_GOLDEN");
    return update != nullptr && std::string(update) == "1";
}

class AssetSceneGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(AssetSceneGolden, MatchesItsGoldenImage) {
    const std::string name = GetParam();
    const app::Rgb8Image actual = app::to_rgb8(render_asset(name).color);
    const fs::path golden = fs::path(RENDU_GOLDEN_DIR) / (name + ".png");
    if (updating_goldens()) {
        app::write_image(golden, actual);
        std::cout << "rewrote " << golden.string() << "\n";
        return;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; run the test with RENDU_UPDATE_GOLDEN=1 to create it";
    const app::Rgb8Image expected = app::read_image(golden);
    ASSERT_EQ(actual.width, expected.width);
    ASSERT_EQ(actual.height, expected.height);
    if (actual.rgb == expected.rgb) return;

    std::size_t differing = 0, first = actual.rgb.size();
    for (std::size_t i = 0; i < actual.rgb.size(); i += 3)
        if (!std::equal(actual.rgb.begin() + static_cast<std::ptrdiff_t>(i), actual.rgb.begin() + static_cast<std::ptrdiff_t>(i + 3),
                        expected.rgb.begin() + static_cast<std::ptrdiff_t>(i))) {
            ++differing;
            first = std::min(first, i / 3);
        }
    const fs::path out = fs::path(RENDU_TEST_OUTPUT_DIR) / (name + ".png");
    fs::create_directories(out.parent_path());
    app::write_image(out, actual);
    FAIL() << name << ": " << differing << " pixels differ from " << golden.string() << ", the first at ("
           << first % static_cast<std::size_t>(actual.width) << ", " << first / static_cast<std::size_t>(actual.width)
           << "); this render is in " << out.string();
}

std::string scene_test_name(const ::testing::TestParamInfo<std::string>& scene) { return scene.param; }
INSTANTIATE_TEST_SUITE_P(AssetScenes, AssetSceneGolden, ::testing::ValuesIn(kAssetScenes), scene_test_name);

// Paints a scene's line, wireframe and triangle draws with the reference algorithms (no raster/ code), in order.
raster::ColorImage paint_reference(const app::Scene& scene) {
    raster::ColorImage image(scene.width, scene.height, scene.background);
    auto plot = [&](const glm::ivec2& p, const raster::Color& c) {
        if (image.contains(p.x, p.y)) image(p.x, p.y) = c;
    };
    // A uniform colour is written as given (the handout's uniform fill), not blended with itself.
    auto plot_as = [&](const raster::Color& uniform) {
        return [&image, uniform](const glm::ivec2& p, const raster::Color&) {
            if (image.contains(p.x, p.y)) image(p.x, p.y) = uniform;
        };
    };
    for (const app::Draw2D& draw : scene.draws) {
        if (const auto* line = std::get_if<app::LineDraw>(&draw)) {
            EXPECT_FALSE(line->z.has_value());
            if (line->c0 == line->c1) reference::for_each_line_pixel(line->p0, line->p1, line->c0, line->c1, plot_as(line->c0));
            else reference::for_each_line_pixel(line->p0, line->p1, line->c0, line->c1, plot);
        } else if (const auto* wire = std::get_if<app::WireframeDraw>(&draw)) {
            for (int e = 0; e < 3; ++e) reference::for_each_line_pixel(wire->p[e], wire->p[(e + 1) % 3], wire->c, wire->c, plot_as(wire->c));
        } else if (const auto* triangle = std::get_if<app::TriangleDraw>(&draw)) {
            EXPECT_FALSE(triangle->z.has_value());
            const bool uniform = triangle->c[0] == triangle->c[1] && triangle->c[1] == triangle->c[2];
            if (uniform)
                reference::for_each_triangle_pixel(triangle->p[0], triangle->p[1], triangle->p[2], triangle->c[0], triangle->c[1],
                                                   triangle->c[2], plot_as(triangle->c[0]));
            else
                reference::for_each_triangle_pixel(triangle->p[0], triangle->p[1], triangle->p[2], triangle->c[0], triangle->c[1],
                                                   triangle->c[2], plot);
        } else {
            ADD_FAILURE() << "paint_reference handles lines, wireframes and triangles without depth only";
        }
    }
    return image;
}

std::size_t changed_pixel_count(const raster::ColorImage& image, const raster::Color& background) {
    return static_cast<std::size_t>(std::count_if(image.data(), image.data() + image.size(), [&](const raster::Color& c) { return c != background; }));
}

// The uniform-colour scenes use channels whose 255 c is not a rounding tie, so their goldens do not depend on the
// last float bit of a blend of c with itself: every pixel is the background or one of the scene's colours, in bytes.
TEST(AssetScenes, UniformColoursComeOutAsTheirBytes) {
    for (const char* name : {"wireframe", "triangle_uniform", "depth_triangles"}) {
        const app::Scene scene = app::load_scene(scene_path(name));
        std::set<std::array<int, 3>> allowed;
        auto bytes_of = [](const raster::Color& c) {
            return std::array<int, 3>{raster::to_byte(c.r), raster::to_byte(c.g), raster::to_byte(c.b)};
        };
        allowed.insert(bytes_of(scene.background));
        for (const app::Draw2D& draw : scene.draws) {
            if (const auto* wire = std::get_if<app::WireframeDraw>(&draw)) allowed.insert(bytes_of(wire->c));
            if (const auto* triangle = std::get_if<app::TriangleDraw>(&draw)) {
                ASSERT_TRUE(triangle->c[0] == triangle->c[1] && triangle->c[1] == triangle->c[2]) << name << ": not uniform";
                allowed.insert(bytes_of(triangle->c[0]));
            }
        }
        const app::Rgb8Image image = app::to_rgb8(app::render_2d(scene).color);
        std::set<std::array<int, 3>> seen;
        for (std::size_t i = 0; i < image.rgb.size(); i += 3) seen.insert({image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]});
        EXPECT_EQ(seen, allowed) << name;
    }
}

TEST(AssetScenes, GradientColumnIsExact) {
    // An 18-pixel column from black to white: alpha_k = k / 17, so pixel k is exactly 15 k in 8 bits.
    const app::Rgb8Image image = app::to_rgb8(render_asset("gradient_column").color);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const bool on_column = x == 20 && y >= 3 && y <= 20;
            const int expected = on_column ? 15 * (y - 3) : 255;
            for (int channel = 0; channel < 3; ++channel)
                ASSERT_EQ(image.rgb[static_cast<std::size_t>(3 * (x + image.width * y) + channel)], expected) << x << "," << y;
        }
}

TEST(AssetScenes, SkeletonMainTruncatesToTheHandoutsImage) {
    const app::Scene scene = app::load_scene(scene_path("skeleton_main"));
    for (const app::Draw2D& draw : scene.draws) EXPECT_TRUE(std::holds_alternative<app::PointDraw>(draw)) << "made of points only";
    const std::string shared = RENDU_SHARED_DIR;
    if (shared.empty()) GTEST_SKIP() << "../shared/seed_data is not beside the source tree";
    const app::Rgb8Image handout =
        app::read_image(fs::path(shared) / "seed_data/reference_images/lbumbolo_Rendering_5A/mon_image_skeleton_main.ppm");
    const raster::ColorImage ours = app::render_2d(scene).color;
    ASSERT_EQ(ours.width(), handout.width);
    ASSERT_EQ(ours.height(), handout.height);
    // The handout's writer truncates 255 c where ours rounds; with its truncation our float image is its image exactly.
    int non_white = 0;
    for (int y = 0; y < ours.height(); ++y)
        for (int x = 0; x < ours.width(); ++x) {
            const raster::Color c = ours(x, y);
            const std::array<int, 3> truncated{static_cast<int>(255.0f * c.r), static_cast<int>(255.0f * c.g), static_cast<int>(255.0f * c.b)};
            const std::size_t i = static_cast<std::size_t>(3 * (x + ours.width() * y));
            const std::array<int, 3> expected{handout.rgb[i], handout.rgb[i + 1], handout.rgb[i + 2]};
            EXPECT_EQ(truncated, expected) << x << "," << y;
            if (expected != std::array<int, 3>{255, 255, 255}) ++non_white;
        }
    EXPECT_EQ(non_white, 37);
}

TEST(AssetScenes, OctantLinesFollowTheBruteForce) {
    const app::Scene scene = app::load_scene(scene_path("lines_octants"));
    const glm::ivec2 centre{15, 15};
    std::set<int> outward, inward;
    for (const app::Draw2D& draw : scene.draws) {
        const auto& line = std::get<app::LineDraw>(draw);
        (line.p0 == centre ? outward : inward).insert(reference::octant_of(line.p0, line.p1));
        EXPECT_TRUE(line.p0 == centre || line.p1 == centre);
        const std::vector<glm::ivec2> pixels = reference::line(line.p0, line.p1);
        EXPECT_EQ(pixels.front(), line.p0);
        EXPECT_EQ(pixels.back(), line.p1);
        for (std::size_t k = 1; k < pixels.size(); ++k) {
            const glm::ivec2 step = pixels[k] - pixels[k - 1];
            EXPECT_EQ(std::max(std::abs(step.x), std::abs(step.y)), 1);
        }
    }
    EXPECT_EQ(outward.size(), 8u) << "every octant drawn from the centre outwards";
    EXPECT_EQ(inward.size(), 8u) << "every octant drawn towards the centre";
    EXPECT_TRUE(app::render_2d(scene).color == paint_reference(scene));
}

// Questions 11 and 12: the handout's line (5,5) -> (12,9), worked by hand from the e/m loop (dx 7, dy 4, e = -7, m = 8).
TEST(AssetScenes, HandoutLineIsItsEightPixels) {
    const app::Scene scene = app::load_scene(scene_path("line_handout"));
    const app::Rgb8Image image = app::to_rgb8(app::render_2d(scene).color);
    const std::set<std::pair<int, int>> expected{{5, 5}, {6, 6}, {7, 6}, {8, 7}, {9, 7}, {10, 8}, {11, 8}, {12, 9}};
    std::set<std::pair<int, int>> black;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(3 * (x + image.width * y));
            const std::array<int, 3> c{image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
            if (c == std::array<int, 3>{0, 0, 0}) black.insert({x, y});
            else EXPECT_EQ(c, (std::array<int, 3>{255, 255, 255})) << x << "," << y;
        }
    EXPECT_EQ(black, expected);
}

// Question 17: a line whose ends coincide is one pixel with alpha 0, so it takes the first colour.
TEST(AssetScenes, OnePixelLineTakesItsFirstColour) {
    const app::Scene scene = app::load_scene(scene_path("line_one_pixel"));
    const auto& line = std::get<app::LineDraw>(scene.draws.at(0));
    ASSERT_EQ(line.p0, line.p1);
    ASSERT_NE(line.c0, line.c1);
    const raster::ColorImage image = app::render_2d(scene).color;
    EXPECT_EQ(changed_pixel_count(image, scene.background), 1u);
    EXPECT_EQ(image(line.p0.x, line.p0.y), line.c0);
}

// Question 20: the values only feed the trace; the picture is the wireframe.
TEST(AssetScenes, ScanlineValuesSceneIsTheHandoutsWireframe) {
    const app::Scene scene = app::load_scene(scene_path("scanline_values"));
    const auto& wire = std::get<app::WireframeDraw>(scene.draws.at(0));
    ASSERT_TRUE(wire.values.has_value());
    EXPECT_EQ(*wire.values, (std::array<float, 3>{0.0f, 1.0f, 2.0f}));
    EXPECT_TRUE(app::render_2d(scene).color == paint_reference(scene));
}

// Questions 27 and 28: depth-tested lines and points. Each pixel shows the nearest primitive over it, whatever the
// order (checked over every order of the six draws), with the depths of the reference line weights.
TEST(AssetScenes, DepthLinesAndPointsShowTheNearest) {
    const app::Scene scene = app::load_scene(scene_path("depth_lines_points"));
    ASSERT_EQ(scene.draws.size(), 6u);
    // The nearest (z, colour) per pixel, from the reference algorithms.
    std::map<std::pair<int, int>, std::vector<std::pair<float, raster::Color>>> over;
    for (const app::Draw2D& draw : scene.draws) {
        if (const auto* line = std::get_if<app::LineDraw>(&draw)) {
            ASSERT_TRUE(line->z.has_value());
            reference::for_each_line_pixel(line->p0, line->p1, glm::vec4(line->c0, (*line->z)[0]), glm::vec4(line->c1, (*line->z)[1]),
                                           [&](const glm::ivec2& p, const glm::vec4& v) { over[{p.x, p.y}].push_back({v.w, raster::Color(v)}); });
        } else {
            const auto& point = std::get<app::PointDraw>(draw);
            ASSERT_TRUE(point.z.has_value());
            over[{point.p.x, point.p.y}].push_back({*point.z, point.c});
        }
    }
    raster::ColorImage expected(scene.width, scene.height, scene.background);
    int contested = 0;
    for (auto& [pixel, candidates] : over) {
        std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (std::size_t k = 1; k < candidates.size(); ++k)
            ASSERT_NE(candidates[k].first, candidates[0].first) << "a depth tie at " << pixel.first << "," << pixel.second;
        if (candidates.size() > 1) ++contested;
        expected(pixel.first, pixel.second) = candidates.front().second;
    }
    EXPECT_EQ(contested, 6) << "red and blue cross at one pixel, the diagonal shares two with red and one with blue, two points lie on red";

    const app::Frame2D frame = app::render_2d(scene);
    EXPECT_TRUE(frame.color == expected);
    EXPECT_EQ(frame.color(8, 20), raster::Color(0.8f, 0.6f, 0.0f)) << "the point in front of the red line";
    EXPECT_NE(frame.color(30, 20), raster::Color(0.0f)) << "the black point lies behind the red line";
    EXPECT_EQ(frame.color(30, 30), raster::Color(0.6f, 0.2f, 0.8f)) << "a lone point";

    std::array<std::size_t, 6> order{0, 1, 2, 3, 4, 5};
    int permutations = 0;
    do {
        app::Scene permuted = scene;
        for (std::size_t i = 0; i < order.size(); ++i) permuted.draws[i] = scene.draws[order[i]];
        const app::Frame2D other = app::render_2d(permuted);
        ASSERT_TRUE(other.color == frame.color && other.depth == frame.depth) << "order " << order[0] << order[1] << order[2] << order[3]
                                                                              << order[4] << order[5];
        ++permutations;
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_EQ(permutations, 720);
}

TEST(AssetScenes, WireframeIsItsThreeEdges) {
    const app::Scene scene = app::load_scene(scene_path("wireframe"));
    const raster::ColorImage image = app::render_2d(scene).color;
    EXPECT_TRUE(image == paint_reference(scene));
    EXPECT_GT(changed_pixel_count(image, scene.background), 40u);
}

TEST(AssetScenes, UniformTrianglesAreTheirSpans) {
    const app::Scene scene = app::load_scene(scene_path("triangle_uniform"));
    const raster::ColorImage image = app::render_2d(scene).color;
    EXPECT_TRUE(image == paint_reference(scene));
    // The handout triangle alone: its pixel count is the sum of its row spans.
    std::size_t span_pixels = 0;
    for (const auto& [y, ends] : reference::scanline<float>({15, 12}, {2, 17}, {6, 3}, 0.0f, 0.0f, 0.0f))
        span_pixels += static_cast<std::size_t>(ends.right.x - ends.left.x + 1);
    std::size_t red = 0;
    const app::Rgb8Image bytes = app::to_rgb8(image);
    for (std::size_t i = 0; i < bytes.rgb.size(); i += 3)
        if (bytes.rgb[i] == 255 && bytes.rgb[i + 1] == 0 && bytes.rgb[i + 2] == 0) ++red;
    EXPECT_EQ(red, span_pixels);
}

TEST(AssetScenes, ColourTriangleHasPureColoursAtItsVertices) {
    const app::Scene scene = app::load_scene(scene_path("triangle_colors"));
    const raster::ColorImage image = app::render_2d(scene).color;
    EXPECT_TRUE(image == paint_reference(scene));
    EXPECT_EQ(image(15, 12), raster::Color(1, 0, 0));
    EXPECT_EQ(image(2, 17), raster::Color(0, 1, 0));
    EXPECT_EQ(image(6, 3), raster::Color(0, 0, 1));
}

TEST(AssetScenes, DepthTrianglesDoNotDependOnDrawingOrder) {
    const app::Scene scene = app::load_scene(scene_path("depth_triangles"));
    ASSERT_EQ(scene.draws.size(), 3u);
    // Each triangle alone: no pixel where two of them have the same depth, and each is in front somewhere.
    std::array<raster::DepthImage, 3> alone;
    for (int i = 0; i < 3; ++i) {
        app::Scene one = scene;
        one.draws = {scene.draws[static_cast<std::size_t>(i)]};
        ASSERT_TRUE(std::get<app::TriangleDraw>(one.draws[0]).z.has_value());
        alone[static_cast<std::size_t>(i)] = app::render_2d(one).depth;
    }
    std::array<int, 3> in_front{0, 0, 0};
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            std::vector<std::pair<float, int>> covering;  // (depth, triangle) of the triangles over this pixel
            for (int i = 0; i < 3; ++i)
                if (const float zi = alone[static_cast<std::size_t>(i)](x, y); zi != 1.0f) covering.push_back({zi, i});
            std::sort(covering.begin(), covering.end());
            for (std::size_t k = 1; k < covering.size(); ++k)
                ASSERT_NE(covering[k].first, covering[k - 1].first) << "a depth tie at " << x << "," << y;
            if (covering.size() >= 2) ++in_front[static_cast<std::size_t>(covering.front().second)];
        }
    for (int i = 0; i < 3; ++i) EXPECT_GT(in_front[static_cast<std::size_t>(i)], 20) << "triangle " << i << " is never in front of another";

    const app::Frame2D reference_frame = app::render_2d(scene);
    std::array<std::size_t, 3> order{0, 1, 2};
    int permutations = 0;
    do {
        app::Scene permuted = scene;
        for (std::size_t i = 0; i < 3; ++i) permuted.draws[i] = scene.draws[order[i]];
        const app::Frame2D frame = app::render_2d(permuted);
        EXPECT_TRUE(frame.color == reference_frame.color) << "order " << order[0] << order[1] << order[2];
        EXPECT_TRUE(frame.depth == reference_frame.depth) << "order " << order[0] << order[1] << order[2];
        ++permutations;
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_EQ(permutations, 6);
}

}  // namespace
