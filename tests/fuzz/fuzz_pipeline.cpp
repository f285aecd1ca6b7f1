// Random triangles at raster::draw, with random settings: the shader (a fragment counter, or colours and uvs as
// varyings), culling, rasterizer, polygon mode, depth test and mode, interpolation, thread count, samples per pixel
// and frame size. The bytes choose two kinds of draws:
// - free: clip coordinates from a table of hard values (0, -0, denormals, ±tiny, ±huge, ±FLT_MAX, NaN, ±Inf, w <= 0)
//   or small numbers, and indices that may be out of range;
// - closed: a star-shaped sphere (a closed mesh, any vertex positions) inside the clip volume, drawn with no culling
//   and no depth test, counting fragments: a closed surface covers every sample an even number of times, so an odd
//   count is a crack or a double hit in the fill rule.
// After each draw: no NaN or Inf in any depth buffer, depth within [0, 1] (stored negated for reversed-Z), the draw's
// counters add up, and nothing is drawn outside the projected vertices' bounds when every vertex is in front of the
// eye (w > 0). Memory outside the frame is the sanitizers' to watch.
#include "raster/draw.h"
#include "tests/fuzz/fuzz_shaders.h"
#include "raster/multisample.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace {

using fuzzing::ColorShader;
using fuzzing::CountShader;

[[noreturn]] void finding(const char* what, long a = 0, long b = 0) {
    std::fprintf(stderr, "fuzz_pipeline: %s (%ld, %ld)\n", what, a, b);
    std::abort();
}

// The input, read byte by byte; past its end every read is 0.
class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
    int below(int n) { return next() % n; }
    float unit() { return static_cast<float>(next()) / 255.0f; }
    // A coordinate: a hard value one time in four, otherwise a small one in [-4, 4).
    float coordinate() {
        static constexpr float kHard[] = {0.0f, -0.0f, 1e-45f, -1e-45f, 1e-38f, -1e-30f, 1e-7f, 1.0f, -1.0f, 1e7f, -1e20f,
                                          1e30f, -1e38f, std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                                          std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                          -std::numeric_limits<float>::infinity()};
        const std::uint8_t b = next();
        if (b < 64) return kHard[b % (sizeof kHard / sizeof kHard[0])];
        return static_cast<float>(static_cast<std::int8_t>(next())) / 32.0f;
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

struct Draw {
    std::vector<glm::vec4> clip;
    std::vector<glm::vec3> colors;
    std::vector<glm::uvec3> triangles;
    bool closed = false;
};

Draw free_draw(Bytes& in) {
    Draw d;
    const int vertices = 3 + in.below(62);
    for (int i = 0; i < vertices; ++i) {
        const float x = in.coordinate(), y = in.coordinate(), z = in.coordinate();
        const float w = in.next() < 200 ? 0.25f + 4.0f * in.unit() : in.coordinate();
        d.clip.push_back({x, y, z, w});
        d.colors.push_back({in.unit(), in.unit(), in.unit()});
    }
    const int triangles = 1 + in.below(128);
    for (int t = 0; t < triangles; ++t) {
        // Now and then an index past the end, which the pipeline must skip.
        const auto index = [&] { return static_cast<unsigned>(in.below(vertices + 2)); };
        d.triangles.push_back({index(), index(), index()});
    }
    return d;
}

// A UV sphere with a radius per vertex (star-shaped, so closed), placed inside the clip volume with a w per vertex.
Draw closed_draw(Bytes& in, raster::DepthMode depth_mode) {
    Draw d;
    d.closed = true;
    const int stacks = 2 + in.below(6), slices = 3 + in.below(8);
    const glm::vec3 centre{in.unit() - 0.5f, in.unit() - 0.5f, 0.0f};
    const float size = 0.1f + 1.2f * in.unit();
    const auto add = [&](glm::vec3 p) {
        const glm::vec3 ndc = centre + size * (0.3f + 0.7f * in.unit()) * p;
        const float z = std::clamp(ndc.z * 0.5f, -0.9f, 0.9f);
        const float depth = depth_mode == raster::DepthMode::Reversed ? 0.5f + 0.5f * z : z;  // inside [0, 1] or [-1, 1]
        const float w = 0.5f + 3.0f * in.unit();
        d.clip.push_back({ndc.x * w, ndc.y * w, depth * w, w});
        d.colors.push_back(glm::vec3(0.5f));
        return static_cast<unsigned>(d.clip.size() - 1);
    };
    const unsigned top = add({0, 1, 0});
    std::vector<unsigned> ring;
    for (int i = 1; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const float phi = 3.14159265f * i / stacks, theta = 6.2831853f * j / slices;
            ring.push_back(add({std::sin(phi) * std::sin(theta), std::cos(phi), std::sin(phi) * std::cos(theta)}));
        }
    const unsigned bottom = add({0, -1, 0});
    const auto at = [&](int i, int j) { return ring[static_cast<std::size_t>((i - 1) * slices + (j % slices))]; };
    for (int j = 0; j < slices; ++j) {
        d.triangles.push_back({top, at(1, j), at(1, j + 1)});
        for (int i = 1; i + 1 < stacks; ++i) {
            d.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            d.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
        d.triangles.push_back({at(stacks - 1, j), bottom, at(stacks - 1, j + 1)});
    }
    return d;
}

void check_depth(const raster::Framebuffer& fb) {
    for (const float d : std::span(fb.depth.data(), fb.depth.size()))
        if (!std::isfinite(d) || std::abs(d) > 1.0f) finding("depth not finite or outside [-1, 1]");
}

// Pixels [x0, x1) x [y0, y1) may be drawn (window coordinates, y down); none outside them.
struct Bounds {
    int x0, y0, x1, y1;
};

std::optional<Bounds> projected_bounds(const Draw& d, int width, int height) {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const glm::uvec3& t : d.triangles)
        for (int k = 0; k < 3; ++k) {
            if (t[k] >= d.clip.size()) continue;
            const glm::vec4 c = d.clip[t[k]];
            if (!(c.w > 1e-20f) || !std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || !std::isfinite(c.w)) return std::nullopt;
            const float x = (c.x / c.w + 1.0f) * 0.5f * static_cast<float>(width);
            const float y = (1.0f - c.y / c.w) * 0.5f * static_cast<float>(height);
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    const auto clamp = [](float v, int hi) { return static_cast<int>(std::clamp(v, -1.0f, static_cast<float>(hi) + 1.0f)); };
    return Bounds{clamp(std::floor(x0) - 1.0f, width), clamp(std::floor(y0) - 1.0f, height), clamp(std::ceil(x1) + 2.0f, width),
                  clamp(std::ceil(y1) + 2.0f, height)};
}

void check_outside(const raster::Framebuffer& fb, const Bounds& b, raster::Rgba8 background) {
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x)
            if ((x < b.x0 || x >= b.x1 || y < b.y0 || y >= b.y1) && !(fb.color(x, y) == background)) finding("drawn outside the projected bounds at", x, y);
}

void check_even(const raster::Framebuffer& fb) {
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x)
            if (fb.color(x, y).r % 2 != 0) finding("a closed mesh covers a sample an odd number of times at", x, y);
}

template <class Shader>
void run(const Shader& shader, const Draw& d, const raster::DrawState& state, int width, int height, int samples, bool sample_shading) {
    raster::Framebuffer fb(width, height);
    const raster::Color background{0.0f, 0.0f, 0.0f};
    fb.clear(background, state.threads, state.depth_mode);
    const raster::Rgba8 cleared = fb.color(0, 0);
    raster::DrawStats stats;
    raster::MultisampleFramebuffer multisampled;
    if (samples > 1) {
        multisampled.resize(width, height, samples);
        multisampled.load(fb, state.threads);
        stats = raster::draw(shader, static_cast<std::uint32_t>(d.clip.size()), d.triangles, state, multisampled.target(sample_shading));
        multisampled.resolve(fb, state.threads);
    } else {
        stats = raster::draw(shader, static_cast<std::uint32_t>(d.clip.size()), d.triangles, state, fb);
    }
    if (stats.triangles_in != d.triangles.size()) finding("triangles_in is not the number of triangles", static_cast<long>(stats.triangles_in));
    if (stats.triangles_culled + stats.triangles_drawn > stats.triangles_in) finding("culled + drawn exceed the triangles drawn");
    check_depth(fb);
    for (int s = 0; s < multisampled.samples(); ++s) check_depth(multisampled.plane(s));
    if (const std::optional<Bounds> b = projected_bounds(d, width, height)) check_outside(fb, *b, cleared);
    if (d.closed && state.rasterizer == raster::Rasterizer::Halfspace) {
        if (samples > 1)
            for (int s = 0; s < samples; ++s) check_even(multisampled.plane(s));
        else
            check_even(fb);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    const std::uint8_t flags = in.next();
    raster::DrawState state;
    state.threads = 1 + in.below(5);
    state.rasterizer = (flags & 1) ? raster::Rasterizer::Scanline : raster::Rasterizer::Halfspace;
    state.depth_mode = (flags & 2) ? raster::DepthMode::Reversed : raster::DepthMode::Standard;
    const int width = 1 + in.below(200), height = 1 + in.below(200);
    static constexpr int kSamples[] = {1, 1, 1, 2, 4, 8, 16};
    int samples = kSamples[in.below(7)];
    if (state.rasterizer == raster::Rasterizer::Scanline) samples = 1;  // one sample per pixel only
    const bool sample_shading = flags & 4;
    if (flags & 8) {
        const Draw d = closed_draw(in, state.depth_mode);
        state.cull = raster::Cull::None;
        state.depth_test = false;
        state.perspective_correct = flags & 16;
        run(CountShader{d.clip}, d, state, width, height, samples, sample_shading);
        return 0;
    }
    state.cull = (flags & 16) ? raster::Cull::Back : raster::Cull::None;
    state.depth_test = !(flags & 32);
    state.perspective_correct = !(flags & 64);
    static constexpr raster::PolygonMode kModes[] = {raster::PolygonMode::Fill, raster::PolygonMode::Line, raster::PolygonMode::FillAndLine};
    state.polygon_mode = kModes[in.below(3)];
    const Draw d = free_draw(in);
    if (flags & 128) run(CountShader{d.clip}, d, state, width, height, samples, sample_shading);
    else run(ColorShader{d.clip, d.colors}, d, state, width, height, samples, sample_shading);
    return 0;
}
