// Multisampling (raster/multisample.h) and reversed-Z (raster/pipeline_state.h): coverage at each sample exactly as
// the edge functions say, one shading per pixel (or per sample with sample shading), the box resolve, and depth
// precision where standard depth runs out of it.
#include "pipeline_fixtures.h"
#include "raster/draw_batch.h"
#include "raster/multisample.h"
#include "shaders_cpu/phong.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

namespace {

using probes::PositionShader;
using probes::SolidShader;

constexpr int kW = 64, kH = 48;

// The samples of pixel (px, py) strictly inside the triangle of snapped window vertices X, Y (clockwise on screen),
// from the edge functions in exact integers. `tie` is set when a sample lies on an edge, where the fill rule decides.
int samples_inside(const std::array<std::int64_t, 3>& X, const std::array<std::int64_t, 3>& Y, int px, int py,
                   const raster::SamplePattern& pattern, bool& tie) {
    int n = 0;
    for (int s = 0; s < pattern.count; ++s) {
        const std::int64_t sx = 256 * px + 128 + 16 * pattern.offset[static_cast<std::size_t>(s)].x;
        const std::int64_t sy = 256 * py + 128 + 16 * pattern.offset[static_cast<std::size_t>(s)].y;
        bool inside = true;
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3;
            const std::int64_t e = (X[j] - X[i]) * (sy - Y[i]) - (Y[j] - Y[i]) * (sx - X[i]);
            if (e == 0) tie = true;
            inside = inside && e > 0;
        }
        n += inside;
    }
    return n;
}

struct Multisampled {
    raster::MultisampleFramebuffer ms;
    raster::Framebuffer resolved{kW, kH};
    raster::DrawStats stats;
};

template <class S>
Multisampled draw_multisampled(const S& shader, std::span<const glm::uvec3> triangles, int samples, bool sample_shading,
                               raster::DrawState state = {}) {
    Multisampled m;
    m.resolved.clear(raster::Color(0.0f), 1, state.depth_mode);
    m.ms.resize(kW, kH, samples);
    m.ms.load(m.resolved, 1);
    m.stats = raster::draw(shader, static_cast<std::uint32_t>(shader.clip.size()), triangles, state, m.ms.target(sample_shading));
    m.ms.resolve(m.resolved, 1);
    return m;
}

TEST(Multisample, StandardPatternsAreDistinctAndInsideThePixel) {
    for (int count : {1, 2, 4, 8, 16}) {
        ASSERT_TRUE(raster::is_valid_sample_count(count));
        const raster::SamplePattern& p = raster::standard_pattern(count);
        ASSERT_EQ(p.count, count);
        for (int a = 0; a < count; ++a) {
            EXPECT_GE(p.offset[static_cast<std::size_t>(a)].x, -8);
            EXPECT_LT(p.offset[static_cast<std::size_t>(a)].x, 8);
            EXPECT_GE(p.offset[static_cast<std::size_t>(a)].y, -8);
            EXPECT_LT(p.offset[static_cast<std::size_t>(a)].y, 8);
            for (int b = 0; b < a; ++b) EXPECT_NE(p.offset[static_cast<std::size_t>(a)], p.offset[static_cast<std::size_t>(b)]);
        }
    }
    EXPECT_FALSE(raster::is_valid_sample_count(3));
    EXPECT_FALSE(raster::is_valid_sample_count(32));
}

// Every pixel's resolved grey is the share of its samples inside the triangle, for random triangles at each count.
TEST(Multisample, CoverageIsTheEdgeFunctionsAtEachSample) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> ux(-8.0f, kW + 8.0f), uy(-8.0f, kH + 8.0f);
    int checked = 0;
    for (int count : {2, 4, 8, 16}) {
        const raster::SamplePattern& pattern = raster::standard_pattern(count);
        for (int trial = 0; trial < 12; ++trial) {
            SolidShader shader;
            std::array<std::int64_t, 3> X, Y;
            for (int i = 0; i < 3; ++i) {
                const float x = ux(rng), y = uy(rng);
                shader.clip.push_back(fixtures::clip_from_window(x, y, kW, kH));
                X[static_cast<std::size_t>(i)] = raster::snap((static_cast<double>(shader.clip.back().x) + 1.0) * 0.5 * kW);
                Y[static_cast<std::size_t>(i)] = raster::snap((1.0 - static_cast<double>(shader.clip.back().y)) * 0.5 * kH);
            }
            if (raster::doubled_area(X, Y) < 0) {  // counter-clockwise on screen: the reference wants clockwise
                std::swap(X[1], X[2]);
                std::swap(Y[1], Y[2]);
            }
            const std::vector<glm::uvec3> tri{{0, 1, 2}};
            raster::DrawState state;
            state.cull = raster::Cull::None;
            const Multisampled m = draw_multisampled(shader, tri, count, false, state);
            bool tie = false;
            int pixels_covered = 0;
            for (int y = 0; y < kH; ++y)
                for (int x = 0; x < kW; ++x) {
                    const int n = samples_inside(X, Y, x, y, pattern, tie);
                    pixels_covered += n > 0;
                    const int expected = (255 * n + count / 2) / count;
                    ASSERT_EQ(m.resolved.color(x, y).r, expected) << count << " samples, trial " << trial << ", pixel " << x << "," << y;
                }
            if (tie) continue;  // the count above held anyway; a tie makes the shading count depend on the fill rule
            EXPECT_EQ(m.stats.fragments_shaded, static_cast<unsigned long long>(pixels_covered)) << "one shading per pixel covered";
            ++checked;
        }
    }
    EXPECT_GT(checked, 30);
}

// Multisampling shades at the pixel centre, once; sample shading shades at each sample.
TEST(Multisample, ShadesOncePerPixelAtItsCentreOrAtEverySample) {
    PositionShader shader;
    shader.clip = {fixtures::clip_from_window(3.3f, 2.1f, kW, kH), fixtures::clip_from_window(60.7f, 9.9f, kW, kH),
                   fixtures::clip_from_window(20.2f, 45.6f, kW, kH)};
    const std::vector<glm::uvec3> tri{{0, 2, 1}};
    raster::DrawState state;
    state.cull = raster::Cull::None;
    const Multisampled once = draw_multisampled(shader, tri, 4, false, state);
    const Multisampled each = draw_multisampled(shader, tri, 4, true, state);
    EXPECT_GT(each.stats.fragments_shaded, 3 * once.stats.fragments_shaded);
    EXPECT_LE(each.stats.fragments_shaded, 4 * once.stats.fragments_shaded);
    // A pixel whose four samples are covered: per pixel, every sample holds the centre's colour; per sample, each holds
    // its own position's, which differ from one another.
    int interior = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            bool full = true;
            for (int s = 0; s < 4; ++s) full = full && once.ms.plane(s).depth(x, y) < 1.0f;
            if (!full) continue;
            ++interior;
            const raster::Rgba8 centre = raster::to_rgba8(glm::vec3((x + 0.5f) / kW, (y + 0.5f) / kH, 0.0f));
            for (int s = 0; s < 4; ++s) {
                EXPECT_NEAR(once.ms.plane(s).color(x, y).r, centre.r, 1);
                EXPECT_NEAR(once.ms.plane(s).color(x, y).g, centre.g, 1);
            }
            const raster::SamplePattern& p = raster::standard_pattern(4);
            for (int s = 0; s < 4; ++s) {
                const glm::vec2 at = glm::vec2(x + 0.5f, y + 0.5f) + glm::vec2(p.offset[static_cast<std::size_t>(s)]) / 16.0f;
                EXPECT_NEAR(each.ms.plane(s).color(x, y).r, raster::to_rgba8(glm::vec3(at.x / kW, 0, 0)).r, 1);
                EXPECT_NEAR(each.ms.plane(s).color(x, y).g, raster::to_rgba8(glm::vec3(0, at.y / kH, 0)).g, 1);
            }
        }
    EXPECT_GT(interior, 500);
}

// Each sample's depth, as the one walk over every sample finds it (shading per pixel), against sample shading, which
// draws each sample with its own moved setup (setup_at_sample): the same bits in every plane, over random overlapping
// triangles whose depth runs across the whole range and slivers whose depth is clamped.
TEST(Multisample, EachSamplesDepthIsItsOwnSetupsBitForBit) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> window_x(-20.0f, kW + 20.0f), window_y(-20.0f, kH + 20.0f), depth(-1.2f, 1.2f);
    PositionShader shader;
    std::vector<glm::uvec3> triangles;
    for (std::uint32_t t = 0; t < 40; ++t) {
        for (int i = 0; i < 3; ++i)
            shader.clip.push_back(fixtures::clip_from_window(window_x(rng), window_y(rng), kW, kH, depth(rng)));
        triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
    }
    raster::DrawState state;
    state.cull = raster::Cull::None;
    for (const int samples : {4, 8}) {
        const Multisampled once = draw_multisampled(shader, triangles, samples, false, state);
        const Multisampled each = draw_multisampled(shader, triangles, samples, true, state);
        int written = 0;
        for (int s = 0; s < samples; ++s)
            for (int y = 0; y < kH; ++y)
                for (int x = 0; x < kW; ++x) {
                    const float got = once.ms.plane(s).depth(x, y), want = each.ms.plane(s).depth(x, y);
                    ASSERT_EQ(std::bit_cast<std::uint32_t>(got), std::bit_cast<std::uint32_t>(want))
                        << samples << " samples, sample " << s << " at " << x << "," << y;
                    written += want < 1.0f;
                }
        EXPECT_GT(written, samples * kW * kH / 2);
    }
}

// Loading and resolving tile by tile (begin, then each submission's tiles) gives the image that loading every sample
// first and resolving at the end gives: for single draws and a batch, a tile reached twice, a load_all between, and
// tiles no triangle reaches, which keep what the frame held.
TEST(Multisample, TileByTileLoadAndResolveMatchTheWholeFrameOnes) {
    constexpr int w = 150, h = 90;  // 3 x 2 tiles, cut
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> ux(0.0f, 100.0f), uy(0.0f, 60.0f), uz(-0.9f, 0.9f);
    auto random_shader = [&] {
        PositionShader s;
        s.width = w;
        s.height = h;
        for (int i = 0; i < 12; ++i) s.clip.push_back(fixtures::clip_from_window(ux(rng), uy(rng), w, h, uz(rng)));
        return s;
    };
    const std::vector<PositionShader> shaders = {random_shader(), random_shader(), random_shader(), random_shader()};
    const std::vector<glm::uvec3> triangles{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {9, 10, 11}};
    raster::DrawState state;
    state.cull = raster::Cull::None;
    auto frame = [&](bool tile_by_tile) {
        raster::Framebuffer single(w, h);
        single.clear(raster::Color(0.1f, 0.2f, 0.3f));
        single.color(140, 80) = {9, 8, 7, 255};  // something drawn before, in a tile no triangle reaches
        raster::MultisampleFramebuffer ms;
        ms.resize(w, h, 4);
        if (tile_by_tile) ms.begin(single);
        else ms.load(single, 1);
        raster::draw(shaders[0], 12, triangles, state, ms.target(false));
        {
            raster::DrawBatch batch(ms.target(false), 2);
            batch.add(shaders[1], 12, triangles, state);
            batch.add(shaders[2], 12, triangles, state);
            batch.submit();
        }
        ms.load_all(2);
        raster::draw(shaders[3], 12, triangles, state, ms.target(false));
        ms.resolve(single, 2);
        return single;
    };
    const raster::Framebuffer whole = frame(false), tiled = frame(true);
    EXPECT_EQ(tiled.color, whole.color);
    EXPECT_EQ(tiled.depth, whole.depth);
    EXPECT_EQ(tiled.color(140, 80), (raster::Rgba8{9, 8, 7, 255}));
    EXPECT_NE(tiled.color(30, 30), tiled.color(149, 0));  // something was drawn
}

// Samples that live tile by tile, in a per-thread buffer of one tile (begin_tiles), give the bytes of whole planes for
// a frame of one submission: at every sample count, shaded once per pixel or per sample, on one thread or two.
TEST(Multisample, SamplesHeldATileAtATimeDrawTheWholePlanesFrame) {
    constexpr int w = 150, h = 90;  // 3 x 2 tiles, cut
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> ux(-10.0f, 160.0f), uy(-10.0f, 100.0f), uz(-0.9f, 0.9f);
    PositionShader shader;
    shader.width = w;
    shader.height = h;
    std::vector<glm::uvec3> triangles;
    for (std::uint32_t i = 0; i < 40; ++i) {
        for (int k = 0; k < 3; ++k) shader.clip.push_back(fixtures::clip_from_window(ux(rng), uy(rng), w, h, uz(rng)));
        triangles.push_back({3 * i, 3 * i + 1, 3 * i + 2});
    }
    raster::DrawState state;
    state.cull = raster::Cull::None;
    for (const int samples : {2, 4, 8, 16})
        for (const bool sample_shading : {false, true})
            for (const int threads : {1, 2}) {
                enum class Start { WholePlanes, Tiles, ClearedTiles };
                auto frame = [&](Start start, bool drawn_before) {
                    const raster::Color background(0.1f, 0.2f, 0.3f);
                    raster::Framebuffer single(w, h);
                    single.clear(background);
                    if (drawn_before) single.color(2, 2) = {9, 8, 7, 255};
                    raster::MultisampleFramebuffer ms;
                    if (start == Start::ClearedTiles) {
                        single.clear(raster::Color(0.9f, 0.1f, 0.5f));  // not read: the samples start cleared
                        ms.begin_tiles(single, samples, raster::ClearedFrame{raster::to_rgba8(background), 1.0f});
                    } else if (start == Start::Tiles) {
                        ms.begin_tiles(single, samples);
                    } else {
                        ms.resize(w, h, samples);
                        ms.begin(single);
                    }
                    raster::DrawBatch batch(ms.target(sample_shading), threads);
                    batch.add(shader, static_cast<std::uint32_t>(shader.clip.size()), std::span(triangles).first(20), state);
                    batch.add(shader, static_cast<std::uint32_t>(shader.clip.size()), std::span(triangles).subspan(20), state);
                    const raster::DrawStats stats = batch.submit();
                    ms.resolve(single, threads);
                    return std::pair{single, stats.fragments_shaded};
                };
                SCOPED_TRACE(testing::Message() << samples << " samples, sample shading " << sample_shading << ", " << threads << " threads");
                const auto [whole, whole_fragments] = frame(Start::WholePlanes, true);
                const auto [tiled, tiled_fragments] = frame(Start::Tiles, true);
                EXPECT_EQ(tiled.color, whole.color);
                EXPECT_EQ(tiled.depth, whole.depth);
                EXPECT_EQ(tiled_fragments, whole_fragments);
                EXPECT_GT(tiled_fragments, 1000u);
                const auto [whole_cleared, _] = frame(Start::WholePlanes, false);
                const auto [cleared, cleared_fragments] = frame(Start::ClearedTiles, false);
                EXPECT_EQ(cleared.color, whole_cleared.color);
                EXPECT_EQ(cleared.depth, whole_cleared.depth);
                EXPECT_EQ(cleared_fragments, whole_fragments);
            }
}

// One white triangle with its right angle at the frame's top-left corner, legs `x` and `y` pixels long.
SolidShader corner_triangle(float x, float y, int w, int h) {
    SolidShader solid;
    solid.clip = {fixtures::clip_from_window(0, 0, w, h), fixtures::clip_from_window(x, 0, w, h), fixtures::clip_from_window(0, y, w, h)};
    return solid;
}

// What needs a plane beyond its tile's draws is refused on samples held a tile at a time, rather than drawn wrong:
// a second submission over a resolved tile, lines, and reading a plane.
TEST(Multisample, SamplesHeldATileAtATimeRefuseWhatNeedsWholePlanes) {
    const SolidShader solid = corner_triangle(60, 40, kW, kH);
    const std::vector<glm::uvec3> triangle{{0, 1, 2}};
    raster::DrawState state;
    state.cull = raster::Cull::None;
    raster::Framebuffer single(kW, kH);
    raster::MultisampleFramebuffer ms;
    EXPECT_THROW(ms.begin_tiles(single, 1), raster::ContractError);
    EXPECT_THROW(ms.begin_tiles(single, 3), raster::ContractError);
    ms.begin_tiles(single, 4);
    raster::draw(solid, 3, triangle, state, ms.target(false));
    EXPECT_THROW(raster::draw(solid, 3, triangle, state, ms.target(false)), raster::ContractError);
    EXPECT_THROW(ms.load_all(1), raster::ContractError);
    EXPECT_THROW((void)ms.plane(0), raster::ContractError);
    raster::DrawState lines = state;
    lines.polygon_mode = raster::PolygonMode::FillAndLine;
    EXPECT_THROW(raster::draw(solid, 3, triangle, lines, ms.target(false)), raster::ContractError);
    raster::DrawState scanline = state;
    scanline.rasterizer = raster::Rasterizer::Scanline;
    EXPECT_THROW(raster::draw(solid, 3, triangle, scanline, ms.target(false)), raster::ContractError);
    ms.resolve(single, 1);
    EXPECT_EQ(single.color(5, 5), (raster::Rgba8{255, 255, 255, 255}));
}

// A cleared start clears at resolve the tiles that no draw reached, and only those.
TEST(Multisample, AClearedFrameHeldByTilesIsClearedWhereNothingWasDrawn) {
    constexpr int w = 150, h = 90;
    const SolidShader solid = corner_triangle(40, 40, w, h);
    const std::vector<glm::uvec3> triangle{{0, 1, 2}};
    raster::DrawState state;
    state.cull = raster::Cull::None;
    raster::Framebuffer single(w, h);
    single.clear(raster::Color(1.0f, 0.0f, 0.0f));
    single.depth.fill(0.5f);
    raster::MultisampleFramebuffer ms;
    ms.begin_tiles(single, 4, raster::ClearedFrame{{0, 0, 255, 255}, 1.0f});
    raster::draw(solid, 3, triangle, state, ms.target(false));
    ms.resolve(single, 2);
    EXPECT_EQ(single.color(5, 5), (raster::Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(single.color(60, 5), (raster::Rgba8{0, 0, 255, 255}));    // the drawn tile, outside the triangle
    EXPECT_EQ(single.color(149, 89), (raster::Rgba8{0, 0, 255, 255}));  // a tile no draw reached
    EXPECT_EQ(single.depth(149, 89), 1.0f);
    EXPECT_EQ(single.depth(60, 5), 1.0f);
}

// Depth is tested per sample: where two triangles cross in depth, each sample keeps the nearer one.
TEST(Multisample, DepthIsTestedAtEachSample) {
    SolidShader back, front;
    back.color = {0.0f, 1.0f, 0.0f};
    front.color = {1.0f, 0.0f, 0.0f};
    // A quad at depth 0.5, then a triangle whose depth runs from -0.5 (in front) at the left to 0.9 (behind) at the right.
    back.clip = {fixtures::clip_from_window(0, 0, kW, kH, 0.5f), fixtures::clip_from_window(kW, 0, kW, kH, 0.5f),
                 fixtures::clip_from_window(kW, kH, kW, kH, 0.5f), fixtures::clip_from_window(0, kH, kW, kH, 0.5f)};
    front.clip = {fixtures::clip_from_window(0, 0, kW, kH, -0.5f), fixtures::clip_from_window(kW, 0, kW, kH, 0.9f),
                  fixtures::clip_from_window(kW, kH, kW, kH, 0.9f), fixtures::clip_from_window(0, kH, kW, kH, -0.5f)};
    const std::vector<glm::uvec3> quad{{0, 3, 2}, {0, 2, 1}};
    raster::MultisampleFramebuffer ms;
    raster::Framebuffer resolved(kW, kH);
    resolved.clear(raster::Color(0.0f));
    ms.resize(kW, kH, 8);
    ms.load(resolved, 1);
    raster::DrawState state;
    state.cull = raster::Cull::None;
    raster::draw(back, 4, quad, state, ms.target(false));
    raster::draw(front, 4, quad, state, ms.target(false));
    ms.resolve(resolved, 2);
    // The front triangle's depth crosses 0.5 at x = 64 * (1.0 / 1.4) = 45.7: fully red left of it, green right of it,
    // and the pixel column it crosses mixed.
    const float cross = kW * 1.0f / 1.4f;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const raster::Rgba8 c = resolved.color(x, y);
            if (x + 1 < cross) {
                EXPECT_EQ(c.r, 255) << x;
            }
            if (x > cross) {
                EXPECT_EQ(c.g, 255) << x;
            }
            EXPECT_NEAR(c.r + c.g, 255, 1) << x << "," << y;
        }
    EXPECT_GT(resolved.color(static_cast<int>(cross), 10).r, 0);
    EXPECT_GT(resolved.color(static_cast<int>(cross), 10).g, 0);
}

// Two parallel quads facing the eye, 1e-5 of the viewing distance apart, near 1e-3 and far 1e6, the back one drawn
// first: reversed-Z keeps the front one on top, where standard depth cannot tell them apart.
double front_share(raster::DepthMode mode) {
    const double n = 1e-3, f = 1e6, distance = 10.0, gap = 1e-5 * distance;
    auto clip_of = [&](double x, double y, double z_eye) {
        const double w = -z_eye;
        const double z = mode == raster::DepthMode::Reversed ? (n / (f - n)) * z_eye + n * f / (f - n)
                                                             : -(f + n) / (f - n) * z_eye - 2.0 * f * n / (f - n);
        return glm::vec4(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), static_cast<float>(w));
    };
    auto quad = [&](double z_eye, glm::vec3 color) {
        SolidShader s;
        s.color = color;
        const double h = -z_eye * 0.9;  // x, y at +-0.9 of the frame
        s.clip = {clip_of(-h, -h, z_eye), clip_of(h, -h, z_eye), clip_of(h, h, z_eye), clip_of(-h, h, z_eye)};
        return s;
    };
    const std::vector<glm::uvec3> tris{{0, 1, 2}, {0, 2, 3}};
    raster::Framebuffer fb(kW, kH);
    fb.clear(raster::Color(0.0f), 1, mode);
    raster::DrawState state;
    state.depth_mode = mode;
    raster::draw(quad(-(distance + gap), {0, 1, 0}), 4, tris, state, fb);
    raster::draw(quad(-distance, {1, 0, 0}), 4, tris, state, fb);
    int front = 0, drawn = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const raster::Rgba8 c = fb.color(x, y);
            drawn += c.r + c.g > 0;
            front += c.r == 255;
        }
    EXPECT_GT(drawn, kW * kH / 2);
    return static_cast<double>(front) / drawn;
}

TEST(ReversedZ, ResolvesQuadsStandardDepthCannot) {
    EXPECT_GE(front_share(raster::DepthMode::Reversed), 0.999);
    EXPECT_LT(front_share(raster::DepthMode::Standard), 0.5);
}

// Reversed-Z stores minus the depth, far at 0: a Phong sphere draws the same colours as with standard depth.
TEST(ReversedZ, DrawsTheSameImageAsStandardDepth) {
    const fixtures::TestMesh sphere = fixtures::uv_sphere(16, 32);
    using Phong = shaders::PhongShader<shaders::Albedo::Uniform>;
    auto render = [&](raster::DepthMode mode) {
        const double n = 0.5, f = 20.0;
        glm::mat4 projection = glm::perspective(glm::radians(60.0f), float(kW) / kH, float(n), float(f));
        if (mode == raster::DepthMode::Reversed) {
            projection[2][2] = static_cast<float>(n / (f - n));
            projection[3][2] = static_cast<float>(n * f / (f - n));
        }
        Phong s;
        s.mesh = sphere.view();
        s.transforms = shaders::Transforms::make(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -4)), projection);
        raster::Framebuffer fb(kW, kH);
        fb.clear(raster::Color(0.1f), 1, mode);
        raster::DrawState state;
        state.depth_mode = mode;
        raster::draw(s, static_cast<std::uint32_t>(sphere.positions.size()), sphere.triangles, state, fb);
        return fb;
    };
    const raster::Framebuffer standard = render(raster::DepthMode::Standard), reversed = render(raster::DepthMode::Reversed);
    int lit = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            EXPECT_EQ(standard.color(x, y).r, reversed.color(x, y).r) << x << "," << y;
            lit += standard.color(x, y).r > 40;
            if (standard.depth(x, y) < 1.0f) {
                EXPECT_LT(reversed.depth(x, y), 0.0f);
            } else {
                EXPECT_EQ(reversed.depth(x, y), 0.0f);
            }
        }
    EXPECT_GT(lit, 300);
}

}  // namespace
