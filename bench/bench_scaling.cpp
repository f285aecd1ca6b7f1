// How rendu's frame time grows with the work: raster::draw with the Phong shader on 1 and 2 threads, (a) against the
// triangle count (UV spheres of 5k to 5M triangles at 1024x1024) and (b) against the pixel count (one 20k-triangle
// sphere at 256x256 to 4096x4096), plus the first frame at 8192x8192 in a fresh framebuffer against a steady-state
// one. scripts/bench_scaling_plot.py fits time = c * n^k to each series; docs/benchmarks.md says how to read it.
#include "app/scene/camera.h"
#include "app/scene/procedural_meshes.h"
#include "raster/draw.h"
#include "raster/isa.h"
#include "shaders_cpu/phong.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace {

using Clock = std::chrono::steady_clock;
using Phong = shaders::PhongShader<shaders::Albedo::Uniform>;

double seconds_between(Clock::time_point t0, Clock::time_point t1) { return std::chrono::duration<double>(t1 - t0).count(); }

// [SECTION] Meshes and camera.

// make_uv_sphere(stacks, slices) has 2 * slices * (stacks - 1) triangles (a fan at each pole, quads between):
// stacks - 1 = 40 * 2^i and slices = 64 * 2^i give 5,120 * 4^i, from 5,120 to 5,242,880 (641 x 1024 is
// bench_vs_llvmpipe's sphere1310k).
struct SphereSize {
    int stacks, slices;
    long long triangles() const { return 2LL * slices * (stacks - 1); }
};
constexpr SphereSize kTriangleSeries[] = {{41, 64}, {81, 128}, {161, 256}, {321, 512}, {641, 1024}, {1281, 2048}};
constexpr SphereSize kPixelSeriesSphere{81, 128};  // 20,480 triangles, for the pixel series and cold against warm
constexpr int kTriangleSeriesSize = 1024;
constexpr int kPixelSeriesSizes[] = {256, 512, 1024, 2048, 4096};
constexpr int kColdSize = 8192;

// Built on first use (the 5M-triangle sphere takes a while and 170 MB) and kept for the process.
const app::Mesh& sphere(SphereSize size) {
    static std::mutex mutex;
    static std::map<std::pair<int, int>, app::Mesh> cache;
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find({size.stacks, size.slices});
    if (it == cache.end()) it = cache.emplace(std::make_pair(size.stacks, size.slices), app::make_uv_sphere(size.stacks, size.slices, 1.0f)).first;
    return it->second;
}

// One camera for every case: the unit sphere from distance 2.1 with a 60 degree field of view in a square image
// spans 94% of its width and height and covers 69% of its pixels; back faces are culled and the sphere is convex,
// so every fragment shaded is a visible pixel.
Phong shader_of(const app::Mesh& mesh, int width, int height) {
    app::CameraSettings camera;
    camera.azimuth_deg = 15.0f;
    camera.elevation_deg = 20.0f;
    camera.distance = 2.1f;
    camera.fov_deg = 60.0f;
    Phong s;
    s.mesh = raster::MeshView{mesh.positions, mesh.normals, mesh.colors, mesh.uvs, mesh.triangles};
    s.transforms = shaders::Transforms::make(app::view_from_world(camera),
                                             app::clip_from_view(camera, static_cast<float>(width) / static_cast<float>(height)));
    return s;  // white albedo, default lighting: a white headlight, Ka 0.2, Kd 0.8, Ks 0.6, es 128
}

raster::DrawState draw_state_of(int threads) {
    raster::DrawState state;
    state.threads = threads;
    state.rasterizer = raster::Rasterizer::Halfspace;
    state.cull = raster::Cull::Back;
    return state;
}

// [SECTION] Time against triangles and against pixels.

// Manual time is raster::draw alone (the clear before each frame is outside it), wall-clock.
void bm_draw(benchmark::State& state, SphereSize size, int width, int height, int threads) {
    const app::Mesh& mesh = sphere(size);
    const Phong shader = shader_of(mesh, width, height);
    const raster::DrawState draw_state = draw_state_of(threads);
    raster::Framebuffer fb(width, height);
    const auto vertex_count = static_cast<std::uint32_t>(mesh.positions.size());
    double seconds = 0.0;
    unsigned long long fragments = 0, drawn = 0;
    for (auto _ : state) {
        fb.clear(raster::Color(0.0f));
        const auto t0 = Clock::now();
        const raster::DrawStats stats = raster::draw(shader, vertex_count, mesh.triangles, draw_state, fb);
        const auto t1 = Clock::now();
        benchmark::DoNotOptimize(fb.color.data());
        const double s = seconds_between(t0, t1);
        state.SetIterationTime(s);
        seconds += s;
        fragments += stats.fragments_shaded;
        drawn = stats.triangles_drawn;
    }
    const double iterations = static_cast<double>(state.iterations());
    const double triangles = static_cast<double>(mesh.triangles.size());
    const double pixels = static_cast<double>(width) * static_cast<double>(height);
    state.counters["ms_per_frame"] = seconds * 1e3 / iterations;
    state.counters["ns_per_triangle"] = seconds * 1e9 / iterations / triangles;  // per triangle submitted
    state.counters["ns_per_pixel"] = seconds * 1e9 / iterations / pixels;        // per pixel of the image
    state.counters["triangles"] = triangles;
    state.counters["triangles_drawn"] = static_cast<double>(drawn);  // after back-face culling
    state.counters["pixels"] = pixels;
    state.counters["fragments"] = static_cast<double>(fragments) / iterations;
    state.counters["threads"] = threads;
}

// [SECTION] Cold against warm.

// Each iteration: a fresh Framebuffer(8192, 8192) (512 MB of colour and depth), then clear + draw: the cold frame,
// allocation included; then two more clear + draw in the same framebuffer, the second timed: the warm frame.
void bm_cold_warm(benchmark::State& state, SphereSize size, int threads) {
    const app::Mesh& mesh = sphere(size);
    const Phong shader = shader_of(mesh, kColdSize, kColdSize);
    const raster::DrawState draw_state = draw_state_of(threads);
    const auto vertex_count = static_cast<std::uint32_t>(mesh.positions.size());
    double alloc_s = 0.0, cold_draw_s = 0.0, cold_s = 0.0, warm_draw_s = 0.0, warm_s = 0.0;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        raster::Framebuffer fb(kColdSize, kColdSize);
        const auto t1 = Clock::now();
        fb.clear(raster::Color(0.0f));
        const auto t2 = Clock::now();
        raster::draw(shader, vertex_count, mesh.triangles, draw_state, fb);
        const auto t3 = Clock::now();
        benchmark::DoNotOptimize(fb.color.data());
        const double cold = seconds_between(t0, t3);
        state.SetIterationTime(cold);
        alloc_s += seconds_between(t0, t1);
        cold_draw_s += seconds_between(t2, t3);
        cold_s += cold;

        state.PauseTiming();
        for (int frame = 0; frame < 2; ++frame) {
            const auto w0 = Clock::now();
            fb.clear(raster::Color(0.0f));
            const auto w1 = Clock::now();
            raster::draw(shader, vertex_count, mesh.triangles, draw_state, fb);
            const auto w2 = Clock::now();
            benchmark::DoNotOptimize(fb.color.data());
            if (frame == 1) {
                warm_draw_s += seconds_between(w1, w2);
                warm_s += seconds_between(w0, w2);
            }
        }
        state.ResumeTiming();
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["cold_ms"] = cold_s * 1e3 / n;            // Framebuffer(8192, 8192) + clear + draw
    state.counters["warm_ms"] = warm_s * 1e3 / n;            // clear + draw, third frame in the same framebuffer
    state.counters["cold_over_warm"] = cold_s / warm_s;
    state.counters["alloc_ms"] = alloc_s * 1e3 / n;          // the Framebuffer constructor alone
    state.counters["cold_draw_ms"] = cold_draw_s * 1e3 / n;  // raster::draw alone, first frame
    state.counters["warm_draw_ms"] = warm_draw_s * 1e3 / n;  // raster::draw alone, third frame
    state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
    state.counters["pixels"] = static_cast<double>(kColdSize) * kColdSize;
    state.counters["threads"] = threads;
}

std::string size_name(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

int main(int argc, char** argv) {
    for (const int threads : {1, 2}) {
        for (const SphereSize size : kTriangleSeries) {
            const std::string name = "scaling/triangles/" + std::to_string(size.triangles()) + "/" +
                                     size_name(kTriangleSeriesSize, kTriangleSeriesSize) + "/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
                bm_draw(st, size, kTriangleSeriesSize, kTriangleSeriesSize, threads);
            })->UseManualTime()->Unit(benchmark::kMillisecond);
        }
        for (const int side : kPixelSeriesSizes) {
            const std::string name = "scaling/pixels/" + size_name(side, side) + "/triangles:" +
                                     std::to_string(kPixelSeriesSphere.triangles()) + "/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { bm_draw(st, kPixelSeriesSphere, side, side, threads); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
    }
    // One iteration per run (about three frames of 46M fragments); repetitions give more.
    const std::string cold = "scaling/cold_warm/" + size_name(kColdSize, kColdSize) + "/triangles:" +
                             std::to_string(kPixelSeriesSphere.triangles()) + "/threads:2";
    benchmark::RegisterBenchmark(cold.c_str(), [](benchmark::State& st) { bm_cold_warm(st, kPixelSeriesSphere, 2); })
        ->UseManualTime()
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
    benchmark::AddCustomContext("hardware_concurrency", std::to_string(std::thread::hardware_concurrency()));
    benchmark::AddCustomContext("rendu_isa", raster::isa_name(raster::active_isa()));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
