// The exact buffers of --aov (app/render/aov.h): ids that hold exactly the frame's meshes and the background at 1 and
// 4 samples, depth and coverage that line up with the colour frame, depth that agrees with --trace-pixel and with the
// rebuilt positions, normals that are the colour pass's, and files that read back as written.
#include "app/headless/aov_files.h"
#include "app/io/exr_io.h"
#include "app/io/image_io.h"
#include "app/render/aov.h"
#include "app/render/renderer.h"
#include "app/render/trace_3d.h"
#include "app/scene/camera.h"
#include "app/scene/error.h"
#include "app/scene/procedural_meshes.h"
#include "raster/color.h"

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

struct Rendered {
    raster::Framebuffer colour, visibility;
    AovBuffers buffers;
};

Rendered render(const app::Scene& scene, AovSet set = all_buffers()) {
    Rendered r;
    app::render_frame(scene, scene.camera, scene.settings, r.colour);
    app::render_aovs(scene, scene.camera, scene.settings, r.colour, set, r.buffers, &r.visibility);
    return r;
}

// A pixel whose 3x3 block shows one triangle: away from edges, where two rules may each pick a neighbour.
bool inside_one_triangle(const AovBuffers& b, int x, int y) {
    if (x < 1 || y < 1 || x + 1 >= b.covered.width() || y + 1 >= b.covered.height() || !b.covered(x, y)) return false;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (b.mesh_id(x + dx, y + dy) != b.mesh_id(x, y) || b.triangle_id(x + dx, y + dy) != b.triangle_id(x, y)) return false;
    return true;
}

class AovSamples : public testing::TestWithParam<int> {};

TEST_P(AovSamples, IdsHoldExactlyTheTwoMeshesAndTheBackground) {
    const app::Scene scene = two_meshes(GetParam());
    const AovBuffers b = render(scene).buffers;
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

// The visibility pass draws what the colour pass drew: where only triangles are drawn, its depth is the colour frame's
// bit for bit, so that every pixel whose depth the colour pass wrote shows a triangle.
TEST_P(AovSamples, DepthAndCoverageLineUpWithTheColourFrame) {
    for (const app::DepthMode mode : {app::DepthMode::Standard, app::DepthMode::Reversed})
        for (const bool cull : {true, false}) {
            app::Scene scene = two_meshes(GetParam(), mode);
            scene.settings.cull_back = cull;
            scene.settings.sample_shading = !cull && GetParam() > 1;
            const Rendered r = render(scene);
            const float cleared = mode == app::DepthMode::Reversed ? 0.0f : 1.0f;
            std::size_t written = 0;
            for (std::size_t i = 0; i < r.colour.depth.size(); ++i) {
                ASSERT_EQ(std::bit_cast<std::uint32_t>(r.colour.depth.data()[i]), std::bit_cast<std::uint32_t>(r.visibility.depth.data()[i])) << i;
                ASSERT_EQ(r.buffers.covered.data()[i] != 0, r.colour.depth.data()[i] != cleared) << i;
                written += r.colour.depth.data()[i] != cleared;
            }
            EXPECT_GT(written, r.colour.depth.size() / 10);
        }
}

// Where a line, a point or a 2D primitive is in front of a triangle, the pixel shows no triangle; elsewhere the
// pass's depth is still the colour frame's.
TEST_P(AovSamples, LinesPointsAndTwoDInFrontShowNoTriangle) {
    app::Scene scene = two_meshes(GetParam());
    app::Mesh& floor = scene.model.meshes[0];
    const auto corner = static_cast<std::uint32_t>(floor.positions.size());
    floor.positions.push_back({-1.2f, 0.3f, 0.6f});
    floor.positions.push_back({1.2f, 0.3f, 0.6f});
    floor.normals.resize(floor.positions.size(), glm::vec3(0.0f, 1.0f, 0.0f));
    floor.uvs.resize(floor.positions.size());
    floor.lines.push_back({corner, corner + 1});
    floor.points.push_back(corner);
    // A 2D triangle at the near plane, over the floor below the sphere.
    app::TriangleDraw near;
    near.p = {glm::ivec2(60, 112), glm::ivec2(100, 112), glm::ivec2(80, 90)};
    near.c = {raster::Color(1.0f), raster::Color(1.0f), raster::Color(1.0f)};
    near.z = std::array<float, 3>{-1.0f, -1.0f, -1.0f};
    scene.draws = {near};
    const Rendered r = render(scene);
    std::size_t hidden = 0, shown = 0;
    for (std::size_t i = 0; i < r.colour.depth.size(); ++i) {
        const bool same = std::bit_cast<std::uint32_t>(r.colour.depth.data()[i]) == std::bit_cast<std::uint32_t>(r.visibility.depth.data()[i]);
        const bool triangle_in_pass = r.visibility.depth.data()[i] != 1.0f;
        ASSERT_EQ(r.buffers.covered.data()[i] != 0, triangle_in_pass && same) << i;
        hidden += triangle_in_pass && !same;
        shown += r.buffers.covered.data()[i];
    }
    EXPECT_GT(hidden, 200u);  // the 2D triangle over the floor (about 220 pixels), and the line (about 75)
    EXPECT_GT(shown, r.colour.depth.size() / 10);
}

// Every value is of sample 0's point, so the position's distance along the view axis is the depth, at 1 and at 4
// samples, in perspective and orthographic, standard and reversed depth.
TEST_P(AovSamples, DepthIsThePositionsDistanceAlongTheViewAxis) {
    for (const bool perspective : {true, false})
        for (const app::DepthMode mode : {app::DepthMode::Standard, app::DepthMode::Reversed}) {
            const app::Scene scene = two_meshes(GetParam(), mode, perspective);
            const AovBuffers b = render(scene).buffers;
            const glm::mat4 view = app::view_from_world(scene.camera);
            int checked = 0, loose = 0;
            for (int y = 0; y < scene.height; ++y)
                for (int x = 0; x < scene.width; ++x) {
                    if (!b.covered(x, y)) continue;
                    const float along = -(view * glm::vec4(b.position(x, y), 1.0f)).z;
                    // The depth buffer holds the plane of the rasterizer's vertices, snapped to 1/256 pixel: on a
                    // triangle seen almost edge-on that moves depth by up to 4.5e-4 of it (one pixel of the sphere's
                    // rim, orthographic, 4 samples); elsewhere 1.4e-4 at most, a 24-bit depth step far from the eye.
                    ASSERT_NEAR(b.depth(x, y), along, 1e-3f * along) << x << "," << y << (perspective ? " perspective" : " orthographic");
                    loose += std::abs(b.depth(x, y) - along) > 2e-4f * along;
                    ++checked;
                }
            EXPECT_LE(loose, checked / 1000) << (perspective ? "perspective" : "orthographic");
            EXPECT_GT(checked, 1000);
        }
}

// A frame after another in the same thread: the samples kept from frame to frame hold nothing of the one before, even
// in tiles that the second frame's triangles do not reach.
TEST_P(AovSamples, AFrameAfterABiggerOneHoldsOnlyItsOwnIds) {
    app::Scene big = two_meshes(GetParam());
    big.camera.distance = 1.5f;  // the floor fills the frame
    const AovBuffers first = render(big).buffers;
    app::Scene small = two_meshes(GetParam());
    small.model.meshes.resize(1);
    small.model.meshes[0] = app::make_uv_sphere(6, 12, 0.1f);
    const AovBuffers second = render(small).buffers;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < second.covered.size(); ++i) {
        shown += second.covered.data()[i];
        ASSERT_TRUE(second.mesh_id.data()[i] == 0 || second.mesh_id.data()[i] == app::kNoId) << i;
        ASSERT_TRUE(second.triangle_id.data()[i] == app::kNoId || second.triangle_id.data()[i] < small.model.meshes[0].triangles.size()) << i;
    }
    EXPECT_GT(shown, 10u);   // a sphere of radius 0.1 four units away: about 20 pixels
    EXPECT_LT(shown, 100u);
    std::size_t first_shown = 0;
    for (std::size_t i = 0; i < first.covered.size(); ++i) first_shown += first.covered.data()[i];
    EXPECT_GT(first_shown, first.covered.size() / 2);
}

INSTANTIATE_TEST_SUITE_P(OneAndFour, AovSamples, testing::Values(1, 4),
                         [](const testing::TestParamInfo<int>& sample_count) { return std::to_string(sample_count.param) + "_samples"; });

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("rendu_test_aov_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

// --trace-pixel finds the front-most triangle at a pixel centre by its own arithmetic (trace_3d.cpp): at 100 random
// pixels inside triangles, the EXR files name its mesh and triangle, and its window depth gives the EXR's distance.
// 70,000 triangles that draw nothing come first, so that the numbers fill all three bytes.
TEST(Aov, ExrIdsAndDepthAgreeWithTracePixel) {
    app::Scene scene = two_meshes();
    app::Mesh unseen = app::make_plane();
    unseen.triangles.assign(70000, glm::uvec3(0, 0, 0));
    scene.model.meshes.insert(scene.model.meshes.begin(), unseen);
    const AovBuffers b = render(scene).buffers;
    const fs::path frame = scratch("traced.png");
    app::write_aov_files(frame, b, false);
    const app::ExrImage depth = app::read_exr(app::aov_path(frame, Aov::Depth, ".exr"));
    const app::ExrImage mesh_ids = app::read_exr(app::aov_path(frame, Aov::MeshId, ".exr"));
    const app::ExrImage triangle_ids = app::read_exr(app::aov_path(frame, Aov::TriangleId, ".exr"));
    fs::remove_all(frame.parent_path());
    const auto at = [&](const auto& channel, int x, int y) { return channel[static_cast<std::size_t>(x + scene.width * y)]; };
    const glm::mat4 projection = app::clip_from_view(scene.camera, scene.width, scene.height);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> px(1, scene.width - 2), py(1, scene.height - 2);
    std::set<std::uint32_t> meshes;
    int checked = 0;
    while (checked < 100) {
        const int x = px(rng), y = py(rng);
        if (!inside_one_triangle(b, x, y)) continue;
        const std::optional<app::FragmentStage> f =
            app::trace_fragment(scene, scene.camera, scene.settings, {scene.width, scene.height}, {x, y});
        ASSERT_TRUE(f) << x << "," << y;
        EXPECT_EQ(f->mesh, at(mesh_ids.uints.at("Y"), x, y)) << x << "," << y;
        EXPECT_EQ(f->triangle, at(triangle_ids.uints.at("Y"), x, y)) << x << "," << y;
        meshes.insert(at(mesh_ids.uints.at("Y"), x, y));
        // View z from window depth through the projection: z_ndc = (P22 z + P32) / (-z).
        const double z_ndc = 2.0 * static_cast<double>(f->depth) - 1.0;
        const double distance = static_cast<double>(projection[3][2]) / (z_ndc + static_cast<double>(projection[2][2]));
        EXPECT_NEAR(at(depth.floats.at("Y"), x, y), distance, 1e-4 * distance) << x << "," << y;
        ++checked;
    }
    EXPECT_TRUE(meshes.count(1)) << "no pixel of the floor, whose numbers are past 65,535, was checked";
    EXPECT_FALSE(meshes.count(0));
}

// The normal buffer holds what the normals view shows (0.5 + 0.5 n, one byte a channel), on a mesh scaled unevenly,
// whose normals the inverse transpose bends.
TEST(Aov, NormalsAreTheNormalsViewsOnAScaledMesh) {
    app::Scene scene = two_meshes();
    scene.model.meshes[1].world_from_model = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 0.4f, 1.0f));
    scene.settings.view = app::ViewMode::Normals;
    const Rendered r = render(scene);
    int checked = 0;
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            if (!inside_one_triangle(r.buffers, x, y)) continue;
            const glm::vec3 n = r.buffers.normal(x, y);
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << x << "," << y;
            const raster::Rgba8 shown = r.colour.color(x, y);
            const int bytes[3] = {shown.r, shown.g, shown.b};
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(raster::to_byte(0.5f + 0.5f * n[c]), bytes[c], 1) << x << "," << y << " channel " << c;
            ++checked;
        }
    EXPECT_GT(checked, 1000);
}

// A two-sided quad seen from behind shows its other side: the normal faces the eye. One-sided with culling off, the
// back face keeps the normal it was given, as OpenGL lights it. A mesh without normals gets its face's.
TEST(Aov, BackFacesTwoSidedOrNotAndFaceNormals) {
    for (const bool two_sided : {true, false})
        for (const bool with_normals : {true, false}) {
            app::Scene scene = two_meshes();
            app::Mesh quad = app::make_plane(1.0f);  // faces +y; the camera below looks at its back
            if (!with_normals) quad.normals.clear();
            scene.model.meshes = {quad};
            scene.camera.elevation_deg = -40.0f;
            scene.settings.cull_back = false;
            if (two_sided) {
                scene.model.materials.resize(1);
                scene.model.materials[0].double_sided = true;
                scene.model.meshes[0].material = 0;
            }
            const AovBuffers b = render(scene).buffers;
            const glm::vec3 up_in_view(app::view_from_world(scene.camera) * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
            int checked = 0;
            for (std::size_t i = 0; i < b.covered.size(); ++i) {
                if (!b.covered.data()[i]) continue;
                ASSERT_NEAR(glm::dot(b.normal.data()[i], two_sided ? -up_in_view : up_in_view), 1.0f, 1e-5f)
                    << i << (two_sided ? " two-sided" : " one-sided") << (with_normals ? "" : ", no normals");
                ++checked;
            }
            EXPECT_GT(checked, 300);
        }
}

TEST(Aov, OnlyTheAskedBuffersAreFilled) {
    AovSet set;
    set.add(Aov::MeshId);
    const AovBuffers b = render(two_meshes(), set).buffers;
    EXPECT_EQ(b.mesh_id.width(), 160);
    EXPECT_EQ(b.depth.size(), 0u);
    EXPECT_EQ(b.normal.size(), 0u);
    EXPECT_EQ(b.triangle_id.size(), 0u);
}

TEST(Aov, TheTriangleLimitIsTwoToTheTwentyFourMinusOne) {
    app::Scene scene = two_meshes();
    scene.model.meshes[0].triangles.resize((std::size_t{1} << 24) - 1 - scene.model.meshes[1].triangles.size());
    EXPECT_NO_THROW(app::check_aov_scene(scene, scene.settings));
    scene.model.meshes[0].triangles.emplace_back(0, 0, 0);
    try {
        app::check_aov_scene(scene, scene.settings);
        FAIL() << "no error";
    } catch (const app::InputError& e) {
        EXPECT_EQ(std::string(e.what()), "two_meshes: more than 16777215 triangles, more than --aov can number");
    }
}

TEST(Aov, ViewsThatFillNoTriangleOrTestNoDepthAreUsageErrors) {
    app::Scene scene = two_meshes();
    for (const app::ViewMode view : {app::ViewMode::Wireframe, app::ViewMode::Overdraw}) {
        scene.settings.view = view;
        EXPECT_THROW(app::check_aov_scene(scene, scene.settings), app::UsageError);
    }
    for (const app::ViewMode view : {app::ViewMode::Shaded, app::ViewMode::ShadedWireframe, app::ViewMode::Depth, app::ViewMode::Normals}) {
        scene.settings.view = view;
        EXPECT_NO_THROW(app::check_aov_scene(scene, scene.settings));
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

template <class T>
bool same_bits(const std::vector<T>& got, const raster::Image<T>& want) {
    return got.size() == want.size() && std::memcmp(got.data(), want.data(), want.size() * sizeof(T)) == 0;
}

// Channel c of a vector image as a plane, for comparing with what read_exr gives.
template <class V>
std::vector<float> plane_of(const raster::Image<V>& image, int c) {
    std::vector<float> plane(image.size());
    for (std::size_t i = 0; i < image.size(); ++i) plane[i] = image.data()[i][c];
    return plane;
}

TEST(AovFiles, ExrFilesReadBackBitForBit) {
    const app::Scene scene = two_meshes(4);
    const AovBuffers b = render(scene).buffers;
    const fs::path frame = scratch("orbit_0003.png");
    const std::vector<fs::path> written = app::write_aov_files(frame, b, true);
    ASSERT_EQ(written.size(), 12u);
    EXPECT_EQ(written.front(), frame.parent_path() / "orbit_0003.depth.exr");
    EXPECT_EQ(written.back(), frame.parent_path() / "orbit_0003.triangle_id.png");

    const app::ExrImage depth = app::read_exr(app::aov_path(frame, Aov::Depth, ".exr"));
    ASSERT_EQ(depth.width, scene.width);
    ASSERT_EQ(depth.height, scene.height);
    ASSERT_EQ(depth.floats.size(), 1u);
    EXPECT_TRUE(same_bits(depth.floats.at("Y"), b.depth));
    for (const Aov vector : {Aov::Normal, Aov::Position}) {
        const app::ExrImage file = app::read_exr(app::aov_path(frame, vector, ".exr"));
        ASSERT_EQ(file.floats.size(), 3u);
        const raster::Image<glm::vec3>& want = vector == Aov::Normal ? b.normal : b.position;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(file.floats.at(std::string(1, "RGB"[c])), plane_of(want, c)) << app::aov_name(vector) << " " << c;
    }
    const app::ExrImage uv = app::read_exr(app::aov_path(frame, Aov::Uv, ".exr"));
    ASSERT_EQ(uv.floats.size(), 2u);
    for (int c = 0; c < 2; ++c) EXPECT_EQ(uv.floats.at(std::string(1, "RG"[c])), plane_of(b.uv, c)) << "uv " << c;
    for (const Aov id : {Aov::MeshId, Aov::TriangleId}) {
        const app::ExrImage ids = app::read_exr(app::aov_path(frame, id, ".exr"));
        ASSERT_EQ(ids.uints.count("Y"), 1u);
        EXPECT_TRUE(ids.floats.empty());
        EXPECT_TRUE(same_bits(ids.uints.at("Y"), id == Aov::MeshId ? b.mesh_id : b.triangle_id));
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

// A buffer that cannot be written (its name is taken by a folder) leaves none of the frame's buffers behind.
TEST(AovFiles, AFailedSetLeavesNoFileBehind) {
    const AovBuffers b = render(two_meshes()).buffers;
    const fs::path frame = scratch("held.png");
    fs::create_directories(app::aov_path(frame, Aov::Uv, ".exr"));
    EXPECT_THROW(app::write_aov_files(frame, b, true), app::InputError);
    EXPECT_FALSE(fs::exists(app::aov_path(frame, Aov::Depth, ".exr")));
    EXPECT_FALSE(fs::exists(app::aov_path(frame, Aov::Normal, ".png")));
    EXPECT_FALSE(fs::exists(app::aov_path(frame, Aov::MeshId, ".exr")));
    fs::remove_all(frame.parent_path());
}

TEST(AovFiles, AMissingOrMalformedExrIsAnInputErrorNamingIt) {
    const fs::path bad = scratch("bad.exr");
    std::ofstream(bad) << "not an EXR";
    try {
        app::read_exr(bad);
        FAIL() << "no error";
    } catch (const app::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ": not a readable OpenEXR file", 0), 0u) << e.what();
    }
    EXPECT_THROW(app::read_exr(scratch("none.exr")), app::InputError);
    fs::remove_all(bad.parent_path());
}

}  // namespace
