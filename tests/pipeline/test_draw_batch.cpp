// A batch of draws (raster/draw_batch.h) against the same draws one by one: one binning pass for the frame must give
// the same bytes of colour, the same bits of depth and the same counts, whatever the threads, the shaders, the
// per-draw state and the draws that draw nothing.
#include "pipeline_fixtures.h"
#include "raster/draw_batch.h"
#include "shaders_cpu/debug_views.h"
#include "shaders_cpu/phong.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <functional>

namespace {

using Phong = shaders::PhongShader<shaders::Albedo::Uniform>;

struct Frame {
    raster::Framebuffer fb;
    raster::DrawStats stats;
};

// The spheres of the frame, overlapping on screen and in depth, each with its own state and shader.
struct FrameScene {
    fixtures::TestMesh sphere = fixtures::uv_sphere(24, 48);
    std::vector<glm::uvec3> bad_indices{{0, 1, 99999}, {0, 2, 1}};
    std::vector<glm::uvec3> none;
    glm::mat4 projection = glm::perspective(glm::radians(60.0f), 4.0f / 3.0f, 0.5f, 40.0f);

    template <class S>
    S shader_at(glm::vec3 offset, float scale) const {
        S s;
        s.mesh = sphere.view();
        s.transforms = shaders::Transforms::make(glm::scale(glm::translate(glm::mat4(1.0f), offset), glm::vec3(scale)), projection);
        if constexpr (requires { s.lighting; }) {
            s.lighting.light.position_view = {2.0f, 3.0f, 1.0f};
            s.lighting.material.shininess = 30.0f;
        }
        return s;
    }

    // Calls draw(shader, vertex_count, triangles, state) for each draw of the frame, in order.
    template <class Draw>
    void for_each_draw(int threads, Draw&& draw) const {
        const auto n = static_cast<std::uint32_t>(sphere.positions.size());
        raster::DrawState state;
        state.threads = threads;
        draw(shader_at<Phong>({0.0f, 0.0f, -6.0f}, 1.5f), n, sphere.triangles, state);
        draw(shader_at<Phong>({0.0f, 0.0f, -6.0f}, 1.5f), n, none, state);  // nothing to draw
        raster::DrawState lines = state;
        lines.polygon_mode = raster::PolygonMode::FillAndLine;
        draw(shader_at<shaders::NormalsShader>({1.2f, 0.4f, -5.0f}, 1.0f), n, sphere.triangles, lines);
        raster::DrawState classic = state;
        classic.rasterizer = raster::Rasterizer::Scanline;
        classic.cull = raster::Cull::None;
        draw(shader_at<Phong>({-1.3f, -0.5f, -5.5f}, 1.1f), n, sphere.triangles, classic);
        raster::DrawState no_depth = state;
        no_depth.depth_test = false;
        no_depth.perspective_correct = false;
        draw(shader_at<Phong>({0.6f, -1.0f, -4.0f}, 0.6f), n, sphere.triangles, no_depth);
        draw(shader_at<shaders::NormalsShader>({0.0f, 0.0f, -3.0f}, 0.5f), n, bad_indices, state);
        raster::DrawState wire = state;
        wire.polygon_mode = raster::PolygonMode::Line;
        draw(shader_at<Phong>({-0.4f, 1.1f, -4.5f}, 0.8f), n, sphere.triangles, wire);
    }
};

Frame one_by_one(const FrameScene& scene, int width, int height, int threads) {
    Frame f{raster::Framebuffer(width, height), {}};
    f.fb.clear(raster::Color(0.1f));
    scene.for_each_draw(threads, [&](const auto& shader, std::uint32_t n, std::span<const glm::uvec3> t, const raster::DrawState& s) {
        f.stats += raster::draw(shader, n, t, s, f.fb);
    });
    return f;
}

Frame batched(const FrameScene& scene, int width, int height, int threads) {
    Frame f{raster::Framebuffer(width, height), {}};
    f.fb.clear(raster::Color(0.1f));
    raster::DrawBatch batch(f.fb, threads);
    scene.for_each_draw(threads, [&](const auto& shader, std::uint32_t n, std::span<const glm::uvec3> t, const raster::DrawState& s) {
        batch.add(shader, n, t, s);
    });
    EXPECT_FALSE(batch.empty());
    f.stats = batch.submit();
    EXPECT_TRUE(batch.empty());
    return f;
}

void expect_same(const Frame& want, const Frame& got) {
    const int width = want.fb.width(), height = want.fb.height();
    unsigned long long differ = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const auto i = static_cast<std::size_t>(x);
            differ += !(want.fb.color.row(y)[i] == got.fb.color.row(y)[i]) ||
                      std::bit_cast<std::uint32_t>(want.fb.depth.row(y)[i]) != std::bit_cast<std::uint32_t>(got.fb.depth.row(y)[i]);
        }
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(want.stats.triangles_in, got.stats.triangles_in);
    EXPECT_EQ(want.stats.triangles_clipped, got.stats.triangles_clipped);
    EXPECT_EQ(want.stats.triangles_culled, got.stats.triangles_culled);
    EXPECT_EQ(want.stats.triangles_drawn, got.stats.triangles_drawn);
    EXPECT_EQ(want.stats.fragments_shaded, got.stats.fragments_shaded);
}

TEST(DrawBatch, SameAsDrawingOneByOne) {
    const FrameScene scene;
    const Frame want = one_by_one(scene, 331, 251, 1);
    // The frame is not trivial: most of it is covered, by several draws.
    unsigned long long covered = 0;
    for (int y = 0; y < 251; ++y)
        for (int x = 0; x < 331; ++x) covered += !(want.fb.color.row(y)[static_cast<std::size_t>(x)] == want.fb.color.row(0)[0]);
    EXPECT_GT(covered, 331u * 251u / 4u);
    EXPECT_GT(want.stats.fragments_shaded, 331u * 251u / 4u);
    for (const int threads : {1, 2, 3, 5}) {
        SCOPED_TRACE(threads);
        expect_same(want, batched(scene, 331, 251, threads));
    }
}

TEST(DrawBatch, ReusedFrameAfterFrameAndAtOtherSizes) {
    // The scratch of a batch's draws is handed back and reused: frames of other sizes in between change nothing.
    const FrameScene scene;
    for (const auto& [w, h] : {std::pair{331, 251}, std::pair{64, 64}, std::pair{517, 90}, std::pair{331, 251}}) {
        SCOPED_TRACE(w);
        expect_same(one_by_one(scene, w, h, 2), batched(scene, w, h, 2));
    }
}

TEST(DrawBatch, EmptyBatchAndEmptyFramebuffer) {
    raster::Framebuffer fb(40, 30);
    fb.clear(raster::Color(0.5f));
    raster::DrawBatch empty(fb, 2);
    const raster::DrawStats none = empty.submit();
    EXPECT_EQ(none.triangles_in, 0u);
    EXPECT_EQ(none.fragments_shaded, 0u);

    // A zero-sized target counts its triangles in and draws none, as draw() does.
    const FrameScene scene;
    raster::Framebuffer zero;
    raster::DrawBatch batch(zero, 2);
    raster::DrawState state;
    batch.add(scene.shader_at<Phong>({0.0f, 0.0f, -6.0f}, 1.5f), static_cast<std::uint32_t>(scene.sphere.positions.size()),
              scene.sphere.triangles, state);
    const raster::DrawStats stats = batch.submit();
    EXPECT_EQ(stats.triangles_in, scene.sphere.triangles.size());
    EXPECT_EQ(stats.triangles_drawn, 0u);
    EXPECT_EQ(stats.fragments_shaded, 0u);
}

}  // namespace
