#include "app/report/report.h"

#include "app/cli/cli.h"
#include "app/cli/cli_choices.h"
#include "app/cli/input.h"
#include "app/io/image_io.h"
#include "app/io/scene_json.h"
#include "app/render/renderer.h"
#include "app/report/depth_precision.h"
#include "app/report/report_plot.h"
#include "app/report/report_scenes.h"
#include "app/scene/error.h"
#include "raster/error.h"
#include "raster/framebuffer.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

namespace app {
namespace fs = std::filesystem;

RenderSettings converged_settings(RenderSettings settings) {
    // Unlit is a choice of what to show, not an approximation of Phong: it converges to itself.
    if (settings.shading != Shading::Unlit) settings.shading = Shading::Phong;
    settings.rasterizer = RasterizerKind::Halfspace;
    settings.interpolation = Interpolation::PerspectiveCorrect;
    settings.filter = Filter::Trilinear;
    settings.override_filter = true;
    // The 8 x 8 grid is the multisampling, done by hand; every sample is shaded.
    settings.msaa = 1;
    settings.sample_shading = false;
    settings.depth = DepthMode::Standard;
    return settings;
}

ConvergedImage render_converged(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, int width, int height,
                                int grid) {
    if (width < 1 || height < 1 || grid < 1)
        throw raster::ContractError("render_converged: " + std::to_string(width) + " x " + std::to_string(height) + ", grid " +
                                    std::to_string(grid));
    if (!scene.draws.empty())
        throw InputError(scene.name + ": the ground truth is for 3D scenes; 2D primitives are drawn in pixels of the frame's own size");
    if (static_cast<long long>(width) * grid > kMaxImageSide || static_cast<long long>(height) * grid > kMaxImageSide)
        throw InputError(std::to_string(width) + " x " + std::to_string(height) + ": the ground truth would be " + std::to_string(width * grid) +
                         " x " + std::to_string(height * grid) + " pixels, more than " + std::to_string(kMaxImageSide) + " on a side");
    const auto start = std::chrono::steady_clock::now();
    const RenderSettings converged = converged_settings(settings);
    ConvergedImage out;
    out.grid = grid;
    {
        raster::Framebuffer samples(width * grid, height * grid);
        render_frame(scene, camera, converged, samples, true);
        // render_frame encodes only the colour views to sRGB; the data views keep their bytes.
        const bool srgb_bytes = converged.srgb && (converged.view == ViewMode::Shaded || converged.view == ViewMode::Wireframe ||
                                                   converged.view == ViewMode::ShadedWireframe);
        out.color = box_average(samples.color, grid, srgb_bytes ? SampleEncoding::Srgb : SampleEncoding::Linear);
    }
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
}

int ground_truth_grid_for(int width, int height, long long max_samples) {
    for (int grid = kGroundTruthGrid; grid >= 2; --grid) {
        const long long w = static_cast<long long>(width) * grid, h = static_cast<long long>(height) * grid;
        if (w <= kMaxImageSide && h <= kMaxImageSide && w * h <= max_samples) return grid;
    }
    return 1;
}

RenderSettings reference_settings(RenderSettings s) {
    s.shading = Shading::Phong;
    s.view = ViewMode::Shaded;
    s.rasterizer = RasterizerKind::Halfspace;
    s.interpolation = Interpolation::RasterizersOwn;  // the half-space rasterizer's own: perspective-correct
    s.override_filter = false;
    s.msaa = 1;
    s.sample_shading = false;
    s.depth = DepthMode::Standard;
    return s;
}

CameraSettings reference_camera(CameraSettings c) {
    c.infinite_far = false;
    return c;
}

const std::vector<ReportVariant>& report_variants() {
    using S = RenderSettings;
    using C = CameraSettings;
    static const std::vector<ReportVariant> variants{
        {"default", "the reference: Phong per fragment, half-space, perspective-correct, material's filter, 1 sample", 1.0, 1,
         [](S&, C&) {}},
        {"flat", "Phong once per triangle (face normal)", 1.0, 1, [](S& s, C&) { s.shading = Shading::Flat; }},
        {"gouraud", "Phong once per vertex, colours interpolated", 1.0, 1, [](S& s, C&) { s.shading = Shading::Gouraud; }},
        {"blinn", "Blinn-Phong per fragment (half vector)", 1.0, 1, [](S& s, C&) { s.shading = Shading::Blinn; }},
        {"affine", "varyings interpolated in screen space", 1.0, 1, [](S& s, C&) { s.interpolation = Interpolation::Affine; }},
        {"scanline", "the handout's scanline rasterizer, varyings kept perspective-correct", 1.0, 1,
         [](S& s, C&) {
             s.rasterizer = RasterizerKind::Scanline;
             s.interpolation = Interpolation::PerspectiveCorrect;
         }},
        {"nearest", "every texture sampled nearest", 1.0, 1, [](S& s, C&) {
             s.filter = Filter::Nearest;
             s.override_filter = true;
         }},
        {"bilinear", "every texture sampled bilinear (level 0)", 1.0, 1, [](S& s, C&) {
             s.filter = Filter::Bilinear;
             s.override_filter = true;
         }},
        {"trilinear", "every texture sampled trilinear (mipmaps)", 1.0, 1, [](S& s, C&) {
             s.filter = Filter::Trilinear;
             s.override_filter = true;
         }},
        {"msaa2", "2 coverage samples per pixel, shaded once per pixel and triangle", 2.0, 1, [](S& s, C&) { s.msaa = 2; }},
        {"msaa4", "4 coverage samples per pixel", 4.0, 1, [](S& s, C&) { s.msaa = 4; }},
        {"msaa8", "8 coverage samples per pixel", 8.0, 1, [](S& s, C&) { s.msaa = 8; }},
        {"msaa16", "16 coverage samples per pixel", 16.0, 1, [](S& s, C&) { s.msaa = 16; }},
        {"msaa4_sample_shading", "4 samples per pixel, each one shaded (supersampling)", 4.0, 1,
         [](S& s, C&) {
             s.msaa = 4;
             s.sample_shading = true;
         }},
        {"half_res", "half the width and height, upscaled bilinearly; timed at the half size", 0.25, 2, [](S&, C&) {}},
        {"depth_reversed", "reversed-Z depth (near 1, far 0, greater-than test)", 1.0, 1, [](S& s, C&) { s.depth = DepthMode::Reversed; }},
        {"reversed_infinite_far", "reversed-Z with no far plane", 1.0, 1,
         [](S& s, C& c) {
             s.depth = DepthMode::Reversed;
             c.infinite_far = true;
         }},
    };
    return variants;
}

std::vector<bool> pareto_front(const std::vector<double>& ms, const std::vector<double>& error) {
    std::vector<bool> front(ms.size(), true);
    for (std::size_t i = 0; i < ms.size(); ++i)
        for (std::size_t j = 0; j < ms.size() && front[i]; ++j)
            if (ms[j] <= ms[i] && error[j] <= error[i] && (ms[j] < ms[i] || error[j] < error[i])) front[i] = false;
    return front;
}

namespace {

constexpr const char* kReportDescription =
    "rendu report: image error against run time, for each way rendu can draw a scene.\n\n"
    "  rendu report [--quick] [--size WxH] [--out DIR] [SCENE...]\n\n"
    "Each scene is drawn by every variant below, each one change from the reference (Phong per fragment, half-space\n"
    "rasterizer, perspective-correct varyings, each material's own texture filter, 1 sample per pixel): default, flat,\n"
    "gouraud, blinn, affine, scanline, nearest, bilinear, trilinear, msaa2, msaa4, msaa8, msaa16, msaa4_sample_shading,\n"
    "half_res (half width and height, upscaled), depth_reversed, reversed_infinite_far.\n\n"
    "Time: the median milliseconds per frame (and min, max) over at least 5 frames and 0.3 s of frames (--quick: 3\n"
    "frames, 0.05 s), after one frame to warm up, timed in rounds that go through all the variants of a scene in turn\n"
    "(a passing load then slows them alike). Error: against the ground truth, the same scene and camera converged:\n"
    "64 samples per pixel at the centres of an 8 x 8 grid of strata (drawn at 8 times the width and height, Phong per\n"
    "fragment, half-space, perspective-correct, trilinear forced, then each 8 x 8 block averaged). Every variant,\n"
    "default included, is measured against it: rmse and max_abs in 8-bit steps (0..255) over R, G and B, psnr_db,\n"
    "and pct_over_2, the percent of pixels with a channel more than 2 steps off.\n\n"
    "Writes into DIR (default rendu-report, created):\n"
    "  report.csv          scene,variant,samples,ms_median,rmse,psnr_db,max_abs,pct_over_2, then ms_min, ms_max,\n"
    "                      frames, width, height, pareto_front (1: no variant is both faster and more accurate), truth_ms\n"
    "  report.md           the same table, one section per scene, and how to read it\n"
    "  error_vs_time.png   rmse against time, log-log: a marker per variant, a colour per scene, each scene's Pareto front\n"
    "  heat/SCENE_VARIANT.png\n"
    "                      each variant's per-pixel error (largest channel, square-root scale, 64 steps and more\n"
    "                      brightest; heat_scale.png shows the colour map)\n"
    "  truth/SCENE.png     the ground truth\n\n"
    "Without SCENE: five built-in scenes (the built-in scene, a checker plane to the horizon, thin features, the\n"
    "handout's Phong sphere, a dense torus). SCENE (.json scene, .obj, .gltf, .glb) replaces them, named by its file\n"
    "stem, and is drawn at the report's size. docs/report.md explains the figures. Exit status as rendu's.\n";

// Frames are timed in rounds that go through every variant of a scene in turn, so that a load that comes and goes
// (another build on the machine) slows all the variants alike rather than the few that ran meanwhile.
struct TimingPolicy {
    int rounds = 5;         // each round times at least one frame of every variant
    double min_ms = 300.0;  // per variant, over all its rounds
    int max_frames = 200;   // per variant
};

struct FrameTimes {
    double median = 0.0, min = 0.0, max = 0.0;
    int frames = 0;
};

FrameTimes summarize(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    return {n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]), ms.front(), ms.back(), static_cast<int>(n)};
}

struct VariantRun {
    const ReportVariant* variant = nullptr;
    RenderSettings settings;
    CameraSettings camera;
    raster::Framebuffer frame;
    std::vector<double> ms;
};

// One round's frames of `run`: at least one, then until its share of min_ms or of max_frames.
void time_round(const Scene& scene, VariantRun& run, const TimingPolicy& policy) {
    const double round_ms = policy.min_ms / policy.rounds;
    const int round_frames = std::max(1, policy.max_frames / policy.rounds);
    double spent = 0.0;
    for (int frames = 0; frames < 1 || (spent < round_ms && frames < round_frames); ++frames) {
        const auto start = std::chrono::steady_clock::now();
        render_frame(scene, run.camera, run.settings, run.frame, true);
        run.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        spent += run.ms.back();
    }
}

struct ReportRow {
    std::string scene;
    const ReportVariant* variant = nullptr;
    FrameTimes times;
    ImageError error;
    int width = 0, height = 0;
    bool on_front = false;
};

struct SceneSummary {
    std::string name, description;
    int width = 0, height = 0, grid = kGroundTruthGrid;
    std::size_t triangles = 0;
    double truth_ms = 0.0;
};

// Steps done out of the total, the step under way and the time left, on stderr: one line updated in place on a
// terminal; otherwise (a log) each scene's first step and then a line a second at most.
class ReportProgress {
public:
    ReportProgress(int total, bool enabled) : total_(total), enabled_(enabled), tty_(::isatty(STDERR_FILENO) == 1) {}

    void starting(const std::string& scene, const std::string& step, bool scene_start = false) {
        if (!enabled_) return;
        const double seconds = elapsed_s();
        if (!tty_ && !scene_start && seconds - last_line_s_ < 1.0) return;
        last_line_s_ = seconds;
        char eta[48] = "";
        if (done_ > 0) std::snprintf(eta, sizeof eta, ", ETA %.0f s", seconds / done_ * (total_ - done_));
        std::fprintf(stderr, "%srendu report: %d/%d done, %.1f s%s; %s: %s%s", tty_ ? "\r" : "", done_, total_, seconds, eta, scene.c_str(),
                     step.c_str(), tty_ ? "\033[K" : "\n");
        std::fflush(stderr);
    }
    void finished_step() { ++done_; }
    void finished(const std::string& what) {
        if (!enabled_) return;
        std::fprintf(stderr, "%srendu report: %d/%d done in %.1f s; %s%s\n", tty_ ? "\r" : "", done_, total_, elapsed_s(), what.c_str(),
                     tty_ ? "\033[K" : "");
    }

private:
    double elapsed_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    int total_, done_ = 0;
    bool enabled_, tty_;
    double last_line_s_ = -1.0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// A file stem as a scene name: letters, digits, '-', '_' and '.', so that it is one CSV field and one file name.
std::string scene_name_from(const fs::path& path) {
    std::string name = path.stem().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
    return name.empty() ? "scene" : name;
}

std::vector<ReportScene> load_report_scenes(const std::vector<std::string>& inputs, const std::vector<std::string>& data, bool quiet) {
    if (inputs.empty()) return builtin_report_scenes();
    std::vector<ReportScene> scenes;
    std::set<std::string> names;
    for (const std::string& input : inputs) {
        Options options;
        options.input = input;
        options.data_dirs = data;
        ReportScene s;
        s.scene = load_input(options);
        if (!s.scene.draws.empty())
            throw InputError(input + ": has 2D primitives, drawn in pixels of the scene's own size; the report measures 3D scenes");
        if (!s.scene.has_3d()) throw InputError(input + ": no 3D meshes to measure");
        for (const std::string& w : s.scene.model.warnings)
            if (!quiet) std::fprintf(stderr, "rendu: warning: %s\n", w.c_str());
        std::string name = scene_name_from(input);
        for (int k = 2; names.count(name); ++k) name = scene_name_from(input) + "_" + std::to_string(k);
        names.insert(name);
        s.name = name;
        s.description = input;
        scenes.push_back(std::move(s));
    }
    return scenes;
}

void make_folder(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw InputError(dir.string() + ": cannot create the output folder");
}

std::string format(const char* pattern, double value) {
    if (std::isinf(value)) return "inf";
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string csv_text(const std::vector<ReportRow>& rows, const std::vector<SceneSummary>& scenes) {
    std::ostringstream out;
    out << "scene,variant,samples,ms_median,rmse,psnr_db,max_abs,pct_over_2,ms_min,ms_max,frames,width,height,pareto_front,truth_ms\n";
    for (const ReportRow& r : rows) {
        const auto scene = std::find_if(scenes.begin(), scenes.end(), [&](const SceneSummary& s) { return s.name == r.scene; });
        out << r.scene << ',' << r.variant->name << ',' << format("%g", r.variant->samples) << ',' << format("%.3f", r.times.median) << ','
            << format("%.4f", r.error.rmse) << ',' << format("%.2f", r.error.psnr_db) << ',' << format("%.3f", r.error.max_abs) << ','
            << format("%.3f", r.error.pct_over_2) << ',' << format("%.3f", r.times.min) << ',' << format("%.3f", r.times.max) << ','
            << r.times.frames << ',' << r.width << ',' << r.height << ',' << (r.on_front ? 1 : 0) << ',' << format("%.1f", scene->truth_ms)
            << '\n';
    }
    return out.str();
}

// Scientific notation with 2 significant digits; the bounds of the search as words.
std::string gap_text(double gap) {
    if (gap >= 1.0) return "> 1e-1";
    if (gap <= 1e-9) return "1e-9 or less";
    return format("%.1e", gap);
}

std::string depth_precision_text(const std::vector<DepthPrecisionRow>& rows) {
    std::ostringstream out;
    out << "## Depth precision\n\n"
           "The smallest gap between two parallel quads facing the eye, as a fraction of their distance, that each depth mode "
           "still draws in order (the back one drawn first, the front one on top on 99.9% of its pixels), found by rendering "
           "them (app/report/depth_precision.cpp). Standard depth spends its float precision near the near plane, so it fails as "
           "far / near grows; reversed-Z keeps close to float's own relative precision (2^-24, 6e-8) at every distance.\n\n"
           "| near | far | distance | standard | reversed-Z | reversed-Z, infinite far |\n|---:|---:|---:|---:|---:|---:|\n";
    for (const DepthPrecisionRow& r : rows)
        out << "| " << format("%g", static_cast<double>(r.at.near_plane)) << " | " << format("%g", static_cast<double>(r.at.far_plane)) << " | "
            << format("%g", static_cast<double>(r.at.distance)) << " | " << gap_text(r.standard) << " | " << gap_text(r.reversed) << " | "
            << gap_text(r.reversed_infinite) << " |\n";
    out << "\n";
    return out.str();
}

std::string markdown_text(const std::vector<ReportRow>& rows, const std::vector<SceneSummary>& scenes, const TimingPolicy& policy,
                          int threads, bool quick, const std::vector<DepthPrecisionRow>& depth_precision) {
    std::ostringstream out;
    out << "# rendu report: image error against run time\n\n";
    out << scenes.size() << " scenes, " << report_variants().size() << " variants each, at " << scenes.front().width << " x "
        << scenes.front().height << (quick ? " (--quick)" : "") << ". Times: the median of at least " << policy.rounds
        << " frames and " << format("%.2f", policy.min_ms / 1000.0) << " s of frames per variant, timed in " << policy.rounds
        << " rounds through all the variants of a scene after one untimed frame each, on " << threads
        << " threads. Error: against a ground truth of " << kGroundTruthGrid * kGroundTruthGrid
        << " samples per pixel (docs/report.md).\n\n";
    out << "![rmse against time per frame](error_vs_time.png)\n\n";
    out << "## How to read it\n\n"
           "- **ms median** is the time to draw one frame (min and max beside it); **samples** the samples per pixel.\n"
           "- The **ground truth** is the same scene and camera converged: drawn at " << kGroundTruthGrid << " times the width and height "
           "(Phong per fragment, half-space, perspective-correct, trilinear forced) and each " << kGroundTruthGrid << " x "
        << kGroundTruthGrid << " block averaged, so its 64 samples sit at the centres of " << kGroundTruthGrid << " x " << kGroundTruthGrid
        << " strata of the pixel. Every variant, `default` included, is measured against it: `default` is aliased too.\n"
           "- **rmse** and **max** are in 8-bit steps (0..255) over R, G and B; **PSNR** = 20 log10(255 / rmse); **% > 2** is the "
           "share of pixels with a channel more than 2 steps off (a difference the eye can find side by side).\n"
           "- **front**: on the Pareto front of error against time, i.e. no other variant of the scene is both at least as fast and "
           "at least as accurate. A variant on the front is the cheapest way to reach its error; one off it is dominated (another "
           "is faster and better). In the figure each scene's front is its line: anything above and to the right of it is dominated.\n"
           "- **heat maps** (`heat/SCENE_VARIANT.png`) colour each pixel by its largest channel error e in 8-bit steps: colour = "
           "map(sqrt(min(e, 64) / 64)), a map whose lightness rises evenly (OKLab) from near black (0) through violet, red and "
           "orange to pale yellow (64 steps and more); `heat_scale.png` is the map from 0 (left) to 64 (right). e = 2 is at 18% "
           "of the way, e = 16 half way.\n\n";
    for (const SceneSummary& s : scenes) {
        out << "## " << s.name << "\n\n" << s.description << ". " << s.width << " x " << s.height << ", " << s.triangles
            << " triangles; ground truth " << s.width * s.grid << " x " << s.height * s.grid << " samples in " << format("%.0f", s.truth_ms)
            << " ms ([image](truth/" << s.name << ".png)).\n\n";
        out << "| variant | change | samples | ms median | ms min | ms max | rmse | PSNR dB | max | % > 2 | front | heat map |\n"
               "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|:---:|---|\n";
        for (const ReportRow& r : rows) {
            if (r.scene != s.name) continue;
            const std::string heat = r.scene + "_" + r.variant->name + ".png";
            out << "| " << r.variant->name << " | " << r.variant->change << " | " << format("%g", r.variant->samples) << " | "
                << format("%.2f", r.times.median) << " | " << format("%.2f", r.times.min) << " | " << format("%.2f", r.times.max) << " | "
                << format("%.3f", r.error.rmse) << " | " << format("%.2f", r.error.psnr_db) << " | " << format("%.1f", r.error.max_abs)
                << " | " << format("%.2f", r.error.pct_over_2) << " | " << (r.on_front ? "yes" : "") << " | [heat](heat/" << heat
                << ") |\n";
        }
        out << "\n";
    }
    out << depth_precision_text(depth_precision);
    return out.str();
}

void write_text(const fs::path& path, const std::string& text) { write_file_atomically(path, text.data(), text.size()); }

Rgb8Image rounded_to_bytes(const StepImage& image) {
    Rgb8Image out{image.width(), image.height(), std::vector<std::uint8_t>(3 * image.size())};
    for (std::size_t i = 0; i < image.size(); ++i) {
        const glm::vec3 c = image.data()[i] / 255.0f;
        out.rgb[3 * i] = raster::to_byte(c.r);
        out.rgb[3 * i + 1] = raster::to_byte(c.g);
        out.rgb[3 * i + 2] = raster::to_byte(c.b);
    }
    return out;
}

}  // namespace

int run_report(int argc, const char* const* argv) {
    std::string out_dir = "rendu-report";
    bool quick = false, quiet = false;
    std::string size_text;
    std::vector<std::string> inputs, data;
    CLI::App cli(kReportDescription, "rendu report");
    cli.add_option("scene", inputs, "Scenes to measure (.json, .obj, .gltf, .glb) instead of the built-in five")->check(CLI::ExistingFile);
    cli.add_option("--out", out_dir, "Output folder (created; default rendu-report)");
    cli.add_flag("--quick", quick, "320 x 240, 3 frames and 0.05 s per variant: under a minute on two cores");
    cli.add_option("--size", size_text, "Image size WxH, 8x8 to 1280x1280 (default 640x480; --quick 320x240)");
    cli.add_option("--data", data, "Folder where a scene's relative file paths are looked up when they are not beside it (repeatable)")
        ->check(CLI::ExistingDirectory)->take_all()->allow_extra_args(false);
    cli.add_flag("-q,--quiet", quiet, "No progress on stderr");
    if (!parse_subcommand(cli, argc, argv)) return 0;
    if (out_dir.empty()) throw UsageError("--out: expected a folder, got ''");
    auto [width, height] = quick ? std::pair{320, 240} : std::pair{640, 480};
    if (!size_text.empty()) {
        std::tie(width, height) = parse_size(size_text);
        constexpr int kMinSide = 8, kMaxSide = 1280;
        if (width < kMinSide || height < kMinSide || width > kMaxSide || height > kMaxSide)
            throw UsageError("--size: " + size_text + " outside 8x8..1280x1280 (the ground truth has 64 times its pixels)");
    }
    TimingPolicy policy;
    if (quick) policy = {3, 50.0, 30};

    // Everything that can be wrong with the arguments shows before the first file is written.
    std::vector<ReportScene> scenes = load_report_scenes(inputs, data, quiet);
    const fs::path out(out_dir);
    require_plot_device(out / "error_vs_time.png");
    make_folder(out);
    make_folder(out / "heat");
    make_folder(out / "truth");

    const std::vector<ReportVariant>& variants = report_variants();
    // Per scene: the ground truth, each variant's first frame (measured, its heat map written), each variant's rounds.
    const int steps_per_scene = 1 + static_cast<int>(variants.size()) * (1 + policy.rounds);
    ReportProgress progress(static_cast<int>(scenes.size()) * steps_per_scene, !quiet);
    std::vector<ReportRow> rows;
    std::vector<SceneSummary> summaries;
    ErrorTimePlot plot;
    for (const ReportVariant& v : variants) plot.variants.push_back(v.name);
    for (ReportScene& rs : scenes) {
        Scene& scene = rs.scene;
        scene.width = width;
        scene.height = height;
        const RenderSettings reference = reference_settings(scene.settings);
        const CameraSettings camera = reference_camera(scene.camera);
        SceneSummary summary{rs.name, rs.description, width, height, kGroundTruthGrid, 0, 0.0};
        for (const Mesh& m : scene.model.meshes) summary.triangles += m.triangles.size();

        progress.starting(rs.name, "ground truth", true);
        const ConvergedImage truth = render_converged(scene, camera, reference, width, height);
        summary.truth_ms = truth.ms;
        write_image(out / "truth" / (rs.name + ".png"), rounded_to_bytes(truth.color));
        progress.finished_step();

        // The first frame of each variant, untimed, warms it (textures and mipmaps built, memory touched) and is the
        // image measured: every frame of a variant is the same.
        const std::size_t first_row = rows.size();
        std::vector<VariantRun> runs(variants.size());
        for (std::size_t i = 0; i < variants.size(); ++i) {
            const ReportVariant& v = variants[i];
            progress.starting(rs.name, v.name);
            VariantRun& run = runs[i];
            run.variant = &v;
            run.settings = reference;
            run.camera = camera;
            v.apply(run.settings, run.camera);
            run.frame.resize(std::max(1, width / v.downscale), std::max(1, height / v.downscale));
            render_frame(scene, run.camera, run.settings, run.frame, true);
            ReportRow row;
            row.scene = rs.name;
            row.variant = &v;
            row.width = run.frame.width();
            row.height = run.frame.height();
            const raster::Image<raster::Rgba8> image = v.downscale > 1 ? upscale_bilinear(run.frame.color, width, height) : run.frame.color;
            row.error = measure_error(image, truth.color);
            write_image(out / "heat" / (rs.name + "_" + v.name + ".png"), heat_map(error_per_pixel(image, truth.color)));
            rows.push_back(row);
            progress.finished_step();
        }
        for (int round = 0; round < policy.rounds; ++round)
            for (VariantRun& run : runs) {
                progress.starting(rs.name, run.variant->name + ", timing round " + std::to_string(round + 1) + "/" + std::to_string(policy.rounds));
                time_round(scene, run, policy);
                progress.finished_step();
            }
        std::vector<double> ms, rmse;
        for (std::size_t i = 0; i < runs.size(); ++i) {
            ReportRow& row = rows[first_row + i];
            row.times = summarize(std::move(runs[i].ms));
            ms.push_back(row.times.median);
            rmse.push_back(row.error.rmse);
        }
        runs.clear();
        const std::vector<bool> front = pareto_front(ms, rmse);
        ErrorTimeScene points{rs.name, {}};
        for (std::size_t i = first_row; i < rows.size(); ++i) {
            rows[i].on_front = front[i - first_row];
            points.points.push_back({static_cast<int>(i - first_row), rows[i].times.median, rows[i].error.rmse, rows[i].on_front});
        }
        plot.scenes.push_back(std::move(points));
        summaries.push_back(summary);
        scene.model = Model{};  // the next scene's ground truth needs the memory more
    }

    const int threads = RenderSettings{}.thread_count();
    plot.title = "rendu: image error against time per frame, " + std::to_string(width) + " x " + std::to_string(height) + ", " +
                 std::to_string(threads) + " threads";
    write_image(out / "heat_scale.png", heat_scale_bar(512, 32));
    plot_error_vs_time(out / "error_vs_time.png", plot);
    write_text(out / "report.csv", csv_text(rows, summaries));
    progress.starting("depth precision", "quads at 8 ranges", true);
    const std::vector<DepthPrecisionRow> depth_precision = measure_depth_precision(depth_precision_cases());
    write_text(out / "report.md", markdown_text(rows, summaries, policy, threads, quick, depth_precision));
    progress.finished("wrote " + (out / "report.md").string() + ", report.csv, error_vs_time.png and " + std::to_string(rows.size()) +
                      " heat maps");
    return 0;
}

}  // namespace app
