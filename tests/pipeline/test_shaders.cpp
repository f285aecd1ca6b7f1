// Shaders called directly on known inputs, against the handout's formula written out by hand.
#include "raster/draw.h"
#include "tests/pipeline/probe_shaders.h"
#include "shaders_cpu/debug_views.h"
#include "shaders_cpu/gouraud.h"
#include "shaders_cpu/flat.h"
#include "shaders_cpu/phong.h"
#include "shaders_cpu/textured.h"
#include "shaders_cpu/unlit.h"

#include <glm/ext/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>

TEST(Lighting, HandoutPhongAtKnownGeometry) {
    shaders::LightingUniforms u;  // Ka 0.2, Kd 0.8, Ks 0.6, es 128, white light
    u.light.position_view = {0, 0, 0};
    // Point straight ahead, normal facing the eye: <n, uL> = 1, s = t, so c = (0.2 + 0.8) albedo + 0.6 white.
    const glm::vec3 c = shaders::phong({0, 0, 1}, {0, 0, -2}, {0.5f, 0.25f, 0.0f}, u);
    EXPECT_NEAR(c.r, 0.5f + 0.6f, 1e-6);
    EXPECT_NEAR(c.g, 0.25f + 0.6f, 1e-6);
    EXPECT_NEAR(c.b, 0.6f, 1e-6);
    // Normal at 60 degrees from the light direction: diffuse 0.8 * 0.5; mirror direction 120 degrees from t: no specular.
    const glm::vec3 n{std::sin(1.0471976f), 0.0f, std::cos(1.0471976f)};
    const glm::vec3 c2 = shaders::phong(n, {0, 0, -2}, glm::vec3(1.0f), u);
    EXPECT_NEAR(c2.r, 0.2f + 0.8f * 0.5f, 1e-5);
    // Light behind the surface: ambient only (the specular term's mirror points away from the eye too).
    u.light.position_view = {0, 0, -10};
    const glm::vec3 c3 = shaders::phong({0, 0, 1}, {0, 0, -2}, glm::vec3(1.0f), u);
    EXPECT_NEAR(c3.r, 0.2f, 1e-6);
}

TEST(Lighting, TermMaskShowsEachTermAlone) {
    shaders::LightingUniforms u;
    u.terms = {0.0f, 0.0f, 1.0f};
    const glm::vec3 specular_only = shaders::phong({0, 0, 1}, {0, 0, -2}, glm::vec3(1.0f), u);
    EXPECT_NEAR(specular_only.r, 0.6f, 1e-6);
    u.terms = {1.0f, 0.0f, 0.0f};
    EXPECT_NEAR(shaders::phong({0, 0, 1}, {0, 0, -2}, glm::vec3(1.0f), u).g, 0.2f, 1e-6);
}

TEST(Lighting, BlinnUsesTheHalfVector) {
    shaders::LightingUniforms u;
    u.light.position_view = {2, 0, -2};
    const glm::vec3 n{0, 0, 1}, p{0, 0, -2};
    const glm::vec3 to_light = glm::normalize(u.light.position_view - p), to_eye = glm::normalize(-p);
    const glm::vec3 h = glm::normalize(to_light + to_eye);
    const float expected = 0.2f + 0.8f * std::max(0.0f, glm::dot(n, to_light)) + 0.6f * std::pow(glm::dot(n, h), 128.0f);
    EXPECT_NEAR(shaders::blinn_phong(n, p, glm::vec3(1.0f), u).r, expected, 1e-5);
}

// The specular power is pow(s, es) to float rounding wherever it is worth anything, and exactly 0 where powf would
// underflow; the corner cases keep pow's values.
TEST(Lighting, SpecularPowerIsPowToRoundingAndZeroBelowTheSmallestNormal) {
    double worst = 0.0;
    for (float es : {0.5f, 1.0f, 5.0f, 32.0f, 128.0f, 1000.0f})
        for (int i = 1; i <= 4096; ++i) {
            const float s = static_cast<float>(i) / 4096.0f;
            const double want = std::pow(static_cast<double>(s), static_cast<double>(es));
            const float got = shaders::specular_power(s, es);
            if (want < 0x1p-126) {
                EXPECT_EQ(got, 0.0f) << "s " << s << " es " << es;
            } else if (want > 0x1p-120) {
                worst = std::max(worst, std::abs(static_cast<double>(got) - want) / want);
            }
        }
    EXPECT_LT(worst, 1e-5);  // log2's rounding, times es: 5e-6 at es = 1000, a thousandth of an 8-bit level
    EXPECT_EQ(shaders::specular_power(1.0f, 128.0f), 1.0f);
    EXPECT_EQ(shaders::specular_power(0.0f, 128.0f), 0.0f);
    EXPECT_EQ(shaders::specular_power(0.0f, 0.0f), 1.0f);  // pow(0, 0)
    EXPECT_EQ(shaders::specular_power(0.3f, 0.0f), 1.0f);
    EXPECT_EQ(shaders::specular_power(std::nanf(""), 8.0f), 0.0f);
}

TEST(Shaders, GouraudVertexStageLightsAndProjects) {
    const std::vector<glm::vec3> pos = {{0, 0, -2}}, normal = {{0, 0, 1}};
    shaders::GouraudShader<shaders::Albedo::Uniform> s;
    s.mesh.positions = pos;
    s.mesh.normals = normal;
    s.transforms = shaders::Transforms::make(glm::mat4(1.0f), glm::mat4(1.0f));
    const auto out = s.vertex(0);
    EXPECT_FLOAT_EQ(out.pos_clip.z, -2.0f);
    EXPECT_NEAR(out.varyings.color.r, 1.6f, 1e-6);  // (0.2 + 0.8) + 0.6
}

// Each shading's stages called directly, against the formula: unlit passes the albedo, flat lights the face at its
// centroid with the winding's normal, Phong lights the renormalised interpolated normal, two-sided reverses it on a
// back face, and the textured shaders multiply the texel in.
TEST(Shaders, EachShadingsStagesGiveTheFormula) {
    const std::vector<glm::vec3> pos = {{-1, -1, -3}, {1, -1, -3}, {0, 1, -2}}, normal = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}},
                                 color = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const auto setup = [&](auto& s) {
        s.mesh.positions = pos;
        s.mesh.normals = normal;
        s.mesh.colors = color;
        s.transforms = shaders::Transforms::make(glm::mat4(1.0f), glm::mat4(1.0f));
        s.base_color = glm::vec3(0.5f, 1.0f, 1.0f);
    };
    const raster::FragmentInput front{0, 0, 0.5f, true}, back{0, 0, 0.5f, false};
    const shaders::LightingUniforms u;  // headlight, Ka 0.2, Kd 0.8, Ks 0.6, es 128

    shaders::UnlitShader<shaders::Albedo::VertexColor> unlit;
    setup(unlit);
    EXPECT_EQ(unlit.fragment(unlit.vertex(0).varyings, front), glm::vec3(0.5f, 0.0f, 0.0f));  // base x vertex colour

    shaders::FlatShader<shaders::Albedo::VertexColor> flat;
    setup(flat);
    const glm::vec3 centroid = (pos[0] + pos[1] + pos[2]) / 3.0f;
    const glm::vec3 face_n = glm::normalize(glm::cross(pos[1] - pos[0], pos[2] - pos[0]));
    const glm::vec3 mean_albedo = glm::vec3(0.5f, 1.0f, 1.0f) * (color[0] + color[1] + color[2]) / 3.0f;
    const glm::vec3 flat_want = shaders::phong(face_n, centroid, mean_albedo, u);
    const glm::vec3 flat_got = flat.fragment({}, front, flat.face(0, 1, 2));
    EXPECT_NEAR(glm::length(flat_got - flat_want), 0.0f, 1e-6f);

    shaders::PhongShader<shaders::Albedo::Uniform> phong;
    setup(phong);
    const shaders::PhongShader<shaders::Albedo::Uniform>::Varyings v{{0.0f, 0.6f, 0.8f * 3.0f}, {0.2f, 0.1f, -2.5f}};
    const glm::vec3 phong_want = shaders::phong(glm::normalize(v.normal_view), v.pos_view, phong.base_color, u);
    EXPECT_NEAR(glm::length(phong.fragment(v, front) - phong_want), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(phong.fragment(v, back) - phong_want), 0.0f, 1e-6f);  // one-sided: the normal as given
    phong.two_sided = true;
    const glm::vec3 reversed = shaders::phong(-glm::normalize(v.normal_view), v.pos_view, phong.base_color, u);
    EXPECT_NEAR(glm::length(phong.fragment(v, back) - reversed), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(phong.fragment(v, front) - phong_want), 0.0f, 1e-6f);

    // A zero normal (degenerate input) stays zero, not NaN: no diffuse, and the mirror of the light is -uL, which the
    // headlight puts opposite the eye: the ambient term alone.
    const shaders::PhongShader<shaders::Albedo::Uniform>::Varyings zero{{0, 0, 0}, {0.2f, 0.1f, -2.5f}};
    EXPECT_EQ(phong.fragment(zero, front), 0.2f * phong.base_color);
    shaders::GouraudShader<shaders::Albedo::Uniform> gouraud_zero;
    setup(gouraud_zero);
    const std::vector<glm::vec3> zero_normals(3, glm::vec3(0.0f));
    gouraud_zero.mesh.normals = zero_normals;
    EXPECT_EQ(gouraud_zero.vertex(0).varyings.color, 0.2f * gouraud_zero.base_color);

    // Textured: a 1 x 1 texture of (0.2, 0.4, 0.6) at every uv.
    raster::Image<raster::Rgba8> texels(1, 1);
    texels(0, 0) = raster::Rgba8{51, 102, 153, 255};
    const raster::Texture2D texture(texels);
    const std::vector<glm::vec2> uvs = {{0, 0}, {1, 0}, {0, 1}};
    shaders::TexturedUnlitShader<shaders::Albedo::Texture, shaders::Sampling::Level0> textured;
    setup(textured);
    textured.mesh.uvs = uvs;
    textured.binding.texture = &texture;
    textured.binding.sampler.filter = raster::TextureFilter::Nearest;
    const auto tv = textured.vertex(1).varyings;
    const raster::Derivatives<shaders::TexturedUnlitShader<shaders::Albedo::Texture, shaders::Sampling::Level0>::Varyings> d{};
    const glm::vec3 texel(0.2f, 0.4f, 0.6f);
    EXPECT_NEAR(glm::length(textured.fragment(tv, front, d) - texel * textured.base_color), 0.0f, 1e-6f);
    shaders::TexturedGouraudShader<shaders::Sampling::Level0> gouraud;
    setup(gouraud);
    gouraud.mesh.uvs = uvs;
    gouraud.binding.texture = &texture;
    const auto gv = gouraud.vertex(2).varyings;
    const shaders::SplitLighting split = shaders::phong_split(normal[2], pos[2], u);
    const glm::vec3 gouraud_want = split.albedo_scale * gouraud.base_color * texel + split.specular;
    EXPECT_NEAR(glm::length(gouraud.fragment(gv, front, raster::Derivatives<shaders::TexturedGouraudShader<shaders::Sampling::Level0>::Varyings>{}) - gouraud_want), 0.0f, 1e-6f);
}

TEST(Shaders, NormalsUseTheInverseTransposeOfModelview) {
    const std::vector<glm::vec3> pos = {{0, 0, 0}}, normal = {{1, 1, 0}};
    shaders::NormalsShader s;
    s.mesh.positions = pos;
    s.mesh.normals = normal;
    // Non-uniform scale: x stretched by 4. The tangent (1, -1, 0) becomes (4, -1, 0); the normal must stay orthogonal.
    s.transforms = shaders::Transforms::make(glm::scale(glm::mat4(1.0f), glm::vec3(4, 1, 1)), glm::mat4(1.0f));
    const glm::vec3 n = s.vertex(0).varyings.normal_view;
    EXPECT_NEAR(glm::dot(n, glm::vec3(4, -1, 0)), 0.0f, 1e-5);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5);
}

TEST(Shaders, VaryingCountsArePaidOnlyForWhatIsUsed) {
    EXPECT_EQ(raster::kFloatCount<shaders::DepthShader::Varyings>, 0);
    EXPECT_EQ(raster::kFloatCount<shaders::OverdrawShader::Varyings>, 0);
    EXPECT_EQ(raster::kFloatCount<shaders::GouraudShader<shaders::Albedo::Uniform>::Varyings>, 3);
    EXPECT_EQ((raster::kFloatCount<shaders::PhongShader<shaders::Albedo::Uniform>::Varyings>), 6);
    EXPECT_EQ((raster::kFloatCount<shaders::PhongShader<shaders::Albedo::VertexColor>::Varyings>), 9);
    // Textures: 2 floats of uv, and derivatives only for the filter that uses them.
    using shaders::Albedo, shaders::Specular, shaders::Sampling;
    EXPECT_EQ((raster::kFloatCount<shaders::TexturedUnlitShader<Albedo::Texture, Sampling::Level0>::Varyings>), 2);
    EXPECT_EQ((raster::kFloatCount<shaders::TexturedPhongShader<Albedo::Texture, Sampling::Level0>::Varyings>), 8);
    EXPECT_FALSE((raster::WantsDerivatives<shaders::TexturedPhongShader<Albedo::Texture, Sampling::Level0>>));
    EXPECT_FALSE((raster::WantsDerivatives<shaders::TexturedGouraudShader<Sampling::Level0>>));
    EXPECT_TRUE((raster::WantsDerivatives<shaders::TexturedGouraudShader<Sampling::Mipmapped>>));
}

TEST(Culling, CounterClockwiseInOpenGLIsTheFrontFace) {
    const probes::FacingShader s{{{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0.0f, 0.5f, 0, 1}}};  // counter-clockwise with y up
    for (const bool reversed : {false, true}) {
        raster::Framebuffer fb(16, 16);
        fb.clear(glm::vec3(0.0f));
        const std::vector<glm::uvec3> tris = {reversed ? glm::uvec3(0, 2, 1) : glm::uvec3(0, 1, 2)};
        raster::DrawState state;  // culls back faces
        for (const auto r : {raster::Rasterizer::Halfspace, raster::Rasterizer::Scanline}) {
            state.rasterizer = r;
            fb.clear(glm::vec3(0.0f));
            const raster::DrawStats st = raster::draw(s, 3, tris, state, fb);
            EXPECT_EQ(st.triangles_drawn, reversed ? 0u : 1u);
            EXPECT_EQ(st.triangles_culled, reversed ? 1u : 0u);
            EXPECT_EQ(fb.color(8, 8).r, reversed ? 0 : 255);
        }
        state.cull = raster::Cull::None;
        fb.clear(glm::vec3(0.0f));
        raster::draw(s, 3, tris, state, fb);
        EXPECT_EQ(fb.color(8, 8).r, reversed ? 128 : 255);
    }
}
