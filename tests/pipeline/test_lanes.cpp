// The 8-lane fragment stage against the scalar one: each shader's shade<Float8> gives, lane by lane, the very bits its
// fragment() gives for that lane alone, and so do the lane helpers (colour bytes, specular power, normalisation).
#include "shaders_cpu/debug_views.h"
#include "shaders_cpu/flat.h"
#include "shaders_cpu/gouraud.h"
#include "shaders_cpu/phong.h"
#include "shaders_cpu/unlit.h"
#include "raster/color.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace {

using raster::Float8;
using raster::kLanes;

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

TEST(Lanes, ColourBytesAsTheScalarRounding) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> any(-0.5f, 1.5f);
    std::vector<float> values = {0.0f, -0.0f, 1.0f, 0.999999f, 1.0000001f, std::nanf(""), std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(), 1e-30f, 0.5f / 255.0f, 1.5f / 255.0f, 254.5f / 255.0f};
    for (int k = 0; k < 255; ++k) values.push_back((k + 0.5f) / 255.0f);  // the rounding ties, and their neighbours
    for (int k = 0; k < 255; ++k) values.push_back(std::nextafter((k + 0.5f) / 255.0f, 0.0f));
    for (int k = 0; k < 20000; ++k) values.push_back(any(rng));
    while (values.size() % kLanes) values.push_back(0.25f);
    for (std::size_t i = 0; i < values.size(); i += kLanes) {
        Float8 v;
        std::memcpy(&v, &values[i], sizeof v);
        const raster::Int8 got = raster::to_byte(v);
        for (int l = 0; l < kLanes; ++l) ASSERT_EQ(got[l], raster::to_byte(values[i + l])) << "c = " << values[i + l];
    }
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

// Random varyings in every lane, then each lane's colour from shade<Float8> against fragment() on that lane.
template <class S, class Make>
void expect_lanes_match_scalar(const S& shader, Make&& make_lane, const typename raster::FaceOf<S>::type& face = {}) {
    using V = typename S::Varyings;
    constexpr int N = raster::kFloatCount<V>;
    std::mt19937 rng(3);
    for (int n = 0; n < 500; ++n) {
        std::array<V, kLanes> lane;
        std::array<float, kLanes> depth;
        for (int l = 0; l < kLanes; ++l) {
            lane[l] = make_lane(rng);
            depth[l] = std::uniform_real_distribution<float>(0.0f, 1.0f)(rng);
        }
        const bool front = n % 3 != 0;
        typename S::template VaryingsOf<Float8> wide{};
        if constexpr (N > 0) {
            std::array<Float8, N> f;
            for (int l = 0; l < kLanes; ++l) {
                const auto fl = raster::to_floats(lane[l]);
                for (int k = 0; k < N; ++k) f[k][l] = fl[k];
            }
            std::memcpy(&wide, f.data(), sizeof wide);
        }
        Float8 z;
        std::memcpy(&z, depth.data(), sizeof z);
        const raster::WideVec3<Float8> c = raster::shade_lanes(shader, wide, raster::FragmentOf<Float8>{z, front}, face);
        for (int l = 0; l < kLanes; ++l) {
            const glm::vec3 want = raster::shade_fragment(shader, lane[l], raster::FragmentInput{0, 0, depth[l], front}, face);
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
    static_assert(raster::LaneShader<PhongShader<Albedo::Uniform, Specular::Phong>>);
    static_assert(raster::LaneShader<UnlitShader<Albedo::Uniform>>);
    static_assert(raster::LaneShader<FlatShader<Albedo::Uniform>>);
    static_assert(!raster::LaneShader<OverdrawShader>);  // it counts, per fragment

    LightingUniforms lighting;
    lighting.light.position_view = {1.0f, 2.0f, 0.5f};
    lighting.material.shininess = 16.0f;  // a wide highlight: many lanes take the scalar power
    auto phong_lane = [](std::mt19937& rng) {
        PhongShader<Albedo::VertexColor, Specular::Phong>::Varyings v;
        v.normal_view = random_vec3(rng, -1.0f, 1.0f);
        v.pos_view = random_vec3(rng, -2.0f, 2.0f) - glm::vec3(0.0f, 0.0f, 3.0f);
        v.color = random_vec3(rng, 0.0f, 1.0f);
        return v;
    };
    PhongShader<Albedo::VertexColor, Specular::Phong> phong;
    phong.lighting = lighting;
    phong.two_sided = true;
    expect_lanes_match_scalar(phong, phong_lane);
    PhongShader<Albedo::VertexColor, Specular::Blinn> blinn;
    blinn.lighting = lighting;
    expect_lanes_match_scalar(blinn, [&](std::mt19937& rng) {
        const auto p = phong_lane(rng);
        return PhongShader<Albedo::VertexColor, Specular::Blinn>::Varyings{p.normal_view, p.pos_view, p.color};
    });
    PhongShader<Albedo::Uniform, Specular::Phong> plain;
    plain.base_color = {0.3f, 0.6f, 0.9f};
    plain.lighting = lighting;
    expect_lanes_match_scalar(plain, [&](std::mt19937& rng) {
        const auto p = phong_lane(rng);
        return PhongShader<Albedo::Uniform, Specular::Phong>::Varyings{p.normal_view, p.pos_view};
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

}  // namespace
