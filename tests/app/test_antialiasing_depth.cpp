// Multisampling and reversed-Z through the shared render loop (app::render_frame): what --msaa, --sample-shading,
// --depth reversed and --infinite-far do to whole frames, lines and wireframes included, and the depth precision
// table the error report prints.
#include "app/io/scene_json.h"
#include "app/render/renderer.h"
#include "app/report/depth_precision.h"
#include "app/scene/default_scene.h"
#include "app/scene/procedural_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace {

raster::Framebuffer render(const app::Scene& scene, const app::RenderSettings& settings) {
    raster::Framebuffer frame;
    app::render_frame(scene, scene.camera, settings, frame);
    return frame;
}

int count_differing(const raster::Framebuffer& a, const raster::Framebuffer& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        const raster::Rgba8 p = a.color.data()[i], q = b.color.data()[i];
        n += p.r != q.r || p.g != q.g || p.b != q.b;
    }
    return n;
}

// Sum over the pixels of |a - b| in the red channel, in steps.
double red_error(const raster::Framebuffer& a, const raster::Framebuffer& b) {
    double e = 0.0;
    for (std::size_t i = 0; i < a.color.size(); ++i) e += std::abs(int(a.color.data()[i].r) - int(b.color.data()[i].r));
    return e;
}

// A white torus on black at a grazing angle: edges everywhere.
app::Scene edge_scene(int size) {
    app::Scene scene;
    scene.width = scene.height = size;
    scene.model.meshes.push_back(app::make_torus(1.0f, 0.12f, 48, 12));
    scene.camera.elevation_deg = 25.0f;
    scene.settings.shading = app::Shading::Unlit;
    return scene;
}

// The mean of an 8x8 block of `big` per pixel: the 64-sample reference the multisampled frames converge to.
raster::Framebuffer box_down(const raster::Framebuffer& big, int factor) {
    raster::Framebuffer small(big.width() / factor, big.height() / factor);
    for (int y = 0; y < small.height(); ++y)
        for (int x = 0; x < small.width(); ++x) {
            int r = 0;
            for (int j = 0; j < factor; ++j)
                for (int i = 0; i < factor; ++i) r += big.color(x * factor + i, y * factor + j).r;
            small.color(x, y) = {static_cast<std::uint8_t>((r + factor * factor / 2) / (factor * factor)), 0, 0, 255};
        }
    return small;
}

TEST(Antialiasing, MoreSamplesConvergeToTheSupersampledImage) {
    const app::Scene scene = edge_scene(96);
    app::Scene big = edge_scene(96 * 8);
    const raster::Framebuffer truth = box_down(render(big, big.settings), 8);
    double previous = 1e30;
    for (const int samples : {1, 2, 4, 8, 16}) {
        app::RenderSettings s = scene.settings;
        s.msaa = samples;
        const double e = red_error(render(scene, s), truth);
        EXPECT_LT(e, previous) << samples << " samples";
        if (samples == 16) {
            EXPECT_LT(e, 0.25 * red_error(render(scene, scene.settings), truth));
        }
        previous = e;
    }
}

TEST(Antialiasing, OneSampleIsTheUsualFrame) {
    app::Scene scene = app::default_scene();
    app::RenderSettings s = scene.settings;
    s.msaa = 1;
    s.sample_shading = true;  // meaningless at one sample: changes nothing
    EXPECT_EQ(count_differing(render(scene, scene.settings), render(scene, s)), 0);
}

// Lines have no coverage to sample: a wireframe is drawn whole into every sample, so it resolves to the one-sample
// wireframe exactly.
TEST(Antialiasing, WireframeAndLinesAreDrawnIntoEverySample) {
    app::Scene scene = app::default_scene();
    scene.settings.view = app::ViewMode::Wireframe;
    app::RenderSettings s = scene.settings;
    s.msaa = 4;
    EXPECT_EQ(count_differing(render(scene, scene.settings), render(scene, s)), 0);
    const std::filesystem::path lines = std::filesystem::path(RENDU_ASSET_SCENE_DIR) / "depth_lines_points.json";
    app::Scene with_lines = app::load_scene(lines);
    app::RenderSettings l = with_lines.settings;
    l.msaa = 8;
    const raster::Framebuffer one = render(with_lines, with_lines.settings), eight = render(with_lines, l);
    // The lines and points are the same pixels; only the triangles' edges are smoothed.
    int line_pixels = 0, kept = 0;
    for (std::size_t i = 0; i < one.color.size(); ++i) {
        const raster::Rgba8 p = one.color.data()[i];
        const bool pure = (p.r == 255 || p.r == 0) && (p.g == 255 || p.g == 0) && (p.b == 255 || p.b == 0) && (p.r | p.g | p.b);
        if (!pure) continue;
        ++line_pixels;
        const raster::Rgba8 q = eight.color.data()[i];
        kept += p.r == q.r && p.g == q.g && p.b == q.b;
    }
    EXPECT_GT(line_pixels, 50);
    EXPECT_GE(kept, 0.9 * line_pixels);
}

TEST(Antialiasing, SampleShadingCostsMoreFragmentsThanMultisampling) {
    app::Scene scene = app::default_scene();
    app::RenderSettings per_pixel = scene.settings, per_sample = scene.settings;
    per_pixel.msaa = per_sample.msaa = 4;
    per_sample.sample_shading = true;
    raster::Framebuffer frame;
    const app::FrameStats once = app::render_frame(scene, scene.camera, per_pixel, frame);
    const app::FrameStats each = app::render_frame(scene, scene.camera, per_sample, frame);
    const app::FrameStats single = app::render_frame(scene, scene.camera, scene.settings, frame);
    EXPECT_GT(each.fragments_shaded, 3 * single.fragments_shaded);
    EXPECT_LT(once.fragments_shaded, 2 * single.fragments_shaded);
    EXPECT_GE(once.fragments_shaded, single.fragments_shaded);
}

TEST(ReversedDepth, DrawsTheDefaultSceneAsStandardDepthDoes) {
    app::Scene scene = app::default_scene();
    app::RenderSettings s = scene.settings;
    s.depth = app::DepthMode::Reversed;
    const raster::Framebuffer standard = render(scene, scene.settings), reversed = render(scene, s);
    // Different depth values, the same surfaces in front: at most a few pixels where two are nearly equally deep.
    EXPECT_LE(count_differing(standard, reversed), static_cast<int>(standard.color.size() / 1000));
    app::CameraSettings infinite = scene.camera;
    infinite.infinite_far = true;
    raster::Framebuffer far;
    app::render_frame(scene, infinite, s, far);
    EXPECT_LE(count_differing(standard, far), static_cast<int>(standard.color.size() / 1000));
}

// The quads: 1e-5 of the distance apart, near 1e-3, far 1e6.
TEST(DepthPrecision, ReversedZResolvesWhatStandardDepthCannot) {
    const app::DepthPrecisionCase c{1e-3f, 1e6f, 10.0f};
    EXPECT_TRUE(app::resolves_gap(c, app::DepthMode::Reversed, false, 1e-5));
    EXPECT_TRUE(app::resolves_gap(c, app::DepthMode::Reversed, true, 1e-5));
    EXPECT_FALSE(app::resolves_gap(c, app::DepthMode::Standard, false, 1e-5));
}

TEST(DepthPrecision, TheTableShowsReversedZAheadAtEveryRange) {
    const std::vector<app::DepthPrecisionRow> rows = app::measure_depth_precision({{0.1f, 100.0f, 50.0f}, {1e-4f, 1e6f, 10.0f}});
    ASSERT_EQ(rows.size(), 2u);
    for (const app::DepthPrecisionRow& r : rows) {
        EXPECT_LT(r.reversed, r.standard / 10.0) << r.at.near_plane << "/" << r.at.far_plane;
        EXPECT_LT(r.reversed_infinite, r.standard / 10.0);
        EXPECT_LT(r.reversed, 1e-5);  // float's 24 bits, whatever the range
    }
    EXPECT_GT(rows[1].standard, 1e-3);  // standard depth at 1e-4 / 1e6: the near plane takes all the precision
}

}  // namespace
