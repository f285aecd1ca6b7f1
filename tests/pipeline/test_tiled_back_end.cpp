// The tiled back end (blocks, coarse depth, 8-lane batches, deferred shading where tiles are deep) against the plain
// pipeline it replaced: one triangle after another over the whole screen, pixel by pixel, scalar fragment stage.
// Both must give the same bytes of colour and the same bits of depth.
#include "pipeline_fixtures.h"
#include "raster/draw_batch.h"
#include "raster/halfspace.h"
#include "raster/tile_clear.h"
#include "shaders_cpu/phong.h"

#include <gtest/gtest.h>

#include <bit>
#include <random>

namespace {

using Phong = shaders::PhongShader<shaders::Albedo::VertexColor>;

struct Scene {
    std::vector<glm::vec3> positions, normals, colors;
    std::vector<glm::uvec3> triangles;
};

// The previous pipeline, for triangles wholly inside the view volume: divide, viewport, cull, setup, pixel walk,
// less-than depth test, fragment stage, colour write, in submission order.
void draw_reference(const Phong& shader, const Scene& scene, raster::Framebuffer& fb) {
    constexpr int N = raster::kFloatCount<Phong::Varyings>;
    const int width = fb.width(), height = fb.height();
    for (const glm::uvec3& t : scene.triangles) {
        std::array<raster::WindowVertex, 3> w;
        std::array<std::array<float, N>, 3> vary;
        const std::uint32_t index[3] = {t.x, t.y, t.z};
        for (int i = 0; i < 3; ++i) {
            const auto out = shader.vertex(index[i]);
            const glm::vec4& p = out.pos_clip;
            const double inv_w = 1.0 / static_cast<double>(p.w);
            const double px = p.x, py = p.y, pz = p.z;
            w[i] = {(px * inv_w + 1.0) * 0.5 * width, (1.0 - py * inv_w) * 0.5 * height, static_cast<float>(pz * inv_w * 0.5 + 0.5),
                    static_cast<float>(inv_w)};
            const auto f = raster::to_floats(out.varyings);
            for (int k = 0; k < N; ++k) vary[i][k] = static_cast<float>(static_cast<double>(f[k]) * inv_w);
        }
        std::array<std::int64_t, 3> X, Y;
        for (int i = 0; i < 3; ++i) { X[i] = raster::snap(w[i].x); Y[i] = raster::snap(w[i].y); }
        const std::int64_t area = raster::doubled_area(X, Y);
        if (area >= 0) continue;  // back face (or none): culled
        std::swap(w[1], w[2]);
        std::swap(vary[1], vary[2]);
        raster::TriangleSetup<N> s;
        if (!raster::setup_triangle<N>(w, vary, {0, 0, width, height}, s)) continue;
        raster::rasterize_halfspace(s, {0, 0, width, height}, [&](int x, int y, float ox, float oy) {
            const float z = s.z.at(ox, oy);
            float& stored = fb.depth.row(y)[static_cast<std::size_t>(x)];
            if (!(z < stored)) return;
            const float pw = 1.0f / s.inv_w.at(ox, oy);
            raster::FloatArray<Phong::Varyings> f;
            for (int k = 0; k < N; ++k) f[k] = s.v[k].at(ox, oy) * pw;
            const glm::vec3 c = shader.fragment(raster::from_floats<Phong::Varyings>(f), {x, y, z, true});
            fb.color.row(y)[static_cast<std::size_t>(x)] = raster::to_rgba8(c);
            stored = z;
        });
    }
}

// A quad facing the camera at view depth d, covering [-h, h]^2 (the camera looks down -Z from the origin).
void add_quad(Scene& s, float d, float h, glm::vec3 color, float tilt) {
    const auto base = static_cast<unsigned>(s.positions.size());
    for (const glm::vec2 c : {glm::vec2(-h, -h), glm::vec2(h, -h), glm::vec2(h, h), glm::vec2(-h, h)}) {
        s.positions.push_back({c.x, c.y, -d + tilt * c.x});
        s.normals.push_back(glm::normalize(glm::vec3(tilt, 0.0f, 1.0f)));
        s.colors.push_back(color);
    }
    s.triangles.push_back({base, base + 1, base + 2});
    s.triangles.push_back({base, base + 2, base + 3});
}

Phong shader_for(const Scene& s, float aspect) {
    Phong shader;
    shader.mesh = raster::MeshView{s.positions, s.normals, s.colors, {}, s.triangles};
    shader.transforms = shaders::Transforms::make(glm::mat4(1.0f), glm::perspective(glm::radians(90.0f), aspect, 0.5f, 50.0f));
    shader.lighting.light.position_view = {0.5f, 1.0f, 0.0f};
    shader.lighting.material.shininess = 20.0f;
    return shader;
}

// The pixels whose colour bytes or depth bits differ.
unsigned long long differences(const raster::Framebuffer& a, const raster::Framebuffer& b) {
    unsigned long long differ = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const auto i = static_cast<std::size_t>(x);
            differ += !(a.color.row(y)[i] == b.color.row(y)[i]) ||
                      std::bit_cast<std::uint32_t>(a.depth.row(y)[i]) != std::bit_cast<std::uint32_t>(b.depth.row(y)[i]);
        }
    return differ;
}

// Cleared a tile at a time as the draws reach it (raster::TileClear), the coarse depth starting from the clear's, over
// a frame that held something else, the scene's halves draw `want` with as many fragments shaded: in one submission,
// whose second draw finds the tiles as the first left them under a bound that is the clear's; and in two, the second
// reaching tiles the first drew (their bound read from them) and tiles it did not.
void expect_cleared_by_tiles_as(const raster::Framebuffer& want, unsigned long long want_fragments, raster::Color background, const Phong& shader,
                                const Scene& scene, const raster::DrawState& state) {
    const raster::ClearedFrame cleared{raster::to_rgba8(background), raster::far_depth(state.depth_mode)};
    const auto vertex_count = static_cast<std::uint32_t>(scene.positions.size());
    const std::span<const glm::uvec3> triangles(scene.triangles);
    const std::size_t half = triangles.size() / 2;
    for (const bool one_submission : {true, false}) {
        raster::Framebuffer by_tiles(want.width(), want.height());
        by_tiles.clear(raster::Color(0.9f, 0.2f, 0.6f));
        by_tiles.depth.fill(0.25f);
        raster::TileClear tile_clear;
        tile_clear.begin(by_tiles, cleared);
        unsigned long long fragments = 0;
        if (one_submission) {
            raster::DrawBatch batch(tile_clear.target(), state.threads);
            batch.add(shader, vertex_count, triangles.first(half), state);
            batch.add(shader, vertex_count, triangles.subspan(half), state);
            fragments = batch.submit().fragments_shaded;
        } else {
            fragments += raster::draw(shader, vertex_count, triangles.first(half), state, tile_clear.target()).fragments_shaded;
            fragments += raster::draw(shader, vertex_count, triangles.subspan(half), state, tile_clear.target()).fragments_shaded;
        }
        tile_clear.finish(state.threads);
        EXPECT_EQ(differences(want, by_tiles), 0u) << state.threads << " threads, one submission " << one_submission;
        EXPECT_EQ(fragments, want_fragments) << state.threads << " threads, one submission " << one_submission;
    }
}

void expect_same_as_reference(const Scene& scene, int width, int height, unsigned long long min_covered) {
    const Phong shader = shader_for(scene, static_cast<float>(width) / static_cast<float>(height));
    const raster::Color background(0.1f);
    raster::Framebuffer want(width, height);
    want.clear(background);
    draw_reference(shader, scene, want);
    unsigned long long covered = 0;
    for (const float z : std::span(want.depth.data(), want.depth.size())) covered += z != 1.0f;
    EXPECT_GE(covered, min_covered);
    const auto vertex_count = static_cast<std::uint32_t>(scene.positions.size());
    for (const int threads : {1, 2, 3}) {
        raster::DrawState state;
        state.threads = threads;
        raster::Framebuffer got(width, height);
        got.clear(background);
        const unsigned long long fragments = raster::draw(shader, vertex_count, scene.triangles, state, got).fragments_shaded;
        EXPECT_EQ(differences(want, got), 0u) << threads << " threads";
        expect_cleared_by_tiles_as(got, fragments, background, shader, scene, state);
    }
}

TEST(TiledBackEnd, DeepStackOfQuadsAsThePlainPipeline) {
    // Eight screen-filling quads, near and far in turn: every tile is deep, so it is shaded deferred.
    Scene scene;
    const float depths[] = {9.0f, 2.0f, 8.0f, 3.0f, 7.0f, 1.5f, 6.0f, 4.0f};
    for (int k = 0; k < 8; ++k) add_quad(scene, depths[k], 2.0f * depths[k], {0.1f * k, 1.0f - 0.1f * k, 0.5f}, 0.03f * (k - 4));
    expect_same_as_reference(scene, 301, 203, 301u * 203u);
}

TEST(TiledBackEnd, FrontToBackStackAsThePlainPipeline) {
    // Eight screen-filling quads from near to far, each tilted: every tile is deep, but each quad lies behind the
    // ones before it, so the tiles stay immediate (overdraw_expected). Two small quads nearer than all come last.
    Scene scene;
    const float depths[] = {1.5f, 2.0f, 3.0f, 4.0f, 6.0f, 7.0f, 8.0f, 9.0f};
    for (int k = 0; k < 8; ++k) add_quad(scene, depths[k], 2.0f * depths[k], {0.1f * k, 1.0f - 0.1f * k, 0.5f}, 0.03f * (k - 4));
    add_quad(scene, 1.0f, 0.3f, {1.0f, 0.2f, 0.2f}, 0.2f);
    add_quad(scene, 0.9f, 0.1f, {0.2f, 0.2f, 1.0f}, -0.3f);
    expect_same_as_reference(scene, 301, 203, 301u * 203u);
}

// Triangles of every size at random depths: some tiles deep, others not, small and large triangles mixed.
Scene random_triangles(unsigned seed, int count) {
    Scene scene;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), depth(1.0f, 20.0f), size(0.01f, 1.2f);
    for (int k = 0; k < count; ++k) {
        const float d = depth(rng), r = size(rng) * d;
        const glm::vec3 centre(u(rng) * d * 0.8f, u(rng) * d * 0.6f, -d);
        const auto base = static_cast<unsigned>(scene.positions.size());
        for (int i = 0; i < 3; ++i) {
            const float a = 2.1f * static_cast<float>(i) + 0.3f * u(rng);
            scene.positions.push_back(centre + glm::vec3(r * std::cos(a), r * std::sin(a), 0.3f * r * u(rng)));
            scene.normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), 2.0f)));
            scene.colors.push_back({0.5f + 0.5f * u(rng), 0.5f, 0.5f - 0.5f * u(rng)});
        }
        scene.triangles.push_back({base, base + 1, base + 2});
    }
    return scene;
}

TEST(TiledBackEnd, RandomOverlapsAsThePlainPipeline) { expect_same_as_reference(random_triangles(11, 400), 333, 257, 20000); }

TEST(TiledBackEnd, SmallTrianglesSharingBatchesAsThePlainPipeline) {
    // A batch of 8 holds the pixels of several small triangles (FragmentQueue): here they are stacked on the same few
    // pixels, each nearer than the last or each farther, so a pixel may wait in one batch twice, and its later
    // fragment must land last. Quads drawn in between give full rows of 8, shaded at once after the waiting pixels.
    Scene scene;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int k = 0; k < 600; ++k) {
        const bool nearer_each_time = k < 300;
        const float d = nearer_each_time ? 10.0f - 0.02f * static_cast<float>(k) : 4.0f + 0.02f * static_cast<float>(k - 300);
        const glm::vec3 centre(0.08f * d * u(rng), 0.08f * d * u(rng), -d);  // within 5 pixels of the middle
        const float r = 0.04f * d * (1.0f + u(rng) * 0.5f);                    // 2 to 7 pixels across
        const auto base = static_cast<unsigned>(scene.positions.size());
        for (int i = 0; i < 3; ++i) {
            const float a = 2.1f * static_cast<float>(i) + 0.3f * u(rng);
            scene.positions.push_back(centre + glm::vec3(r * std::cos(a), r * std::sin(a), 0.0f));
            scene.normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), 2.0f)));
            scene.colors.push_back({0.5f + 0.5f * u(rng), 0.5f, 0.5f - 0.5f * u(rng)});
        }
        scene.triangles.push_back({base, base + 1, base + 2});
        if (k % 100 == 50) add_quad(scene, d - 0.01f, 0.15f * d, {0.2f, 0.9f, 0.4f}, 0.0f);  // 18 pixels across
    }
    expect_same_as_reference(scene, 160, 120, 300);
}

// Reversed depth (stored as minus the depth, cleared to 0): the frame cleared tile by tile draws what the whole
// frame's clear does, with the same fragments shaded.
TEST(TileClear, ReversedDepthAsTheWholeFrameClear) {
    const Scene scene = random_triangles(3, 300);
    constexpr int width = 200, height = 150;
    const Phong shader = shader_for(scene, static_cast<float>(width) / static_cast<float>(height));
    for (const int threads : {1, 2}) {
        raster::DrawState state;
        state.threads = threads;
        state.depth_mode = raster::DepthMode::Reversed;
        raster::Framebuffer want(width, height);
        want.clear(raster::Color(0.1f), threads, state.depth_mode);
        const unsigned long long fragments = raster::draw(shader, static_cast<std::uint32_t>(scene.positions.size()), scene.triangles, state, want).fragments_shaded;
        EXPECT_GT(fragments, 5000u);
        expect_cleared_by_tiles_as(want, fragments, raster::Color(0.1f), shader, scene, state);
    }
}

// Each tile is cleared when a submission first reaches it, once; its depth is the clear's from then to that
// submission's end, known without reading it; the tiles none reached are cleared by finish.
TEST(TileClear, ClearsEachTileWhenFirstReachedAndTheRestAtTheEnd) {
    raster::Framebuffer fb(150, 90);  // 3 x 2 tiles, cut
    fb.clear(raster::Color(1.0f, 0.0f, 0.0f));
    fb.depth.fill(0.5f);
    const raster::Rgba8 red{255, 0, 0, 255}, blue{0, 0, 255, 255}, green{0, 255, 0, 255};
    raster::TileClear tiles;
    EXPECT_THROW(tiles.finish(1), raster::ContractError);
    tiles.begin(fb, raster::ClearedFrame{blue, 0.75f});
    EXPECT_EQ(fb.color(10, 10), red);  // nothing is cleared before a draw reaches it
    EXPECT_EQ(tiles.depth_bound(0), std::nullopt);
    tiles.begin_tile(0);
    EXPECT_EQ(fb.color(10, 10), blue);
    EXPECT_EQ(fb.depth(63, 63), 0.75f);
    EXPECT_EQ(fb.color(64, 10), red);  // tile 1 is not reached yet
    EXPECT_EQ(tiles.depth_bound(0), std::optional(0.75f));
    fb.color(10, 10) = green;
    fb.depth(10, 10) = 0.25f;
    tiles.end_tile(0);
    EXPECT_EQ(tiles.depth_bound(0), std::nullopt);  // drawn: a later submission's bound is read from the tile
    tiles.begin_tile(0);
    EXPECT_EQ(fb.color(10, 10), green);  // cleared once only
    EXPECT_EQ(tiles.depth_bound(0), std::nullopt);
    tiles.end_tile(0);
    tiles.begin_tile(4);
    tiles.end_tile(4);
    fb.color(70, 70) = green;  // tile 4's, drawn
    tiles.finish(2);
    EXPECT_EQ(fb.color(10, 10), green);
    EXPECT_EQ(fb.depth(10, 10), 0.25f);
    EXPECT_EQ(fb.color(70, 70), green);
    for (const auto& [x, y] : {std::pair{64, 10}, {149, 0}, {10, 89}, {149, 89}}) {
        EXPECT_EQ(fb.color(x, y), blue) << x << ", " << y;
        EXPECT_EQ(fb.depth(x, y), 0.75f) << x << ", " << y;
    }
    EXPECT_EQ(tiles.depth_bound(0), std::nullopt);
}

}  // namespace
