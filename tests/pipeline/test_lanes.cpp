// The 8-lane fragment stage against the scalar one: each shader's shade<Float8> gives, lane by lane, the very bits its
// fragment() gives for that lane alone, and so do the lane helpers (colour bytes, specular power, normalisation).
#include "shaders_cpu/debug_views.h"
#include "shaders_cpu/flat.h"
#include "shaders_cpu/gouraud.h"
#include "shaders_cpu/phong.h"
#include "shaders_cpu/textured.h"
#include "shaders_cpu/unlit.h"
#include "raster/color.h"
#include "raster/front_end.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace {

using raster::Float8;
using raster::kLanes;

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

TEST(Lanes, ColourBytesAsTheScalarRounding) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> any(-0.5f, 1.5f);
    std::vector<float> values = {0.0f, -0.0f, 1.0f, 0.999999f, 1.0000001f, std::nanf(""), std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(), 1e-30f, 0.5f / 255.0f, 1.5f / 255.0f, 254.5f / 255.0f,
                                 // denormals, the smallest normal, a NaN with its sign bit set, the largest float below 1
                                 // (255 c = 255 - 2^-16), and values whose 255 c overflows an int if converted unclamped
                                 std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(), 1e-40f,
                                 std::numeric_limits<float>::min(), -std::numeric_limits<float>::min(), -std::nanf(""),
                                 std::nextafter(1.0f, 0.0f), std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(), 1e7f};
    for (int k = 0; k < 255; ++k) values.push_back((k + 0.5f) / 255.0f);  // the rounding ties, and their neighbours
    for (int k = 0; k < 255; ++k) values.push_back(std::nextafter((k + 0.5f) / 255.0f, 0.0f));
    // Every c within 8 ulps of each tie of 255 c, so that the products fall on, just under and just over k + 0.5.
    for (int k = 0; k < 255; ++k) {
        float c = (k + 0.5f) / 255.0f;
        for (int step = 0; step < 8; ++step) c = std::nextafter(c, 0.0f);
        for (int step = 0; step < 17; ++step, c = std::nextafter(c, 1.0f)) values.push_back(c);
    }
    for (int k = 0; k < 20000; ++k) values.push_back(any(rng));
    while (values.size() % 16) values.push_back(0.25f);
    // At 8 lanes and at 16 (AVX-512's width), from the same source.
    const auto each_width = [&]<class F>(F) {
        constexpr int W = raster::kWidthOf<F>;
        for (std::size_t i = 0; i < values.size(); i += W) {
            F v;
            std::memcpy(&v, &values[i], sizeof v);
            const raster::IntOf<F> got = raster::to_byte(v);
            for (int l = 0; l < W; ++l) ASSERT_EQ(got[l], raster::to_byte(values[i + l])) << "c = " << values[i + l] << ", " << W << " lanes";
        }
    };
    each_width(Float8{});
    each_width(raster::Float16{});
}

TEST(Lanes, SpecularPowerAndNormalisationAsScalar) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> s01(-0.1f, 1.05f), coord(-3.0f, 3.0f);
    for (const float es : {0.0f, 1.0f, 8.0f, 128.0f, 1000.0f}) {
        for (int n = 0; n < 2000; ++n) {
            Float8 s;
            for (int l = 0; l < kLanes; ++l) s[l] = n == 0 && l == 0 ? 0.0f : s01(rng);
            if (n == 1) s[3] = std::nanf("");
            const Float8 p = shaders::specular_power(s, es);
            for (int l = 0; l < kLanes; ++l) ASSERT_EQ(bits(p[l]), bits(shaders::specular_power(s[l], es))) << s[l] << " ^ " << es;
        }
    }
    for (int n = 0; n < 2000; ++n) {
        raster::WideVec3<Float8> v;
        for (int l = 0; l < kLanes; ++l) {
            v.x[l] = coord(rng);
            v.y[l] = l == 2 ? 0.0f : coord(rng);
            v.z[l] = coord(rng);
        }
        if (n == 0) v.x[2] = v.z[2] = 0.0f;  // the zero vector stays zero
        const raster::WideVec3<Float8> a = shaders::safe_normalize(v), b = raster::normalize(v);
        for (int l = 0; l < kLanes; ++l) {
            const glm::vec3 one(v.x[l], v.y[l], v.z[l]);
            const glm::vec3 sa = shaders::safe_normalize(one);
            ASSERT_EQ(bits(a.x[l]), bits(sa.x));
            ASSERT_EQ(bits(a.y[l]), bits(sa.y));
            ASSERT_EQ(bits(a.z[l]), bits(sa.z));
            if (n > 0) {
                ASSERT_EQ(bits(b.y[l]), bits(glm::normalize(one).y));
            }
        }
    }
}

// Lane l of the result holds the floats of block[l]: scalar blocks side by side become one block of lanes.
template <class Wide, class V>
Wide to_lanes(const std::array<V, kLanes>& block) {
    constexpr int N = raster::kFloatCount<V>;
    Wide wide{};
    if constexpr (N > 0) {
        std::array<Float8, N> f;
        for (int l = 0; l < kLanes; ++l) {
            const auto fl = raster::to_floats(block[l]);
            for (int k = 0; k < N; ++k) f[k][l] = fl[k];
        }
        static_assert(sizeof wide == sizeof f);
        std::memcpy(&wide, f.data(), sizeof wide);
    }
    return wide;
}

// A derivative from 1e-5 to 10 per pixel, either sign: magnification to far minification.
float random_derivative(std::mt19937& rng) {
    const float magnitude = std::pow(10.0f, std::uniform_real_distribution<float>(-5.0f, 1.0f)(rng));
    return rng() % 2 ? magnitude : -magnitude;
}

// Random varyings in every lane, then each lane's colour from shade<Float8> against fragment() on that lane; random
// derivatives too, for a shader that asks for them.
template <class S, class Make>
void expect_lanes_match_scalar(const S& shader, Make&& make_lane, const typename raster::FaceOf<S>::type& face = {}) {
    using V = typename S::Varyings;
    using Wide = raster::LaneVaryings<S>;
    constexpr int N = raster::kFloatCount<V>;
    std::mt19937 rng(3);
    for (int n = 0; n < 500; ++n) {
        std::array<V, kLanes> lane, ddx, ddy;
        std::array<float, kLanes> depth;
        for (int l = 0; l < kLanes; ++l) {
            lane[l] = std::bit_cast<V>(make_lane(rng));  // the same fields, maybe another shader's type
            depth[l] = std::uniform_real_distribution<float>(0.0f, 1.0f)(rng);
            std::array<float, N> dx, dy;
            for (int k = 0; k < N; ++k) {
                dx[k] = random_derivative(rng);
                dy[k] = random_derivative(rng);
            }
            ddx[l] = raster::from_floats<V>(dx);
            ddy[l] = raster::from_floats<V>(dy);
        }
        const bool front = n % 3 != 0;
        const Wide wide = to_lanes<Wide>(lane);
        const raster::Derivatives<Wide> wide_d{to_lanes<Wide>(ddx), to_lanes<Wide>(ddy)};
        Float8 z;
        std::memcpy(&z, depth.data(), sizeof z);
        const raster::WideVec3<Float8> c = raster::shade_lanes(shader, wide, raster::FragmentOf<Float8>{z, front}, face, &wide_d);
        for (int l = 0; l < kLanes; ++l) {
            const raster::Derivatives<V> d{ddx[l], ddy[l]};
            const glm::vec3 want = raster::shade_fragment(shader, lane[l], raster::FragmentInput{0, 0, depth[l], front}, face, &d);
            ASSERT_EQ(bits(c.x[l]), bits(want.x)) << "lane " << l;
            ASSERT_EQ(bits(c.y[l]), bits(want.y)) << "lane " << l;
            ASSERT_EQ(bits(c.z[l]), bits(want.z)) << "lane " << l;
        }
    }
}

glm::vec3 random_vec3(std::mt19937& rng, float lo, float hi) {
    std::uniform_real_distribution<float> d(lo, hi);
    return {d(rng), d(rng), d(rng)};
}

TEST(Lanes, EveryLaneShaderGivesTheScalarBits) {
    using namespace shaders;
    static_assert(raster::LaneShader<PhongShader<Albedo::Uniform>>);
    static_assert(raster::LaneShader<UnlitShader<Albedo::Uniform>>);
    static_assert(raster::LaneShader<FlatShader<Albedo::Uniform>>);
    static_assert(!raster::LaneShader<OverdrawShader>);  // it counts, per fragment

    LightingUniforms lighting;
    lighting.light.position_view = {1.0f, 2.0f, 0.5f};
    lighting.material.shininess = 16.0f;  // a wide highlight: many lanes take the scalar power
    auto phong_lane = [](std::mt19937& rng) {
        PhongShader<Albedo::VertexColor>::Varyings v;
        v.normal_view = random_vec3(rng, -1.0f, 1.0f);
        v.pos_view = random_vec3(rng, -2.0f, 2.0f) - glm::vec3(0.0f, 0.0f, 3.0f);
        v.color = random_vec3(rng, 0.0f, 1.0f);
        return v;
    };
    PhongShader<Albedo::VertexColor> phong;
    phong.lighting = lighting;
    phong.two_sided = true;
    expect_lanes_match_scalar(phong, phong_lane);
    PhongShader<Albedo::VertexColor> blinn;
    blinn.specular = Specular::Blinn;
    blinn.lighting = lighting;
    expect_lanes_match_scalar(blinn, [&](std::mt19937& rng) {
        const auto p = phong_lane(rng);
        return PhongShader<Albedo::VertexColor>::Varyings{p.normal_view, p.pos_view, p.color};
    });
    PhongShader<Albedo::Uniform> plain;
    plain.base_color = {0.3f, 0.6f, 0.9f};
    plain.lighting = lighting;
    expect_lanes_match_scalar(plain, [&](std::mt19937& rng) {
        const auto p = phong_lane(rng);
        return PhongShader<Albedo::Uniform>::Varyings{p.normal_view, p.pos_view};
    });
    expect_lanes_match_scalar(GouraudShader<Albedo::Uniform>{},
                              [](std::mt19937& rng) { return GouraudShader<Albedo::Uniform>::Varyings{random_vec3(rng, -0.2f, 1.5f)}; });
    expect_lanes_match_scalar(UnlitShader<Albedo::VertexColor>{},
                              [](std::mt19937& rng) { return UnlitShader<Albedo::VertexColor>::Varyings{random_vec3(rng, 0.0f, 1.0f)}; });
    expect_lanes_match_scalar(NormalsShader{}, [](std::mt19937& rng) { return NormalsShader::Varyings{random_vec3(rng, -1.0f, 1.0f)}; });
    DepthShader depth;
    depth.distance = DepthShader::perspective_distance(0.1f, 100.0f);
    depth.lo = 0.5f;
    depth.hi = 20.0f;
    expect_lanes_match_scalar(depth, [](std::mt19937&) { return DepthShader::Varyings{}; });
    expect_lanes_match_scalar(FlatShader<Albedo::Uniform>{}, [](std::mt19937&) { return FlatShader<Albedo::Uniform>::Varyings{}; },
                              FlatShader<Albedo::Uniform>::Face{{0.1f, 0.7f, 0.3f}});
}

// Lane j of a lane vertex stage's output (LaneVertexShader), as vertex() gives it for that vertex: the reference the
// lane stages are held to.
template <class V, class L>
raster::VertexOut<V> vertex_of_lane(const raster::LaneVertexOut<L>& lanes, int j) {
    constexpr int N = raster::kFloatCount<V>;
    std::array<raster::Float8, N> lane_floats;
    std::memcpy(lane_floats.data(), &lanes.varyings, sizeof lane_floats);
    raster::FloatArray<V> f;
    for (int k = 0; k < N; ++k) f[k] = lane_floats[k][j];
    return {{lanes.pos_clip.x[j], lanes.pos_clip.y[j], lanes.pos_clip.z[j], lanes.pos_clip.w[j]}, raster::from_floats<V>(f)};
}

// The vertex stage in lanes (vertex_lanes) against vertex() on each vertex: the clip position and every varying, bit
// for bit, for a perspective and an orthographic camera, one- and two-sided, with degenerate normals among them.
template <class S>
void expect_vertex_lanes_match_scalar(const S& shader, std::size_t vertex_count) {
    using V = typename S::Varyings;
    for (std::uint32_t first = 0; first + kLanes <= vertex_count; first += kLanes) {
        const auto lanes = shader.vertex_lanes(first);
        for (int j = 0; j < kLanes; ++j) {
            const raster::VertexOut<V> want = shader.vertex(first + static_cast<std::uint32_t>(j));
            const raster::VertexOut<V> got = vertex_of_lane<V>(lanes, j);
            for (int c = 0; c < 4; ++c) ASSERT_EQ(bits(got.pos_clip[c]), bits(want.pos_clip[c])) << "vertex " << first + j << " clip " << c;
            const auto g = raster::to_floats(got.varyings), w = raster::to_floats(want.varyings);
            for (std::size_t k = 0; k < g.size(); ++k) ASSERT_EQ(bits(g[k]), bits(w[k])) << "vertex " << first + j << " varying " << k;
        }
    }
}

TEST(Lanes, TheVertexStageInLanesGivesTheScalarBits) {
    using namespace shaders;
    static_assert(raster::LaneVertexShader<PhongShader<Albedo::Uniform>>);
    static_assert(raster::LaneVertexShader<GouraudShader<Albedo::VertexColor>>);
    static_assert(!raster::LaneVertexShader<UnlitShader<Albedo::Uniform>>);  // its vertex stage stays scalar
    std::mt19937 rng(7);
    std::vector<glm::vec3> positions, normals, colors;
    for (int i = 0; i < 800; ++i) {
        positions.push_back(random_vec3(rng, -3.0f, 3.0f));
        normals.push_back(i % 97 == 0 ? glm::vec3(0.0f) : random_vec3(rng, -2.0f, 2.0f));  // a zero normal: safe_normalize's 0
        colors.push_back(random_vec3(rng, 0.0f, 1.0f));
    }
    const glm::mat4 view = glm::lookAt(glm::vec3(1.5f, 2.0f, 6.0f), glm::vec3(0.1f, -0.2f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)) *
                           glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0.3f, 1.0f, 0.2f)) * glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 2.5f, 0.4f));
    for (const glm::mat4& projection : {glm::perspective(0.9f, 1.3f, 0.1f, 50.0f), glm::ortho(-4.0f, 4.0f, -3.0f, 3.0f, 0.5f, 30.0f)}) {
        for (const bool two_sided : {false, true}) {
            LightingUniforms lighting;
            lighting.light.position_view = {1.0f, 2.0f, 0.5f};
            lighting.material.shininess = 16.0f;
            auto place = [&](auto& shader) {
                shader.mesh.positions = positions;
                shader.mesh.normals = normals;
                shader.mesh.colors = colors;
                shader.transforms = Transforms::make(view, projection);
                shader.base_color = {0.9f, 0.7f, 0.5f};
                shader.two_sided = two_sided;
                shader.lighting = lighting;
            };
            PhongShader<Albedo::Uniform> phong;
            PhongShader<Albedo::VertexColor> phong_colored;
            GouraudShader<Albedo::Uniform> gouraud;
            GouraudShader<Albedo::VertexColor> gouraud_colored;
            place(phong);
            place(phong_colored);
            place(gouraud);
            place(gouraud_colored);
            expect_vertex_lanes_match_scalar(phong, positions.size());
            expect_vertex_lanes_match_scalar(phong_colored, positions.size());
            expect_vertex_lanes_match_scalar(gouraud, positions.size());
            expect_vertex_lanes_match_scalar(gouraud_colored, positions.size());
        }
    }
}

// Coordinates that stress the wrap and the floor: integers and halves on texel edges, far repeats, signed zeros,
// tiny and huge values, NaN and infinities.
float random_coordinate(std::mt19937& rng) {
    switch (rng() % 8) {
        case 0: return static_cast<float>(static_cast<int>(rng() % 9) - 4) * 0.5f;
        case 1: return std::uniform_real_distribution<float>(-1e6f, 1e6f)(rng);
        case 2: {
            const float special[] = {0.0f, -0.0f, 1e-30f, -1e-30f, 1.0f - 1e-7f, -1e-8f, std::nanf(""),
                                     std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), 8388608.5f};
            return special[rng() % std::size(special)];
        }
        default: return std::uniform_real_distribution<float>(-3.0f, 3.0f)(rng);
    }
}

// The clip planes, the divide and the viewport in lanes (project_lanes) against project() on each lane's vertex: the
// outcode, whether the vertex can be divided, then its window position, depth, 1/w and varyings, bit for bit. Clip
// positions from the ordinary to the extreme: on every plane, w at or below 0, huge and tiny, NaN and infinities.
template <bool kPerspective>
void expect_projection_lanes_match_scalar(const raster::PixelRect& viewport, raster::DepthMode depth) {
    using S = shaders::PhongShader<shaders::Albedo::Uniform>;
    using V = S::Varyings;
    constexpr int N = raster::kFloatCount<V>;
    std::mt19937 rng(3);
    int usable = 0, outside = 0;
    for (int round = 0; round < 400; ++round) {
        raster::LaneVertexOut<raster::LaneVaryings<S>> lanes{};
        std::array<raster::Float8, N> v{};
        for (int j = 0; j < kLanes; ++j) {
            float w = rng() % 4 == 0 ? random_coordinate(rng) : std::uniform_real_distribution<float>(1e-3f, 60.0f)(rng);
            float x = rng() % 3 == 0 ? random_coordinate(rng) : w * std::uniform_real_distribution<float>(-1.2f, 1.2f)(rng);
            float y = rng() % 3 == 0 ? random_coordinate(rng) : w * std::uniform_real_distribution<float>(-1.2f, 1.2f)(rng);
            float z = rng() % 3 == 0 ? random_coordinate(rng) : w * std::uniform_real_distribution<float>(-1.1f, 1.1f)(rng);
            switch (rng() % 6) {  // exactly on a plane
                case 0: z = w; break;
                case 1: z = -w; break;
                case 2: z = 0.0f; break;
                default: break;
            }
            lanes.pos_clip.x[j] = x;
            lanes.pos_clip.y[j] = y;
            lanes.pos_clip.z[j] = z;
            lanes.pos_clip.w[j] = w;
            for (int k = 0; k < N; ++k) v[k][j] = random_coordinate(rng);
        }
        std::memcpy(&lanes.varyings, v.data(), sizeof v);
        std::array<raster::detail::ProjectedVertex<N>, kLanes> got;
        raster::detail::project_lanes<kPerspective, V>(lanes, viewport, depth, got.data());
        for (int j = 0; j < kLanes; ++j) {
            const auto want = raster::detail::project<kPerspective>(vertex_of_lane<V>(lanes, j), viewport, depth);
            const auto& g = got[j];
            ASSERT_EQ(g.outcode, want.outcode) << "round " << round << " lane " << j;
            ASSERT_EQ(g.usable, want.usable) << "round " << round << " lane " << j;
            outside += want.outcode != 0;
            if (!want.usable) continue;
            ++usable;
            ASSERT_EQ(std::bit_cast<std::uint64_t>(g.win.x), std::bit_cast<std::uint64_t>(want.win.x)) << "round " << round << " lane " << j;
            ASSERT_EQ(std::bit_cast<std::uint64_t>(g.win.y), std::bit_cast<std::uint64_t>(want.win.y)) << "round " << round << " lane " << j;
            ASSERT_EQ(bits(g.win.z), bits(want.win.z)) << "round " << round << " lane " << j;
            ASSERT_EQ(bits(g.win.inv_w), bits(want.win.inv_w)) << "round " << round << " lane " << j;
            for (int k = 0; k < N; ++k) ASSERT_EQ(bits(g.vary[k]), bits(want.vary[k])) << "round " << round << " lane " << j << " varying " << k;
        }
    }
    EXPECT_GT(usable, 1500);
    EXPECT_GT(outside, 500);
}

TEST(Lanes, TheDivideAndViewportInLanesGiveTheScalarBits) {
    for (const raster::DepthMode depth : {raster::DepthMode::Standard, raster::DepthMode::Reversed}) {
        for (const raster::PixelRect viewport : {raster::PixelRect{0, 0, 1024, 768}, raster::PixelRect{0, 0, 7, 5}}) {
            expect_projection_lanes_match_scalar<true>(viewport, depth);
            expect_projection_lanes_match_scalar<false>(viewport, depth);
        }
    }
}

TEST(Lanes, CompactMovesTheChosenLanesToTheFrontInOrder) {
    const raster::Float8 values = raster::to_float8(raster::kLaneIndex) * 1.5f + 0.25f;
    for (unsigned mask = 0; mask < 256; ++mask) {
        const raster::Int8 index = raster::compact(raster::kLaneIndex, mask);
        const raster::Float8 packed = raster::compact(values, mask);
        int lane = 0;
        for (int i = 0; i < raster::kLanes; ++i) {
            if (!(mask >> i & 1u)) continue;
            EXPECT_EQ(index[lane], i) << "mask " << mask;
            EXPECT_EQ(packed[lane], values[i]) << "mask " << mask;
            ++lane;
        }
    }
}

TEST(Lanes, FloorAsStd) {
    std::mt19937 rng(4);
    for (int n = 0; n < 20000; ++n) {
        Float8 v;
        for (int l = 0; l < kLanes; ++l) v[l] = n % 2 ? random_coordinate(rng) : std::uniform_real_distribution<float>(-2e7f, 2e7f)(rng);
        const Float8 f = raster::floor(v);
        for (int l = 0; l < kLanes; ++l) ASSERT_EQ(bits(f[l]), bits(std::floor(v[l]))) << v[l];
    }
}

// An odd-sized texture of random texels, each wrap mode on each axis, both encodings, with and without mips, a single
// texel too: every lane of the 8-lane sampler against the scalar one.
TEST(Lanes, TextureSamplingAsScalar) {
    std::mt19937 rng(5);
    using raster::TextureFilter;
    using raster::TextureWrap;
    const auto make = [&](int w, int h) {
        raster::Image<raster::Rgba8> image(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                image(x, y) = {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), 255};
        return image;
    };
    const raster::Image<raster::Rgba8> odd = make(37, 20), one = make(1, 1);
    const raster::Texture2D textures[] = {raster::Texture2D(odd), raster::Texture2D(odd, raster::TexelEncoding::Srgb),
                                          raster::Texture2D(odd, raster::TexelEncoding::Linear, false), raster::Texture2D(one)};
    const TextureWrap wraps[] = {TextureWrap::Repeat, TextureWrap::MirroredRepeat, TextureWrap::ClampToEdge};
    int lanes_checked = 0;
    const auto check = [&]<TextureFilter F>(const raster::Texture2D& texture, const raster::Sampler& sampler) {
        for (int n = 0; n < 300; ++n) {
            raster::WideVec2<Float8> uv, dx, dy;
            for (int l = 0; l < kLanes; ++l) {
                uv.x[l] = random_coordinate(rng);
                uv.y[l] = random_coordinate(rng);
                dx.x[l] = random_derivative(rng) * 0.1f;
                dx.y[l] = random_derivative(rng) * 0.1f;
                dy.x[l] = n % 7 == 0 ? 0.0f : random_derivative(rng) * 0.1f;
                dy.y[l] = random_derivative(rng) * 0.1f;
            }
            const raster::WideVec3<Float8> c = texture.sample_as<F>(uv, dx, dy, sampler);
            for (int l = 0; l < kLanes; ++l) {
                const glm::vec4 want = texture.sample_as<F>({uv.x[l], uv.y[l]}, {dx.x[l], dx.y[l]}, {dy.x[l], dy.y[l]}, sampler);
                ASSERT_EQ(bits(c.x[l]), bits(want.x)) << "uv " << uv.x[l] << ", " << uv.y[l];
                ASSERT_EQ(bits(c.y[l]), bits(want.y)) << "uv " << uv.x[l] << ", " << uv.y[l];
                ASSERT_EQ(bits(c.z[l]), bits(want.z)) << "uv " << uv.x[l] << ", " << uv.y[l];
                ++lanes_checked;
            }
        }
    };
    for (const raster::Texture2D& texture : textures)
        for (const TextureWrap s : wraps)
            for (const TextureWrap t : wraps) {
                const raster::Sampler sampler{TextureFilter::Bilinear, s, t};
                check.operator()<TextureFilter::Nearest>(texture, sampler);
                check.operator()<TextureFilter::Bilinear>(texture, sampler);
                check.operator()<TextureFilter::Trilinear>(texture, sampler);
            }
    EXPECT_EQ(lanes_checked, 4 * 9 * 3 * 300 * kLanes);
}

template <shaders::Sampling P>
using PhongVertexColor = shaders::TexturedPhongShader<shaders::Albedo::TextureVertexColor, P>;
template <shaders::Sampling P>
using PhongTexture = shaders::TexturedPhongShader<shaders::Albedo::Texture, P>;
template <shaders::Sampling P>
using UnlitVertexColor = shaders::TexturedUnlitShader<shaders::Albedo::TextureVertexColor, P>;
template <shaders::Sampling P>
using UnlitTexture = shaders::TexturedUnlitShader<shaders::Albedo::Texture, P>;

TEST(Lanes, EveryTexturedShaderGivesTheScalarBits) {
    using namespace shaders;
    using raster::TextureFilter;
    raster::Image<raster::Rgba8> image(64, 48);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x)
            image(x, y) = {static_cast<std::uint8_t>(x * 4), static_cast<std::uint8_t>(y * 5), static_cast<std::uint8_t>((x ^ y) * 3), 255};
    const raster::Texture2D texture(image, raster::TexelEncoding::Srgb);
    LightingUniforms lighting;
    lighting.light.position_view = {1.0f, 2.0f, 0.5f};
    lighting.material.shininess = 16.0f;
    const auto bind = [&](auto& shader) {
        shader.binding.texture = &texture;
        shader.binding.sampler.wrap_t = raster::TextureWrap::MirroredRepeat;
        shader.base_color = {0.9f, 0.8f, 0.7f};
        if constexpr (requires { shader.lighting; }) shader.lighting = lighting;
    };
    const auto uv = [](std::mt19937& rng) { return glm::vec2(random_coordinate(rng), random_coordinate(rng)); };
    // Each filter, on the shader type that samples with it (level 0 for nearest and bilinear, mipmapped for
    // trilinear), with the specular model below where the shader has one.
    Specular specular = Specular::Phong;
    const auto for_each_filter = [&]<template <Sampling> class Shader>(auto&& make_lane, auto&&... face) {
        const auto one = [&]<Sampling P>(TextureFilter filter) {
            Shader<P> shader;
            bind(shader);
            shader.binding.sampler.filter = filter;
            if constexpr (requires { shader.specular; }) shader.specular = specular;
            shader.two_sided = true;
            expect_lanes_match_scalar(shader, make_lane, std::bit_cast<typename raster::FaceOf<Shader<P>>::type>(face)...);
        };
        one.template operator()<Sampling::Level0>(TextureFilter::Nearest);
        one.template operator()<Sampling::Level0>(TextureFilter::Bilinear);
        one.template operator()<Sampling::Mipmapped>(TextureFilter::Trilinear);
    };
    static_assert(raster::LaneShader<TexturedPhongShader<Albedo::Texture, Sampling::Mipmapped>>);
    static_assert(raster::WantsDerivatives<TexturedPhongShader<Albedo::Texture, Sampling::Mipmapped>>);
    static_assert(!raster::WantsDerivatives<TexturedPhongShader<Albedo::Texture, Sampling::Level0>>);

    for_each_filter.operator()<TexturedGouraudShader>([&](std::mt19937& rng) {
        return typename TexturedGouraudShader<Sampling::Level0>::Varyings{random_vec3(rng, 0.0f, 1.2f), random_vec3(rng, 0.0f, 0.5f), uv(rng)};
    });
    for_each_filter.operator()<TexturedFlatShader>([&](std::mt19937& rng) { return TexturedFlatShader<Sampling::Level0>::Varyings{uv(rng)}; },
                                                   TexturedFlatShader<Sampling::Level0>::Face{{0.7f, 0.6f, 0.5f}, {0.1f, 0.1f, 0.1f}});
    auto phong_lane = [&](std::mt19937& rng) {
        return typename TexturedPhongShader<Albedo::TextureVertexColor, Sampling::Level0>::Varyings{
            random_vec3(rng, -1.0f, 1.0f), random_vec3(rng, -2.0f, 2.0f) - glm::vec3(0.0f, 0.0f, 3.0f), uv(rng), random_vec3(rng, 0.0f, 1.0f)};
    };
    for_each_filter.operator()<PhongVertexColor>(phong_lane);
    specular = Specular::Blinn;
    for_each_filter.operator()<PhongTexture>([&](std::mt19937& rng) {
        const auto p = phong_lane(rng);
        return typename PhongTexture<Sampling::Level0>::Varyings{p.normal_view, p.pos_view, p.uv};
    });
    specular = Specular::Phong;
    for_each_filter.operator()<UnlitVertexColor>([&](std::mt19937& rng) {
        return typename UnlitVertexColor<Sampling::Level0>::Varyings{uv(rng), random_vec3(rng, 0.0f, 1.0f)};
    });
    for_each_filter.operator()<UnlitTexture>([&](std::mt19937& rng) { return typename UnlitTexture<Sampling::Level0>::Varyings{uv(rng)}; });
}

}  // namespace

// The lane helpers are written over the width: 16 lanes (bench_lane_width's AVX-512 copy) give each lane the scalar
// bits too, Phong and Blinn-Phong included, and sign_bits reads all 16.
TEST(Lanes, SixteenLanesGiveTheScalarBits) {
    using raster::Float16;
    using PhongPlain = shaders::PhongShader<shaders::Albedo::Uniform>;
    std::mt19937 rng(16);
    PhongPlain shader;
    shader.lighting.light.position_view = {1.0f, 2.0f, 0.5f};
    shader.lighting.material.shininess = 16.0f;
    for (const shaders::Specular model : {shaders::Specular::Phong, shaders::Specular::Blinn}) {
        shader.specular = model;
        for (int n = 0; n < 2000; ++n) {
            PhongPlain::VaryingsOf<Float16> wide;
            std::array<PhongPlain::Varyings, 16> one;
            for (int l = 0; l < 16; ++l) {
                one[l] = {random_vec3(rng, -1.0f, 1.0f), random_vec3(rng, -2.0f, 2.0f) - glm::vec3(0.0f, 0.0f, 3.0f)};
                if (n == 0 && l == 5) one[l].normal_view = glm::vec3(0.0f);  // a degenerate normal
                wide.normal_view.x[l] = one[l].normal_view.x, wide.normal_view.y[l] = one[l].normal_view.y, wide.normal_view.z[l] = one[l].normal_view.z;
                wide.pos_view.x[l] = one[l].pos_view.x, wide.pos_view.y[l] = one[l].pos_view.y, wide.pos_view.z[l] = one[l].pos_view.z;
            }
            const raster::IntOf<Float16> words = raster::to_rgba8_words(shader.shade<Float16>(wide, raster::FragmentOf<Float16>{Float16{} + 0.5f, true}));
            for (int l = 0; l < 16; ++l) {
                const raster::Rgba8 c = raster::to_rgba8(shader.fragment(one[l], raster::FragmentInput{0, 0, 0.5f, true}));
                ASSERT_EQ(static_cast<std::uint32_t>(words[l]), std::bit_cast<std::uint32_t>(c)) << "lane " << l << ", fragment " << n;
            }
        }
    }
    raster::Int16 v{};
    for (int l = 0; l < 16; ++l) v[l] = l % 3 == 0 ? -1 : l;
    EXPECT_EQ(raster::sign_bits(v), 0b1001001001001001u);
}
