// The fragment stage's arithmetic alone, at each lane width and instruction set: Phong per fragment (the shader the
// fill-bound frames spend their time in) over the varyings of a lit sphere, from interpolated inputs in memory to
// RGBA8 words in memory. It answers whether 16 lanes on AVX-512 shade a fragment for less than 8 lanes on AVX2, before
// the back end is widened to them: every copy here is the same source (PhongShader::shade<F>), flattened for its
// target as the back end's copies are (raster/draw_job.h), and each must write the same bytes as the baseline copy.
#include "raster/color.h"
#include "raster/isa.h"
#include "shaders_cpu/phong.h"

#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using Phong = shaders::PhongShader<shaders::Albedo::Uniform>;
constexpr int kSide = 256;  // fragments: a kSide x kSide grid over the sphere's disc

// The varyings a 256 x 256 view of a unit sphere at (0, 0, -3) interpolates, as structures of arrays: about a fifth of
// them in the highlight, the rest with a specular power that underflows, as on the fill frames.
struct Fragments {
    std::vector<float> nx, ny, nz, px, py, pz;
    std::size_t count() const { return nx.size(); }
    Fragments() {
        for (int j = 0; j < kSide; ++j)
            for (int i = 0; i < kSide; ++i) {
                const float u = (static_cast<float>(i) + 0.5f) / kSide * 2.0f - 1.0f, v = (static_cast<float>(j) + 0.5f) / kSide * 2.0f - 1.0f;
                const float r2 = u * u + v * v;
                const glm::vec3 n = r2 < 1.0f ? glm::vec3(u, v, std::sqrt(1.0f - r2)) : glm::normalize(glm::vec3(u, v, 0.05f));
                const glm::vec3 p = glm::vec3(0.0f, 0.0f, -3.0f) + n;
                nx.push_back(n.x), ny.push_back(n.y), nz.push_back(n.z);
                px.push_back(p.x), py.push_back(p.y), pz.push_back(p.z);
            }
    }
};

const Fragments& fragments() {
    static const Fragments f;
    return f;
}

Phong make_shader() {
    Phong s;
    s.lighting.light.position_view = {2.0f, 3.0f, 1.0f};
    s.lighting.material.shininess = 64.0f;
    return s;
}

template <class F>
F load_lanes(const float* p) {
    F v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// Each fragment's colour, W at a time: load the varyings, shade, round to bytes, store.
template <class F>
void shade_all(const Phong& s, const Fragments& in, std::uint32_t* out) {
    constexpr int W = raster::kWidthOf<F>;
    for (std::size_t i = 0; i + W <= in.count(); i += W) {
        Phong::VaryingsOf<F> v;
        v.normal_view = {load_lanes<F>(&in.nx[i]), load_lanes<F>(&in.ny[i]), load_lanes<F>(&in.nz[i])};
        v.pos_view = {load_lanes<F>(&in.px[i]), load_lanes<F>(&in.py[i]), load_lanes<F>(&in.pz[i])};
        const auto words = raster::to_rgba8_words(s.shade<F>(v, raster::FragmentOf<F>{F{} + 0.5f, true}));
        std::memcpy(out + i, &words, sizeof words);
    }
}

void shade_baseline8(const Phong& s, const Fragments& in, std::uint32_t* out) { shade_all<raster::Float8>(s, in, out); }
RENDU_FLATTEN __attribute__((target("avx2,fma"))) void shade_avx2_8(const Phong& s, const Fragments& in, std::uint32_t* out) {
    shade_all<raster::Float8>(s, in, out);
}
// prefer-vector-width=512: GCC's own vectorising (the lane-by-lane square root) may then use whole 512-bit registers.
#define RENDU_AVX512 "avx2,fma,avx512f,avx512vl,avx512bw,avx512dq"
RENDU_FLATTEN __attribute__((target(RENDU_AVX512))) void shade_avx512_8(const Phong& s, const Fragments& in, std::uint32_t* out) {
    shade_all<raster::Float8>(s, in, out);
}
RENDU_FLATTEN __attribute__((target(RENDU_AVX512))) void shade_avx512_16(const Phong& s, const Fragments& in, std::uint32_t* out) {
    shade_all<raster::Float16>(s, in, out);
}

using Kernel = void (*)(const Phong&, const Fragments&, std::uint32_t*);

bool supported(bool avx2, bool avx512) {
    __builtin_cpu_init();
    if (avx2 && !(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))) return false;
    return !avx512 || (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
                       __builtin_cpu_supports("avx512dq"));
}

void bm_shade(benchmark::State& state, Kernel kernel, bool avx2, bool avx512) {
    if (!supported(avx2, avx512)) {
        state.SkipWithError("the processor lacks this instruction set");
        return;
    }
    const Phong shader = make_shader();
    const Fragments& in = fragments();
    std::vector<std::uint32_t> expected(in.count()), out(in.count());
    shade_baseline8(shader, in, expected.data());
    kernel(shader, in, out.data());
    if (out != expected) {
        state.SkipWithError("this copy's bytes differ from the baseline copy's");
        return;
    }
    for (auto _ : state) {
        kernel(shader, in, out.data());
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.counters["time_per_fragment"] =
        benchmark::Counter(static_cast<double>(in.count()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(bm_shade, phong/lanes:8/baseline, shade_baseline8, false, false);
BENCHMARK_CAPTURE(bm_shade, phong/lanes:8/avx2, shade_avx2_8, true, false);
BENCHMARK_CAPTURE(bm_shade, phong/lanes:8/avx512, shade_avx512_8, true, true);
BENCHMARK_CAPTURE(bm_shade, phong/lanes:16/avx512, shade_avx512_16, true, true);

}  // namespace

BENCHMARK_MAIN();
