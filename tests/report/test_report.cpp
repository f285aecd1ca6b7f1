// rendu report's library side (app/report/image_error.h, app/report/report.h): the error figures on hand-made images whose answers
// are known, the box filter of the ground truth, the bilinear upscale, the Pareto front, the heat map's colour map,
// and the converged image of a scene. The command itself is tests/scripts/report.sh.
#include "app/render/renderer.h"
#include "app/report/image_error.h"
#include "app/report/report.h"
#include "app/report/report_scenes.h"
#include "app/scene/error.h"
#include "raster/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace {

using raster::Rgba8;

raster::Image<Rgba8> uniform(int w, int h, Rgba8 c) { return raster::Image<Rgba8>(w, h, c); }

TEST(MeasureError, HandMadeImageHasKnownFigures) {
    const raster::Image<Rgba8> image = uniform(2, 2, {10, 20, 30, 255});
    app::StepImage truth(2, 2, glm::vec3(10.0f, 20.0f, 30.0f));
    truth(1, 0) = {13.0f, 20.0f, 30.0f};  // 3 steps off: over 2
    truth(0, 1) = {10.0f, 22.0f, 30.0f};  // exactly 2 off: not over 2
    truth(1, 1) = {10.0f, 20.0f, 26.0f};  // 4 off
    const app::ImageError e = app::measure_error(image, truth);
    EXPECT_DOUBLE_EQ(e.rmse, std::sqrt((9.0 + 4.0 + 16.0) / 12.0));
    EXPECT_DOUBLE_EQ(e.psnr_db, 20.0 * std::log10(255.0 / std::sqrt(29.0 / 12.0)));
    EXPECT_DOUBLE_EQ(e.max_abs, 4.0);
    EXPECT_DOUBLE_EQ(e.pct_over_2, 50.0);
}

TEST(MeasureError, EqualImagesHaveNoErrorAndInfinitePsnr) {
    const raster::Image<Rgba8> image = uniform(3, 2, {0, 128, 255, 255});
    const app::StepImage truth(3, 2, glm::vec3(0.0f, 128.0f, 255.0f));
    const app::ImageError e = app::measure_error(image, truth);
    EXPECT_EQ(e.rmse, 0.0);
    EXPECT_EQ(e.psnr_db, std::numeric_limits<double>::infinity());
    EXPECT_EQ(e.max_abs, 0.0);
    EXPECT_EQ(e.pct_over_2, 0.0);
}

TEST(MeasureError, TruthBetweenBytesCountsOnlyItsFraction) {
    // A byte can be no nearer than half a step to 100.5: that half step is all the error there is.
    const app::ImageError e = app::measure_error(uniform(4, 4, {100, 100, 100, 255}), app::StepImage(4, 4, glm::vec3(100.5f)));
    EXPECT_DOUBLE_EQ(e.rmse, 0.5);
    EXPECT_DOUBLE_EQ(e.max_abs, 0.5);
    EXPECT_EQ(e.pct_over_2, 0.0);
}

TEST(MeasureError, ChannelsOtherThanRgbAreIgnoredAndOnePixelIsAPercentOfAHundred) {
    raster::Image<Rgba8> image = uniform(10, 10, {50, 50, 50, 0});  // alpha is not compared
    image(7, 3) = {50, 53, 50, 255};
    const app::ImageError e = app::measure_error(image, app::StepImage(10, 10, glm::vec3(50.0f)));
    EXPECT_DOUBLE_EQ(e.pct_over_2, 1.0);
    EXPECT_DOUBLE_EQ(e.max_abs, 3.0);
    EXPECT_DOUBLE_EQ(e.rmse, std::sqrt(9.0 / 300.0));
}

TEST(MeasureError, SizesMustMatch) {
    EXPECT_THROW(app::measure_error(uniform(2, 2, {}), app::StepImage(2, 3)), raster::ContractError);
    EXPECT_THROW(app::measure_error(uniform(0, 0, {}), app::StepImage(0, 0)), raster::ContractError);
}

TEST(ErrorPerPixel, IsTheLargestChannelDifference) {
    raster::Image<Rgba8> image = uniform(2, 1, {10, 10, 10, 255});
    image(1, 0) = {12, 4, 10, 255};
    const raster::Image<float> e = app::error_per_pixel(image, app::StepImage(2, 1, glm::vec3(10.0f)));
    EXPECT_EQ(e(0, 0), 0.0f);
    EXPECT_EQ(e(1, 0), 6.0f);
}

TEST(PercentOver, CountsPixelsAboveTheThreshold) {
    raster::Image<float> steps(4, 1, 0.0f);
    steps(1, 0) = 2.0f;
    steps(2, 0) = 2.5f;
    steps(3, 0) = 9.0f;
    EXPECT_DOUBLE_EQ(app::percent_over(steps, 0.0f), 75.0);
    EXPECT_DOUBLE_EQ(app::percent_over(steps, 2.0f), 50.0);  // 2 is not above 2
    EXPECT_DOUBLE_EQ(app::percent_over(steps, 9.0f), 0.0);
}

TEST(Ssim, FlatImagesHaveTheLuminanceTermAlone) {
    // With no variance the contrast and structure term is C2 / C2: SSIM = (2ab + C1) / (a^2 + b^2 + C1), each channel.
    const double c1 = (0.01 * 255.0) * (0.01 * 255.0);
    const auto expected = [&](double a, double b) { return (2.0 * a * b + c1) / (a * a + b * b + c1); };
    const app::StepImage truth(13, 9, glm::vec3(100.0f, 50.0f, 0.0f));
    const double got = app::ssim(uniform(13, 9, {110, 50, 20, 255}), truth);
    EXPECT_NEAR(got, (expected(110, 100) + 1.0 + expected(20, 0)) / 3.0, 1e-12);
}

TEST(Ssim, OneForEqualImagesAndFallingWithNoise) {
    raster::Image<Rgba8> image(40, 30);
    app::StepImage truth(40, 30);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            const auto v = static_cast<std::uint8_t>((x * 7 + y * 13) % 256);
            image(x, y) = {v, static_cast<std::uint8_t>(255 - v), static_cast<std::uint8_t>(x * 6), 255};
            truth(x, y) = {image(x, y).r, image(x, y).g, image(x, y).b};
        }
    EXPECT_EQ(app::ssim(image, truth), 1.0);
    double last = 1.0;
    for (const int amplitude : {2, 8, 32}) {
        raster::Image<Rgba8> noisy = image;
        for (std::size_t i = 0; i < noisy.size(); ++i) {
            const int n = (static_cast<int>(i * 2654435761u % 1000u) - 500) * amplitude / 500;
            noisy.data()[i].r = static_cast<std::uint8_t>(std::clamp(noisy.data()[i].r + n, 0, 255));
        }
        const double s = app::ssim(noisy, truth);
        EXPECT_LT(s, last) << amplitude;
        EXPECT_GT(s, 0.0) << amplitude;
        last = s;
    }
    EXPECT_THROW(app::ssim(uniform(3, 3, {}), app::StepImage(4, 3)), raster::ContractError);
}

TEST(BoxAverage, EachBlockIsTheMeanOfItsSamples) {
    // Two 8 x 8 blocks: a checker of 0 and 255 (mean 127.5), and x + 8 y in red (mean 31.5), y in green (3.5).
    raster::Image<Rgba8> samples(16, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const std::uint8_t c = (x + y) % 2 ? 255 : 0;
            samples(x, y) = {c, c, c, 255};
            samples(8 + x, y) = {static_cast<std::uint8_t>(x + 8 * y), static_cast<std::uint8_t>(y), 200, 255};
        }
    const app::StepImage mean = app::box_average(samples, 8);
    ASSERT_EQ(mean.width(), 2);
    ASSERT_EQ(mean.height(), 1);
    EXPECT_EQ(mean(0, 0), glm::vec3(127.5f));
    EXPECT_EQ(mean(1, 0), glm::vec3(31.5f, 3.5f, 200.0f));
}

TEST(BoxAverage, FactorOneIsTheImageItself) {
    raster::Image<Rgba8> samples(3, 2);
    for (std::size_t i = 0; i < samples.size(); ++i) samples.data()[i] = {static_cast<std::uint8_t>(40 * i), 7, 255, 255};
    const app::StepImage same = app::box_average(samples, 1);
    for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_EQ(same.data()[i], glm::vec3(static_cast<float>(40 * i), 7.0f, 255.0f));
}

TEST(BoxAverage, SrgbSamplesAreAveragedInLinearLight) {
    // Half black and half white averages to linear 0.5, which sRGB encodes as 188 (not 127.5).
    raster::Image<Rgba8> block(2, 2);
    block(0, 0) = block(1, 1) = {0, 0, 0, 255};
    block(1, 0) = block(0, 1) = {255, 255, 255, 255};
    const app::StepImage mean = app::box_average(block, 2, app::SampleEncoding::Srgb);
    EXPECT_NEAR(mean(0, 0).r, 187.5f, 0.6f);
    const app::StepImage flat = app::box_average(uniform(2, 2, {90, 90, 90, 255}), 2, app::SampleEncoding::Srgb);
    EXPECT_NEAR(flat(0, 0).g, 90.0f, 1e-3f);
}

TEST(BoxAverage, SizeMustBeWholeBlocks) { EXPECT_THROW(app::box_average(uniform(9, 8, {}), 8), raster::ContractError); }

TEST(UpscaleBilinear, PixelCentresAlignAndEdgesClamp) {
    raster::Image<Rgba8> image(2, 1);
    image(0, 0) = {0, 0, 0, 255};
    image(1, 0) = {255, 255, 255, 255};
    const raster::Image<Rgba8> up = app::upscale_bilinear(image, 4, 2);
    // Output centres 0.5, 1.5, 2.5, 3.5 fall at source x -0.25 (clamped to 0), 0.25, 0.75, 1.25 (clamped to 1).
    const int expected[] = {0, 64, 191, 255};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) EXPECT_EQ(up(x, y).r, expected[x]) << x << "," << y;
}

TEST(ParetoFront, KeepsOnlyTheUndominated) {
    //              0 fast/bad  1 dominated by 0  2 slow/good  3 same as 2  4 dominated by 2 (slower, equal error)
    const std::vector<double> ms{1.0, 2.0, 5.0, 5.0, 6.0}, err{10.0, 11.0, 1.0, 1.0, 1.0};
    const std::vector<bool> front = app::pareto_front(ms, err);
    EXPECT_EQ(front, (std::vector<bool>{true, false, true, true, false}));
}

TEST(HeatColor, LightnessRisesAlongTheMap) {
    // Relative luminance of the sRGB bytes, decoded: a perceptual map must not dip anywhere.
    const auto luminance = [](Rgba8 c) {
        const auto lin = [](std::uint8_t b) { return std::pow((b / 255.0 + 0.055) / 1.055, 2.4); };
        return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
    };
    double previous = -1.0;
    for (int i = 0; i <= 32; ++i) {
        const double y = luminance(app::heat_color(static_cast<float>(i) / 32.0f));
        EXPECT_GT(y, previous) << "at t = " << i / 32.0;
        previous = y;
    }
    EXPECT_LT(luminance(app::heat_color(0.0f)), 0.03);
    EXPECT_GT(luminance(app::heat_color(1.0f)), 0.75);
}

TEST(HeatMap, ZeroIsTheDarkestAndTheScaleSaturates) {
    raster::Image<float> e(3, 1);
    e(0, 0) = 0.0f;
    e(1, 0) = app::kHeatScaleSteps;
    e(2, 0) = 10.0f * app::kHeatScaleSteps;
    const app::Rgb8Image heat = app::heat_map(e);
    const Rgba8 dark = app::heat_color(0.0f), bright = app::heat_color(1.0f);
    EXPECT_EQ(heat.rgb[0], dark.r);
    EXPECT_EQ(heat.rgb[3], bright.r);
    EXPECT_EQ(heat.rgb[4], bright.g);
    EXPECT_EQ(heat.rgb[6], bright.r);
}

TEST(GroundTruthGrid, ShrinksForLargeFrames) {
    EXPECT_EQ(app::ground_truth_grid_for(640, 480), 8);
    EXPECT_EQ(app::ground_truth_grid_for(1280, 960), 8);
    EXPECT_EQ(app::ground_truth_grid_for(1920, 1080), 6);  // 1920 x 1080 x 36 samples is the most under 1280 x 960 x 64
    EXPECT_EQ(app::ground_truth_grid_for(4000, 100, 1LL << 40), 4);  // 16384 on a side
    EXPECT_EQ(app::ground_truth_grid_for(10000, 10000), 1);
}

// A small scene to converge: the handout's sphere at 40 x 30.
app::Scene small_sphere() {
    app::Scene s = app::phong_sphere_scene();
    s.width = 40;
    s.height = 30;
    return s;
}

TEST(RenderConverged, GridOneIsTheConvergedSettingsFrame) {
    const app::Scene s = small_sphere();
    const app::ConvergedImage one = app::render_converged(s, s.camera, s.settings, 40, 30, 1);
    raster::Framebuffer frame;
    app::render_frame(s, s.camera, app::converged_settings(s.settings), frame);
    ASSERT_EQ(one.color.width(), 40);
    for (std::size_t i = 0; i < frame.color.size(); ++i) {
        const Rgba8 p = frame.color.data()[i];
        ASSERT_EQ(one.color.data()[i], glm::vec3(p.r, p.g, p.b)) << "pixel " << i;
    }
}

TEST(RenderConverged, EdgesConvergeBetweenTheOneSampleValues) {
    const app::Scene s = small_sphere();
    const app::ConvergedImage truth = app::render_converged(s, s.camera, s.settings, 40, 30);
    EXPECT_EQ(truth.grid, 8);
    EXPECT_GT(truth.ms, 0.0);
    raster::Framebuffer frame;
    app::render_frame(s, s.camera, app::reference_settings(s.settings), frame);
    const app::ImageError e = app::measure_error(frame.color, truth.color);
    // The silhouette is aliased at one sample, so the frame is not the truth; but the interior nearly is.
    EXPECT_GT(e.rmse, 0.5);
    EXPECT_GT(e.max_abs, 20.0);
    EXPECT_LT(e.pct_over_2, 40.0);
    int fractional = 0;
    for (std::size_t i = 0; i < truth.color.size(); ++i) fractional += truth.color.data()[i].r != std::floor(truth.color.data()[i].r);
    EXPECT_GT(fractional, 20);  // the silhouette's pixels are partly covered
}

TEST(RenderConverged, RefusesTwoDimensionalScenesAndHugeFrames) {
    app::Scene flat;
    flat.draws.push_back(app::PointDraw{{1, 1}, raster::Color(1.0f), std::nullopt});
    EXPECT_THROW(app::render_converged(flat, flat.camera, flat.settings, 8, 8), app::InputError);
    const app::Scene s = small_sphere();
    EXPECT_THROW(app::render_converged(s, s.camera, s.settings, 4000, 10), app::InputError);
}

TEST(ConvergedSettings, ForceTheFaithfulPipeline) {
    app::RenderSettings s;
    s.shading = app::Shading::Gouraud;
    s.rasterizer = app::RasterizerKind::Scanline;
    s.filter = app::Filter::Nearest;
    s.msaa = 4;
    s.depth = app::DepthMode::Reversed;
    s.phong.ks = 0.1f;
    const app::RenderSettings c = app::converged_settings(s);
    EXPECT_EQ(c.shading, app::Shading::Phong);
    EXPECT_EQ(c.rasterizer, app::RasterizerKind::Halfspace);
    EXPECT_EQ(c.interpolation, app::Interpolation::PerspectiveCorrect);
    EXPECT_EQ(c.filter, app::Filter::Trilinear);
    EXPECT_TRUE(c.override_filter);
    EXPECT_EQ(c.msaa, 1);
    EXPECT_EQ(c.depth, app::DepthMode::Standard);
    EXPECT_EQ(c.phong.ks, 0.1f);  // lighting is the scene's
}

TEST(ReportVariants, NamedOnceEachWithTheRequiredOnes) {
    std::set<std::string> names;
    for (const app::ReportVariant& v : app::report_variants()) {
        EXPECT_TRUE(names.insert(v.name).second) << v.name << " twice";
        EXPECT_NE(v.apply, nullptr);
        EXPECT_FALSE(v.change.empty());
    }
    EXPECT_EQ(app::report_variants().front().name, "default");
    for (const char* required : {"default", "flat", "gouraud", "blinn", "affine", "scanline", "nearest", "bilinear", "trilinear", "msaa2",
                                 "msaa4", "msaa8", "msaa16", "msaa4_sample_shading", "half_res", "depth_reversed"})
        EXPECT_TRUE(names.count(required)) << required;
}

TEST(ReportScenes, FiveBuiltInScenesWithTheirTraits) {
    const std::vector<app::ReportScene> scenes = app::builtin_report_scenes();
    ASSERT_EQ(scenes.size(), 5u);
    std::size_t dense = 0;
    for (const app::Mesh& m : scenes[4].scene.model.meshes) dense += m.triangles.size();
    EXPECT_GE(dense, 200000u);
    EXPECT_FALSE(scenes[1].scene.model.textures.empty());  // the checker is a texture
    for (const app::ReportScene& s : scenes) {
        EXPECT_TRUE(s.scene.has_3d()) << s.name;
        EXPECT_TRUE(s.scene.draws.empty()) << s.name;
    }
}

}  // namespace
