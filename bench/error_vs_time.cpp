// Image error against run time: each of rendu's cheaper ways to draw a scene (shading per face or per vertex instead
// of per fragment, the handout's scanline rasterizer, affine instead of perspective-correct varyings, cheaper texture
// filters, a lower resolution scaled back up) timed and compared, pixel by pixel, with the most faithful way
// (half-space, perspective-correct, Phong per fragment, trilinear). Prints one markdown table per scene.
// Usage: error_vs_time [--frames N] (default 15 timed frames per variant, median reported).
#include "app/default_scene.h"
#include "app/renderer.h"
#include "app/scene_json.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

struct Variant {
    const char* name;
    std::function<void(app::RenderSettings&)> apply;
    int downscale = 1;  // render at 1/downscale of the size, compare after nearest upscaling (the viewer's --scale)
};

struct Error {
    int max = 0;
    double rmse = 0.0, psnr = 0.0, differing = 0.0;  // differing: fraction of pixels off by more than one step
};

Error compare(const raster::Image<raster::Rgba8>& reference, const raster::Image<raster::Rgba8>& image, int downscale) {
    Error e;
    double sum = 0.0;
    std::size_t off = 0;
    for (int y = 0; y < reference.height(); ++y)
        for (int x = 0; x < reference.width(); ++x) {
            const raster::Rgba8 a = reference(x, y);
            const raster::Rgba8 b = image(std::min(x / downscale, image.width() - 1), std::min(y / downscale, image.height() - 1));
            int worst = 0;
            for (const auto& [p, q] : {std::pair{a.r, b.r}, std::pair{a.g, b.g}, std::pair{a.b, b.b}}) {
                const int d = std::abs(int{p} - int{q});
                sum += static_cast<double>(d) * d;
                worst = std::max(worst, d);
            }
            e.max = std::max(e.max, worst);
            off += worst > 1;
        }
    const double n = 3.0 * reference.width() * reference.height();
    e.rmse = std::sqrt(sum / n);
    e.psnr = e.rmse > 0.0 ? 20.0 * std::log10(255.0 / e.rmse) : std::numeric_limits<double>::infinity();
    e.differing = static_cast<double>(off) / (static_cast<double>(reference.width()) * reference.height());
    return e;
}

double median_ms(const app::Scene& scene, const app::RenderSettings& settings, raster::Framebuffer& frame, int frames) {
    app::render_frame(scene, scene.camera, settings, frame);  // warm: textures built, pages touched
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        app::render_frame(scene, scene.camera, settings, frame);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2), ms.end());
    return ms[ms.size() / 2];
}

void report(const char* title, app::Scene scene, const std::vector<Variant>& variants, int frames) {
    scene.settings.shading = app::Shading::Phong;
    scene.settings.rasterizer = app::RasterizerKind::Halfspace;
    scene.settings.interpolation = app::Interpolation::PerspectiveCorrect;
    scene.settings.filter = app::Filter::Trilinear;
    scene.settings.override_filter = true;
    raster::Framebuffer reference;
    const double reference_ms = median_ms(scene, scene.settings, reference, frames);
    std::printf("\n### %s, %d x %d\n\n| variant | ms per frame | time / reference | max diff | RMSE | PSNR dB | pixels off by > 1 |\n"
                "|---|---:|---:|---:|---:|---:|---:|\n",
                title, scene.width, scene.height);
    std::printf("| reference: half-space, perspective-correct, Phong per fragment, trilinear | %.2f | 1.00 | 0 | 0 | inf | 0 |\n",
                reference_ms);
    for (const Variant& v : variants) {
        app::Scene s = scene;
        v.apply(s.settings);
        s.width = scene.width / v.downscale;
        s.height = scene.height / v.downscale;
        raster::Framebuffer frame;
        const double ms = median_ms(s, s.settings, frame, frames);
        const Error e = compare(reference.color, frame.color, v.downscale);
        std::printf("| %s | %.2f | %.2f | %d | %.2f | %.1f | %.2f%% |\n", v.name, ms, ms / reference_ms, e.max, e.rmse, e.psnr,
                    100.0 * e.differing);
    }
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 15;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--frames") == 0) frames = std::max(1, std::atoi(argv[i + 1]));
    using app::RenderSettings;
    const std::vector<Variant> shading = {
        {"Blinn-Phong per fragment", [](RenderSettings& s) { s.shading = app::Shading::Blinn; }},
        {"Gouraud: Phong per vertex", [](RenderSettings& s) { s.shading = app::Shading::Gouraud; }},
        {"flat: Phong per face", [](RenderSettings& s) { s.shading = app::Shading::Flat; }},
        {"affine varyings", [](RenderSettings& s) { s.interpolation = app::Interpolation::Affine; }},
        {"scanline rasterizer (the handout's), perspective-correct",
         [](RenderSettings& s) {
             s.rasterizer = app::RasterizerKind::Scanline;
             s.interpolation = app::Interpolation::PerspectiveCorrect;
         }},
        {"scanline rasterizer, its own affine varyings", [](RenderSettings& s) { s.rasterizer = app::RasterizerKind::Scanline; }},
        {"half resolution, scaled up (viewer --scale 0.5)", [](RenderSettings&) {}, 2},
        {"one thread (same image)", [](RenderSettings& s) { s.threads = 1; }},
    };
    app::Scene built_in = app::default_scene();
    built_in.width = 1280;
    built_in.height = 720;
    report("Built-in scene", built_in, shading, frames);

    std::vector<Variant> textured = {
        {"bilinear", [](RenderSettings& s) { s.filter = app::Filter::Bilinear; }},
        {"nearest", [](RenderSettings& s) { s.filter = app::Filter::Nearest; }},
        {"Gouraud, trilinear", [](RenderSettings& s) { s.shading = app::Shading::Gouraud; }},
        {"affine varyings (uv too)", [](RenderSettings& s) { s.interpolation = app::Interpolation::Affine; }},
    };
    app::Scene checker = app::load_scene(RENDU_ASSET_SCENE_DIR "/textured_checker.json");
    checker.width = 1280;
    checker.height = 720;
    report("Textured checker (assets/scenes/textured_checker.json)", checker, textured, frames);
    return 0;
}
