// Clipping in homogeneous space: vertices behind the camera, a camera inside a mesh, w = 0, and extreme coordinates.
#include "pipeline_fixtures.h"

#include <gtest/gtest.h>

#include <limits>

using namespace fixtures;

namespace {

// Window pixels covered by a triangle given in view space, through a 90-degree perspective on a 64 x 64 target.
struct ViewSpaceShader {
    struct Varyings { float depth_view; };
    std::vector<glm::vec3> view;
    glm::mat4 projection = glm::perspective(glm::half_pi<float>(), 1.0f, 0.5f, 50.0f);
    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {projection * glm::vec4(view[i], 1.0f), {-view[i].z}}; }
    glm::vec3 fragment(const Varyings& v, const raster::FragmentInput&) const { return glm::vec3(v.depth_view / 64.0f); }
};

raster::Framebuffer render(const ViewSpaceShader& s, raster::DrawStats* stats = nullptr) {
    raster::Framebuffer fb(64, 64);
    fb.clear(raster::Color(0.0f));
    raster::DrawState state;
    state.cull = raster::Cull::None;
    const std::vector<glm::uvec3> tris = {{0, 1, 2}};
    const raster::DrawStats st = raster::draw(s, static_cast<std::uint32_t>(s.view.size()), tris, state, fb);
    if (stats) *stats = st;
    return fb;
}

int covered(const raster::Framebuffer& fb) {
    int n = 0;
    for (std::size_t i = 0; i < fb.depth.size(); ++i) n += fb.depth.data()[i] < 1.0f;
    return n;
}

}  // namespace

TEST(Clipping, TriangleWhollyBehindTheCameraDrawsNothing) {
    ViewSpaceShader s;
    s.view = {{-1, -1, 2}, {1, -1, 2}, {0, 1, 3}};
    raster::DrawStats st;
    EXPECT_EQ(covered(render(s, &st)), 0);
    EXPECT_EQ(st.triangles_clipped, 1u);
    EXPECT_EQ(st.triangles_drawn, 0u);
}

TEST(Clipping, OneVertexBehindTheCameraIsCutAtTheNearPlane) {
    ViewSpaceShader s;
    s.view = {{-1, -1, -2}, {1, -1, -2}, {0, 0.5f, 4}};  // the third vertex is behind the eye
    raster::DrawStats st;
    const raster::Framebuffer fb = render(s, &st);
    EXPECT_EQ(st.triangles_clipped, 1u);
    EXPECT_EQ(st.triangles_drawn, 1u);
    EXPECT_GT(covered(fb), 100);
    // Every drawn fragment is in front of the near plane: interpolated view depth >= near.
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (fb.depth(x, y) < 1.0f) {
                EXPECT_GE(fb.color(x, y).r, static_cast<int>(std::floor(255 * 0.5f / 64)));
            }
    // The cut preserves the part in front: the bottom rows below the visible vertices are covered.
    EXPECT_LT(fb.depth(32, 60), 1.0f);
}

TEST(Clipping, TwoVerticesBehindTheCameraKeepsTheFrontTip) {
    ViewSpaceShader s;
    s.view = {{-1, -1, 3}, {1, -1, 3}, {0, 0, -3}};
    raster::DrawStats st;
    const raster::Framebuffer fb = render(s, &st);
    EXPECT_EQ(st.triangles_drawn, 1u);
    EXPECT_GT(covered(fb), 0);
    EXPECT_LT(covered(fb), 64 * 64);
}

TEST(Clipping, VertexAtWZeroIsClippedNotDivided) {
    ViewSpaceShader s;
    s.view = {{-1, -1, -2}, {1, -1, -2}, {0.5f, 1, 0}};  // in the eye plane: w = 0
    raster::DrawStats st;
    const raster::Framebuffer fb = render(s, &st);
    EXPECT_GT(covered(fb), 0);
    for (std::size_t i = 0; i < fb.depth.size(); ++i) ASSERT_FALSE(std::isnan(fb.depth.data()[i]));
}

TEST(Clipping, HugeFiniteCoordinatesNeitherOverflowNorDrawBehindTheEye) {
    const float big = std::numeric_limits<float>::max() / 4;
    for (const glm::vec3 far_vertex : {glm::vec3(big, big, -1), glm::vec3(-big, 0, -big), glm::vec3(0, 0, big), glm::vec3(big, -big, big)}) {
        ViewSpaceShader s;
        s.view = {{-1, -1, -2}, {1, -1, -2}, far_vertex};
        s.projection = glm::perspective(glm::half_pi<float>(), 1.0f, 0.5f, 1e30f);
        const raster::Framebuffer fb = render(s);
        for (std::size_t i = 0; i < fb.depth.size(); ++i) {
            ASSERT_FALSE(std::isnan(fb.depth.data()[i]));
            ASSERT_LE(fb.depth.data()[i], 1.0f);
        }
    }
}

TEST(Clipping, CameraInsideAClosedMeshSeesOnlyTheInsideOnceWithCullingOff) {
    const TestMesh sphere = uv_sphere(10, 16);
    shaders::OverdrawShader s;
    s.mesh = sphere.view();
    s.transforms = shaders::Transforms::make(glm::lookAt(glm::vec3(0.1f, 0.0f, 0.2f), glm::vec3(0.0f, 0.0f, -1.0f), {0, 1, 0}),
                                             glm::perspective(1.2f, 1.0f, 0.05f, 10.0f));
    raster::Framebuffer fb(48, 48);
    fb.clear(raster::Color(0.0f));
    raster::draw(s, static_cast<std::uint32_t>(sphere.positions.size()), sphere.triangles, overdraw_state(), fb);
    // Every view ray leaves the sphere exactly once.
    for (int c : counts(fb)) ASSERT_EQ(c, 1);
}
