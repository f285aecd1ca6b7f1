// The exact buffers of --aov (app/render/aov.h): ids that hold exactly the frame's meshes and the background at 1 and
// 4 samples, depth and coverage that line up with the colour frame bit for bit, depth that agrees with --trace-pixel
// and with the rebuilt positions, unit normals, and files that read back as written.
#include "app/headless/aov_files.h"
#include "app/io/exr_io.h"
#include "app/io/image_io.h"
#include "app/render/aov.h"
#include "app/render/renderer.h"
#include "app/render/trace_3d.h"
#include "app/scene/camera.h"
#include "app/scene/error.h"
#include "app/scene/procedural_meshes.h"

#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>

#include <stb_image.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using app::Aov;
using app::AovBuffers;
using app::AovSet;

AovSet all_buffers() {
    AovSet set;
    for (const auto& [name, aov] : app::kAovNames) set.add(aov);
    return set;
}

// Two meshes: a sphere in front of a wide floor, seen from above and aside, with background around both.
app::Scene two_meshes(int msaa = 1, app::DepthMode depth = app::DepthMode::Standard, bool perspective = true) {
    app::Scene scene;
    scene.name = "two_meshes";
    scene.width = 160;
    scene.height = 120;
    app::Mesh floor = app::make_plane(3.0f, 4);
    floor.world_from_model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.6f, 0.0f));
    app::Mesh sphere = app::make_uv_sphere(12, 24, 0.5f);
    scene.model.meshes = {floor, sphere};
    scene.camera.azimuth_deg = 20.0f;
    scene.camera.elevation_deg = 25.0f;
    scene.camera.distance = 4.0f;
    scene.camera.perspective = perspective;
    scene.camera.ortho_height = 3.0f;
    scene.settings.msaa = msaa;
    scene.settings.depth = depth;
    scene.settings.threads = 2;
    return scene;
}

AovBuffers render(const app::Scene& scene, AovSet set, raster::Framebuffer* visibility = nullptr) {
    return app::render_aovs(scene, scene.camera, scene.settings, scene.width, scene.height, set, visibility);
}

class AovSamples : public testing::TestWithParam<int> {};

TEST_P(AovSamples, IdsHoldExactlyTheTwoMeshesAndTheBackground) {
    const app::Scene scene = two_meshes(GetParam());
    const AovBuffers b = render(scene, all_buffers());
    std::set<std::uint32_t> meshes;
    std::size_t covered = 0;
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            const std::uint32_t mesh = b.mesh_id(x, y), triangle = b.triangle_id(x, y);
            meshes.insert(mesh);
            ASSERT_EQ(b.covered(x, y) != 0, mesh != app::kNoId) << x << "," << y;
            if (mesh == app::kNoId) {
                ASSERT_EQ(triangle, app::kNoId) << x << "," << y;
                ASSERT_TRUE(std::isinf(b.depth(x, y))) << x << "," << y;
                continue;
            }
            ++covered;
            ASSERT_LT(triangle, scene.model.meshes[mesh].triangles.size()) << x << "," << y;
        }
    EXPECT_EQ(meshes, (std::set<std::uint32_t>{0, 1, app::kNoId}));
    const std::size_t pixels = static_cast<std::size_t>(scene.width) * static_cast<std::size_t>(scene.height);
    EXPECT_GT(covered, pixels / 10);  // the sphere alone covers about a twentieth
    EXPECT_LT(covered, pixels);
}

// The visibility pass draws what the colour pass drew: its depth is the colour frame's, bit for bit, and the pixels
// it covers are those whose depth the colour pass wrote.
TEST_P(AovSamples, DepthAndCoverageLineUpWithTheColourFrame) {
    for (const app::DepthMode mode : {app::DepthMode::Standard, app::DepthMode::Reversed}) {
        const app::Scene scene = two_meshes(GetParam(), mode);
        raster::Framebuffer colour, visibility;
        app::render_frame(scene, scene.camera, scene.settings, colour);
        const AovBuffers b = render(scene, all_buffers(), &visibility);
        const float cleared = mode == app::DepthMode::Reversed ? 0.0f : 1.0f;
        ASSERT_EQ(colour.depth.size(), visibility.depth.size());
        for (std::size_t i = 0; i < colour.depth.size(); ++i) {
            ASSERT_EQ(std::bit_cast<std::uint32_t>(colour.depth.data()[i]), std::bit_cast<std::uint32_t>(visibility.depth.data()[i])) << i;
            ASSERT_EQ(b.covered.data()[i] != 0, colour.depth.data()[i] != cleared) << i;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(OneAndFour, AovSamples, testing::Values(1, 4), [](const testing::TestParamInfo<int>& sample_count) { return std::to_string(sample_count.param) + "_samples"; });

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("rendu_test_aov_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

// --trace-pixel finds the front-most triangle at a pixel centre by its own arithmetic (trace_3d.cpp): at 100 random
// covered pixels away from the meshes' outlines, the EXR files name its mesh and triangle, and its window depth gives
// the EXR's distance.
TEST(Aov, ExrIdsAndDepthAgreeWithTracePixel) {
    const app::Scene scene = two_meshes();
    const fs::path frame = scratch("traced.png");
    app::write_aov_files(frame, render(scene, all_buffers()), false);
    const app::ExrImage depth = app::read_exr(app::aov_path(frame, Aov::Depth, ".exr"));
    const app::ExrImage mesh_ids = app::read_exr(app::aov_path(frame, Aov::MeshId, ".exr"));
    const app::ExrImage triangle_ids = app::read_exr(app::aov_path(frame, Aov::TriangleId, ".exr"));
    fs::remove_all(frame.parent_path());
    const auto at = [&](const auto& channel, int x, int y) { return channel[static_cast<std::size_t>(x + scene.width * y)]; };
    const std::vector<std::uint32_t>& mesh = mesh_ids.uints.at("Y");
    const std::vector<std::uint32_t>& triangle = triangle_ids.uints.at("Y");
    const glm::mat4 projection = app::clip_from_view(scene.camera, scene.width, scene.height);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> px(1, scene.width - 2), py(1, scene.height - 2);
    int checked = 0;
    while (checked < 100) {
        const int x = px(rng), y = py(rng);
        // Along a triangle's edge the two rules may pick either neighbour: take pixels whose 3x3 block is one triangle.
        bool inner = at(mesh, x, y) != app::kNoId;
        for (int dy = -1; dy <= 1 && inner; ++dy)
            for (int dx = -1; dx <= 1 && inner; ++dx)
                inner = at(mesh, x + dx, y + dy) == at(mesh, x, y) && at(triangle, x + dx, y + dy) == at(triangle, x, y);
        if (!inner) continue;
        const std::optional<app::FragmentStage> f =
            app::trace_fragment(scene, scene.camera, scene.settings, {scene.width, scene.height}, {x, y});
        ASSERT_TRUE(f) << x << "," << y;
        EXPECT_EQ(f->mesh, at(mesh, x, y)) << x << "," << y;
        EXPECT_EQ(f->triangle, at(triangle, x, y)) << x << "," << y;
        // View z from window depth through the projection: z_ndc = (P22 z + P32) / (-z).
        const double z_ndc = 2.0 * static_cast<double>(f->depth) - 1.0;
        const double distance = static_cast<double>(projection[3][2]) / (z_ndc + static_cast<double>(projection[2][2]));
        EXPECT_NEAR(at(depth.floats.at("Y"), x, y), distance, 1e-4 * distance) << x << "," << y;
        ++checked;
    }
}

// Depth comes from the depth buffer, position from the triangle's corners: at one sample both are at the pixel centre,
// so the position's distance along the view axis is the depth, in every projection and depth mode.
TEST(Aov, DepthIsThePositionsDistanceAlongTheViewAxis) {
    for (const bool perspective : {true, false})
        for (const app::DepthMode mode : {app::DepthMode::Standard, app::DepthMode::Reversed}) {
            const app::Scene scene = two_meshes(1, mode, perspective);
            const AovBuffers b = render(scene, all_buffers());
            const glm::mat4 view = app::view_from_world(scene.camera);
            int checked = 0;
            for (int y = 0; y < scene.height; ++y)
                for (int x = 0; x < scene.width; ++x) {
                    if (!b.covered(x, y)) continue;
                    const float along = -(view * glm::vec4(b.position(x, y), 1.0f)).z;
                    // The depth buffer holds 24 bits of window depth in standard mode: far from the eye a step is wide.
                    ASSERT_NEAR(b.depth(x, y), along, 2e-3f * along) << x << "," << y << (perspective ? " perspective" : " orthographic");
                    ++checked;
                }
            EXPECT_GT(checked, 1000);
        }
}

TEST(Aov, NormalsAreUnitAndFaceTheEye) {
    const app::Scene scene = two_meshes();
    const AovBuffers b = render(scene, all_buffers());
    const glm::mat4 view = app::view_from_world(scene.camera);
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            if (!b.covered(x, y)) {
                ASSERT_EQ(b.normal(x, y), glm::vec3(0.0f));
                continue;
            }
            const glm::vec3 n = b.normal(x, y);
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << x << "," << y;
            const glm::vec3 p(view * glm::vec4(b.position(x, y), 1.0f));
            // Back faces are culled: what is seen faces the eye (the vertex normals bend a little from the faces').
            ASSERT_LT(glm::dot(n, glm::normalize(p)), 0.2f) << x << "," << y;
            if (b.mesh_id(x, y) == 0) {
                ASSERT_NEAR(glm::dot(n, glm::vec3(view * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f))), 1.0f, 1e-5f);
            }
        }
}

TEST(Aov, OnlyTheAskedBuffersAreFilled) {
    AovSet set;
    set.add(Aov::MeshId);
    const AovBuffers b = render(two_meshes(), set);
    EXPECT_EQ(b.mesh_id.width(), 160);
    EXPECT_EQ(b.depth.size(), 0u);
    EXPECT_EQ(b.normal.size(), 0u);
    EXPECT_EQ(b.triangle_id.size(), 0u);
}

TEST(Aov, TooManyTrianglesToNumberIsAnInputError) {
    app::Scene scene = two_meshes();
    scene.model.meshes[0].triangles.resize(std::size_t{1} << 24);
    AovSet set;
    set.add(Aov::MeshId);
    try {
        render(scene, set);
        FAIL() << "no error";
    } catch (const app::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("two_meshes: more than 16777214 triangles"), std::string::npos) << e.what();
    }
}

TEST(AovNames, ListsParseAndUnknownNamesAreNamed) {
    std::string problem;
    const auto set = app::parse_aov_list("depth,mesh_id", problem);
    ASSERT_TRUE(set);
    EXPECT_TRUE(set->has(Aov::Depth) && set->has(Aov::MeshId) && !set->has(Aov::Normal));
    EXPECT_FALSE(app::parse_aov_list("depth,colour", problem));
    EXPECT_EQ(problem, "unknown buffer 'colour'; the buffers are depth, normal, position, uv, mesh_id, triangle_id");
    EXPECT_FALSE(app::parse_aov_list("depth,", problem));
    EXPECT_FALSE(app::parse_aov_list("", problem));
}

TEST(AovFiles, ExrFilesReadBackBitForBit) {
    const app::Scene scene = two_meshes(4);
    const AovBuffers b = render(scene, all_buffers());
    const fs::path frame = scratch("orbit_0003.png");
    const std::vector<fs::path> written = app::write_aov_files(frame, b, true);
    ASSERT_EQ(written.size(), 12u);
    EXPECT_EQ(written.front(), frame.parent_path() / "orbit_0003.depth.exr");
    EXPECT_EQ(written.back(), frame.parent_path() / "orbit_0003.triangle_id.png");

    const app::ExrImage depth = app::read_exr(app::aov_path(frame, Aov::Depth, ".exr"));
    ASSERT_EQ(depth.width, scene.width);
    ASSERT_EQ(depth.height, scene.height);
    ASSERT_EQ(depth.floats.count("Y"), 1u);
    EXPECT_EQ(std::memcmp(depth.floats.at("Y").data(), b.depth.data(), b.depth.size() * sizeof(float)), 0);

    const app::ExrImage normal = app::read_exr(app::aov_path(frame, Aov::Normal, ".exr"));
    for (std::size_t i = 0; i < b.normal.size(); ++i)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(normal.floats.at(std::string(1, "RGB"[c]))[i], b.normal.data()[i][c]) << i;

    const app::ExrImage uv = app::read_exr(app::aov_path(frame, Aov::Uv, ".exr"));
    EXPECT_EQ(uv.floats.size(), 2u);

    for (const Aov id : {Aov::MeshId, Aov::TriangleId}) {
        const app::ExrImage ids = app::read_exr(app::aov_path(frame, id, ".exr"));
        ASSERT_EQ(ids.uints.count("Y"), 1u);
        EXPECT_TRUE(ids.floats.empty());
        const raster::Image<std::uint32_t>& want = id == Aov::MeshId ? b.mesh_id : b.triangle_id;
        EXPECT_EQ(std::memcmp(ids.uints.at("Y").data(), want.data(), want.size() * sizeof(std::uint32_t)), 0);
    }

    // The previews are 16-bit PNGs: gray for depth, RGB for the rest; depth's background is white.
    int w = 0, h = 0, channels = 0;
    stbi_us* gray = stbi_load_16(app::aov_path(frame, Aov::Depth, ".png").c_str(), &w, &h, &channels, 0);
    ASSERT_NE(gray, nullptr);
    EXPECT_EQ(channels, 1);
    EXPECT_EQ(w, scene.width);
    const app::Image16 want = app::aov_preview(b, Aov::Depth);
    EXPECT_EQ(std::memcmp(gray, want.samples.data(), want.samples.size() * 2), 0);
    EXPECT_EQ(gray[0], 65535);  // the corner is background
    stbi_image_free(gray);
    fs::remove_all(frame.parent_path());
}

TEST(AovFiles, AMissingOrMalformedExrIsAnInputErrorNamingIt) {
    const fs::path bad = scratch("bad.exr");
    std::ofstream(bad) << "not an EXR";
    EXPECT_THROW(app::read_exr(bad), app::InputError);
    try {
        app::read_exr(bad);
    } catch (const app::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ": not a readable OpenEXR file", 0), 0u) << e.what();
    }
    EXPECT_THROW(app::read_exr(scratch("none.exr")), app::InputError);
    fs::remove_all(bad.parent_path());
}

}  // namespace
