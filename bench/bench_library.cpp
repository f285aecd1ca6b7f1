// rendu::render, the library's call (include/rendu/rendu.h), on the built-in scene at 640x480 and 1920x1080: the C++
// side of bench/bench_python.py, which times the Python module's same call against it.
#include <rendu/rendu.h>

#include <benchmark/benchmark.h>

#include <chrono>

namespace {

void bm_library_render(benchmark::State& state) {
    const rendu::Scene scene = rendu::Scene::built_in();
    rendu::RenderOptions options;
    options.width = static_cast<int>(state.range(0));
    options.height = static_cast<int>(state.range(1));
    options.aovs = {"depth"};
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        rendu::Frame frame = rendu::render(scene, options);
        const auto t1 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(frame.color.data());
        state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
    }
}

}  // namespace

BENCHMARK(bm_library_render)->Args({640, 480})->Args({1920, 1080})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
