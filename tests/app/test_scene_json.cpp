// Scene JSON (app/io/scene_json.h) and its rendering (app/render/render_2d.h): the issue's minimal schema parses and renders as
// the raster drawers would, and every malformed variant is an InputError that starts with the file name and names
// the key path.
#include "app/io/json_node.h"
#include "app/io/scene_json.h"
#include "app/render/render_2d.h"
#include "app/scene/error.h"
#include "raster/drawer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cstdio>

#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <unistd.h>

// app::Node keeps references to its JSON value and its file name: it must refuse temporaries, which would dangle.
static_assert(std::is_constructible_v<app::Node, const nlohmann::json&, std::string, const std::string&>);
static_assert(!std::is_constructible_v<app::Node, nlohmann::json&&, std::string, const std::string&>);
static_assert(!std::is_constructible_v<app::Node, const nlohmann::json&, std::string, std::string&&>);
static_assert(!std::is_constructible_v<app::Node, const nlohmann::json&, std::string, const char*>);

namespace {

constexpr const char* kMinimalScene = R"({"size": [40, 25], "background": [1, 1, 1], "draw": [
  {"point": {"p": [20, 10], "c": [1, 1, 0]}},
  {"line": {"p0": [5, 5], "p1": [12, 9], "c0": [1, 0, 0], "c1": [0, 0, 1]}},
  {"wireframe": {"p": [[15, 12], [2, 17], [6, 3]], "c": [0, 0, 0]}},
  {"triangle": {"p": [[15, 12], [2, 17], [6, 3]], "c": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}},
  {"triangle": {"p": [[2, 2], [30, 5], [10, 20]], "c": [0, 0, 1], "z": [0.2, 0.7, -0.5]}}]})";

TEST(SceneJson, MinimalSchemaParses) {
    const app::Scene scene = app::parse_scene(kMinimalScene, "minimal.json");
    EXPECT_EQ(scene.name, "minimal.json");
    EXPECT_EQ(scene.width, 40);
    EXPECT_EQ(scene.height, 25);
    EXPECT_EQ(scene.background, raster::Color(1, 1, 1));
    ASSERT_EQ(scene.draws.size(), 5u);

    const auto& point = std::get<app::PointDraw>(scene.draws[0]);
    EXPECT_EQ(point.p, glm::ivec2(20, 10));
    EXPECT_EQ(point.c, raster::Color(1, 1, 0));
    EXPECT_FALSE(point.z.has_value());

    const auto& line = std::get<app::LineDraw>(scene.draws[1]);
    EXPECT_EQ(line.p0, glm::ivec2(5, 5));
    EXPECT_EQ(line.p1, glm::ivec2(12, 9));
    EXPECT_EQ(line.c0, raster::Color(1, 0, 0));
    EXPECT_EQ(line.c1, raster::Color(0, 0, 1));
    EXPECT_FALSE(line.z.has_value());

    const auto& wireframe = std::get<app::WireframeDraw>(scene.draws[2]);
    EXPECT_EQ(wireframe.p[0], glm::ivec2(15, 12));
    EXPECT_EQ(wireframe.p[1], glm::ivec2(2, 17));
    EXPECT_EQ(wireframe.p[2], glm::ivec2(6, 3));
    EXPECT_EQ(wireframe.c, raster::Color(0, 0, 0));

    const auto& colours = std::get<app::TriangleDraw>(scene.draws[3]);
    EXPECT_EQ(colours.c[0], raster::Color(1, 0, 0));
    EXPECT_EQ(colours.c[1], raster::Color(0, 1, 0));
    EXPECT_EQ(colours.c[2], raster::Color(0, 0, 1));
    EXPECT_FALSE(colours.z.has_value());

    const auto& depth = std::get<app::TriangleDraw>(scene.draws[4]);
    EXPECT_EQ(depth.p[1], glm::ivec2(30, 5));
    for (const raster::Color& c : depth.c) EXPECT_EQ(c, raster::Color(0, 0, 1));  // one colour for all three vertices
    ASSERT_TRUE(depth.z.has_value());
    EXPECT_EQ((*depth.z)[0], 0.2f);
    EXPECT_EQ((*depth.z)[1], 0.7f);
    EXPECT_EQ((*depth.z)[2], -0.5f);
}

TEST(SceneJson, MinimalSchemaRendersLikeTheDrawers) {
    const app::Frame2D frame = app::render_2d(app::parse_scene(kMinimalScene, "minimal.json"));
    raster::ColorImage expected(40, 25, raster::Color(1, 1, 1));
    raster::DepthImage depth(40, 25, 1.0f);
    raster::draw_point(expected, {20, 10}, {1, 1, 0});
    raster::draw_line(expected, {5, 5}, {12, 9}, {1, 0, 0}, {0, 0, 1});
    raster::draw_triangle_wireframe(expected, {15, 12}, {2, 17}, {6, 3}, {0, 0, 0});
    raster::draw_triangle(expected, {15, 12}, {2, 17}, {6, 3}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
    raster::draw_triangle(expected, depth, {2, 2}, {30, 5}, {10, 20}, 0.2f, 0.7f, -0.5f, {0, 0, 1}, {0, 0, 1}, {0, 0, 1});
    EXPECT_TRUE(frame.color == expected);
    EXPECT_TRUE(frame.depth == depth);
    // Spot checks that do not go through the drawers: the depth-tested blue triangle covers the yellow point.
    EXPECT_EQ(frame.color(39, 24), raster::Color(1, 1, 1));
    EXPECT_EQ(frame.color(12, 9), raster::Color(0, 0, 1));
    EXPECT_LT(frame.color(20, 10).r, 0.01f);
    EXPECT_EQ(frame.depth(39, 24), 1.0f);
    EXPECT_LT(frame.depth(10, 20), 0.0f);
}

TEST(SceneJson, ZBufferStartsFarAndDepthPointsTestAgainstIt) {
    const app::Frame2D empty = app::render_2d(app::parse_scene(R"({"size": [7, 3]})", "empty.json"));
    EXPECT_TRUE(empty.depth == raster::DepthImage(7, 3, 1.0f));
    EXPECT_TRUE(empty.color == raster::ColorImage(7, 3, raster::Color(0, 0, 0)));  // default background: black

    const app::Frame2D frame = app::render_2d(app::parse_scene(R"({"size": [4, 1], "draw": [
        {"point": {"p": [0, 0], "c": [1, 0, 0], "z": 0.999}},
        {"point": {"p": [1, 0], "c": [1, 0, 0], "z": 1}},
        {"point": {"p": [2, 0], "c": [1, 0, 0], "z": -1.5}},
        {"point": {"p": [3, 0], "c": [1, 0, 0], "z": -0.5}},
        {"point": {"p": [3, 0], "c": [0, 1, 0], "z": 0.5}}]})",
                                                               "points.json"));
    EXPECT_EQ(frame.color(0, 0), raster::Color(1, 0, 0));
    EXPECT_EQ(frame.color(1, 0), raster::Color(0, 0, 0));  // z = 1 is not nearer than the far plane
    EXPECT_EQ(frame.color(2, 0), raster::Color(0, 0, 0));  // outside [-1, 1]
    EXPECT_EQ(frame.color(3, 0), raster::Color(1, 0, 0));  // the later, farther point is hidden
    EXPECT_EQ(frame.depth(3, 0), -0.5f);
}

TEST(SceneJson, LineColourFormsAndDepth) {
    const app::Scene scene = app::parse_scene(R"({"draw": [
        {"line": {"p0": [0, 0], "p1": [3, 0], "c": [0.5, 0.5, 0.5]}},
        {"line": {"p0": [0, 0], "p1": [3, 0], "c0": [1, 0, 0]}},
        {"line": {"p0": [0, 0], "p1": [3, 0], "c0": [1, 0, 0], "c1": [0, 1, 0], "z0": -0.5, "z1": 0.5}}]})",
                                              "lines.json");
    ASSERT_EQ(scene.draws.size(), 3u);
    EXPECT_EQ(scene.width, 640);  // defaults when "size" is absent
    EXPECT_EQ(scene.height, 480);
    const auto& uniform = std::get<app::LineDraw>(scene.draws[0]);
    EXPECT_EQ(uniform.c0, raster::Color(0.5f, 0.5f, 0.5f));
    EXPECT_EQ(uniform.c1, uniform.c0);
    const auto& only_c0 = std::get<app::LineDraw>(scene.draws[1]);
    EXPECT_EQ(only_c0.c1, raster::Color(1, 0, 0));
    const auto& depth = std::get<app::LineDraw>(scene.draws[2]);
    ASSERT_TRUE(depth.z.has_value());
    EXPECT_EQ((*depth.z)[0], -0.5f);
    EXPECT_EQ((*depth.z)[1], 0.5f);
}

struct Malformed {
    const char* what;
    const char* json;
    const char* message_start;  // after "bad.json: "
};

// The message names the key path; the exact problem text after it is free.
const Malformed kMalformed[] = {
    {"missing key", R"({"draw": [{"point": {"p": [1, 2], "c": [1, 0, 0]}}, {"line": {"p0": [0, 0], "c": [1, 1, 1]}}]})",
     "draw[1].line: missing key 'p1'"},
    {"missing colour", R"({"draw": [{"wireframe": {"p": [[0, 0], [1, 1], [2, 0]]}}]})", "draw[0].wireframe: missing key 'c'"},
    {"wrong type of size", R"({"size": "big"})", "size: "},
    {"wrong type of a number", R"({"size": [40, "25"]})", "size[1]: "},
    {"wrong type of draw", R"({"draw": {"point": {"p": [1, 2], "c": [1, 0, 0]}}})", "draw: "},
    {"wrong type of a colour", R"({"background": "white"})", "background: "},
    {"wrong type of z", R"({"draw": [{"point": {"p": [1, 2], "c": [1, 0, 0], "z": "near"}}]})", "draw[0].point.z: "},
    {"unknown top-level key", R"({"size": [4, 4], "sizes": [4, 4]})", "unknown key 'sizes'"},
    {"unknown primitive key", R"({"draw": [{"point": {"p": [1, 2], "c": [1, 0, 0], "q": 1}}]})", "draw[0].point: unknown key 'q'"},
    {"unknown primitive", R"({"draw": [{"circle": {"p": [1, 2]}}]})", "draw[0]: unknown primitive 'circle'"},
    {"non-integer pixel", R"({"draw": [{"point": {"p": [20.5, 10], "c": [1, 1, 0]}}]})", "draw[0].point.p[0]: "},
    {"non-integer triangle pixel", R"({"draw": [{"triangle": {"p": [[0, 0], [1, 1.25], [2, 0]], "c": [1, 1, 0]}}]})",
     "draw[0].triangle.p[1][1]: "},
    {"pixel with three coordinates", R"({"draw": [{"point": {"p": [1, 2, 3], "c": [1, 1, 0]}}]})", "draw[0].point.p: "},
    {"bad colour length", R"({"draw": [{"point": {"p": [20, 10], "c": [1, 1]}}]})", "draw[0].point.c: "},
    {"bad colour length in a list", R"({"draw": [{"triangle": {"p": [[0, 0], [1, 1], [2, 0]], "c": [[1, 0, 0], [0, 1, 0]]}}]})",
     "draw[0].triangle.c: "},
    {"bad vertex colour", R"({"draw": [{"triangle": {"p": [[0, 0], [1, 1], [2, 0]], "c": [[1, 0, 0], [0, 1], [0, 0, 1]]}}]})",
     "draw[0].triangle.c[1]: "},
    {"two points for a triangle", R"({"draw": [{"triangle": {"p": [[0, 0], [1, 1]], "c": [1, 0, 0]}}]})", "draw[0].triangle.p: "},
    {"zero size", R"({"size": [0, 25]})", "size[0]: "},
    {"huge size", R"({"size": [40, 1000000]})", "size[1]: "},
    {"pixel beyond the classic range", R"({"draw": [{"point": {"p": [1000000000, 0], "c": [1, 0, 0]}}]})", "draw[0].point.p[0]: "},
    {"only z0", R"({"draw": [{"line": {"p0": [0, 0], "p1": [1, 1], "c": [1, 0, 0], "z0": 0}}]})", "draw[0].line: "},
    {"c with c0", R"({"draw": [{"line": {"p0": [0, 0], "p1": [1, 1], "c": [1, 0, 0], "c0": [1, 0, 0]}}]})", "draw[0].line: "},
    {"two values for a triangle", R"({"draw": [{"triangle": {"p": [[0, 0], [1, 1], [2, 0]], "c": [1, 0, 0], "values": [0, 1]}}]})",
     "draw[0].triangle.values: "},
    {"a value that is not a number", R"({"draw": [{"wireframe": {"p": [[0, 0], [1, 1], [2, 0]], "c": [1, 0, 0], "values": [0, "1", 2]}}]})",
     "draw[0].wireframe.values[1]: "},
    {"two primitives in one item", R"({"draw": [{"point": {"p": [0, 0], "c": [1, 0, 0]}, "line": {}}]})", "draw[0]: "},
    {"not an object", R"([1, 2, 3])", ""},
    {"invalid JSON", R"({"size": [40, 25],)", ""},
    {"truncated JSON", R"({"size": [40, 25], "draw": [)", ""},
    {"number past a double", R"({"size": [40, 254e444]})", "number overflow parsing '254e444'"},
};

TEST(SceneJson, EveryMalformedVariantNamesTheFileAndTheKeyPath) {
    for (const Malformed& bad : kMalformed) {
        try {
            app::parse_scene(bad.json, "bad.json");
            ADD_FAILURE() << bad.what << ": no error";
        } catch (const app::InputError& e) {
            const std::string message = e.what();
            const std::string expected_start = std::string("bad.json: ") + bad.message_start;
            EXPECT_EQ(message.rfind(expected_start, 0), 0u) << bad.what << ": '" << message << "' does not start with '" << expected_start << "'";
            if (expected_start.back() == ' ') {
                EXPECT_GT(message.size(), expected_start.size()) << bad.what << ": no problem stated after the key path";
            }
            EXPECT_EQ(message.find('\n'), std::string::npos) << bad.what << ": the message must fit on one line";
        } catch (const std::exception& e) {
            ADD_FAILURE() << bad.what << ": not an InputError: " << e.what();
        }
    }
}

TEST(SceneJson, LoadSceneNamesTheFile) {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("rendu_scene_json_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    const std::filesystem::path good = folder / "good.json", bad = folder / "bad.json", missing = folder / "missing.json";
    std::ofstream(good) << kMinimalScene;
    std::ofstream(bad) << R"({"draw": [{"point": {"p": [20.5, 10], "c": [1, 1, 0]}}]})";

    const app::Scene scene = app::load_scene(good);
    EXPECT_EQ(scene.name, good.string());
    EXPECT_EQ(scene.draws.size(), 5u);
    try {
        app::load_scene(bad);
        ADD_FAILURE() << "no error";
    } catch (const app::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ": draw[0].point.p[0]: ", 0), 0u) << e.what();
    }
    try {
        app::load_scene(missing);
        ADD_FAILURE() << "no error";
    } catch (const app::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(missing.string() + ": ", 0), 0u) << e.what();
    }
    std::filesystem::remove_all(folder);
}

}  // namespace

namespace {

// Two triangles sharing vertex 0, one with eight times the other's area, at right angles to each other: the area
// weighting leans the shared normal towards the big one, the handout's unit average splits the angle.
const char* kTwoFacesScene = R"({"meshes": [{"triangles": {
    "positions": [[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, 1], [0, 1, 0]],
    "indices": [[0, 1, 2], [0, 4, 3]]}, "normals": "%s"}]})";

glm::vec3 shared_normal(const char* weighting) {
    char text[512];
    std::snprintf(text, sizeof text, kTwoFacesScene, weighting);
    return app::parse_scene(text, "normals.json").model.meshes.at(0).normals.at(0);
}

}  // namespace

TEST(SceneJson, NormalsKeyRecomputesThemAreaWeightedOrAsTheHandoutsUnitAverage) {
    // Face normals: +Z (area 8) and +X (area 0.5).
    const glm::vec3 area = shared_normal("area"), unit = shared_normal("unit_average");
    const glm::vec3 want_area = glm::normalize(glm::vec3(0.5f, 0.0f, 8.0f));
    const glm::vec3 want_unit = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
    EXPECT_NEAR(glm::length(area - want_area), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(unit - want_unit), 0.0f, 1e-6f);
    EXPECT_THROW(shared_normal("smooth"), app::InputError);
}
