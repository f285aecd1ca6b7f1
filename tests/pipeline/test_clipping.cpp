// Clipping in homogeneous space: vertices behind the camera, a camera inside a mesh, w = 0, and extreme coordinates.
#include "pipeline_fixtures.h"
#include "raster/clip.h"
#include "raster/front_end.h"

#include <gtest/gtest.h>

#include <limits>

using namespace fixtures;

namespace {

using probes::ViewSpaceShader;

// Window pixels covered by a triangle given in view space.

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

// The triangle tests/fuzz found: one vertex in view, one behind the eye, one at z = 1e30 with w < 0. Cutting the edge
// between the last two from the huge end, inside + t (outside - inside), lost the cut point's z (1e30 - 1e30 = 0) and
// left a vertex behind the near plane, which drew a depth of -1.07. Every cut point must be inside the clip volume.
TEST(Clipping, CutPointsFromAHugeEndStayInsideTheClipVolume) {
    std::array<raster::ClipVertex<0>, raster::kMaxClipVertices> poly;
    poly[0] = {{2.0625f, 2.125f, -2.34375f, 3.12059f}, {}};
    poly[1] = {{-1.28125f, -1.21875f, -1.15625f, -1.0625f}, {}};
    poly[2] = {{-0.90625f, -0.84375f, 1e30f, -0.71875f}, {}};
    for (const double guard : {1.0, 8264.0}) {
        const raster::ClipVolume volume{guard, guard, 1.0};
        const unsigned planes = raster::outcode(poly[0].pos, volume) | raster::outcode(poly[1].pos, volume) | raster::outcode(poly[2].pos, volume);
        auto clipped = poly;
        const int count = raster::clip_polygon(clipped, 3, planes, volume);
        ASSERT_GE(count, 3) << "guard " << guard;
        for (int i = 0; i < count; ++i) {
            const glm::vec4 p = clipped[static_cast<std::size_t>(i)].pos;
            EXPECT_GT(p.w, 0.0f) << "guard " << guard << ", vertex " << i;
            EXPECT_LE(std::abs(p.z / p.w), 1.0f + 1e-6f) << "guard " << guard << ", vertex " << i << ": z/w = " << p.z / p.w;
        }
    }
}

// The next one tests/fuzz found: a vertex behind the eye with x = -1e38. The near plane's cut points are right, but
// the side planes then cut between them and leave two vertices at w = 9.6e-40 with z = -9.8e-31: behind the near
// plane by a rounding error, at z / w = -1.0e9, and drew a depth of -1.3e7. Their depth is held within the depth
// range, in both depth modes.
TEST(Clipping, ACutPointAtADenormalWKeepsItsDepthInTheRange) {
    const probes::SolidShader s{{{3.125f, 0.0f, -1e-30f, -0.03125f}, {-0.0f, 0.0f, 0.0f, 1.64608f}, {-1e38f, -0.03125f, -0.03125f, -0.03125f}}};
    const std::vector<glm::uvec3> tris = {{0, 1, 2}};
    for (const raster::DepthMode mode : {raster::DepthMode::Standard, raster::DepthMode::Reversed}) {
        raster::Framebuffer fb(76, 77);
        fb.clear(raster::Color(0.0f), 1, mode);
        raster::DrawState state;
        state.cull = raster::Cull::None;
        state.depth_mode = mode;
        const raster::DrawStats stats = raster::draw(s, 3, tris, state, fb);
        const char* name = mode == raster::DepthMode::Reversed ? "reversed" : "standard";
        EXPECT_EQ(stats.triangles_clipped, 1u) << name;
        // In reversed-Z the near plane is z = 0, which the middle vertex lies on: what is left has no area.
        if (mode == raster::DepthMode::Standard) {
            EXPECT_EQ(stats.fragments_shaded, 2888u);
        }
        const float lo = mode == raster::DepthMode::Reversed ? -1.0f : 0.0f, hi = lo + 1.0f;
        for (std::size_t i = 0; i < fb.depth.size(); ++i) {
            const float d = fb.depth.data()[i];
            ASSERT_TRUE(d >= lo && d <= hi) << name << ", pixel " << i << ": depth " << d;
        }
    }
}

// A third: the same vertices with z = 0.25 at the one behind the eye. The side planes' repeated cuts leave a vertex at
// w = 3.5e-44 whose x / w is 6e9, far outside the guard band (27,594 here), and snapping it overflowed the 64-bit edge
// functions. Every projected vertex of a clipped polygon lies within the guard band.
TEST(Clipping, ProjectedCutPointsStayInsideTheGuardBand) {
    const raster::PixelRect viewport{0, 0, 76, 77};
    const raster::ClipVolume volume = raster::detail::clip_volume_of(viewport, raster::DepthMode::Standard);
    std::array<raster::ClipVertex<0>, raster::kMaxClipVertices> poly;
    poly[0] = {{3.125f, 0.0f, -1e-30f, -0.03125f}, {}};
    poly[1] = {{-0.0f, 0.0f, 0.0f, 0.25f + 4.0f * (89.0f / 255.0f)}, {}};
    poly[2] = {{-1e38f, -0.03125f, 0.25f, -0.03125f}, {}};
    const unsigned planes = raster::outcode(poly[0].pos, volume) | raster::outcode(poly[1].pos, volume) | raster::outcode(poly[2].pos, volume);
    const int count = raster::clip_polygon(poly, 3, planes, volume);
    ASSERT_EQ(count, 5);
    for (int i = 0; i < count; ++i) {
        const raster::ClipVertex<0>& c = poly[static_cast<std::size_t>(i)];
        ASSERT_GT(c.pos.w, 0.0f);
        raster::WindowVertex win;
        std::array<float, 0> vary;
        raster::detail::project_vertex<0, true>(c.pos, c.v, viewport.x1, viewport.y1, raster::DepthMode::Standard, win, vary);
        EXPECT_LE(std::abs(win.x), raster::kGuardBandPixels) << "vertex " << i;
        EXPECT_LE(std::abs(win.y), raster::kGuardBandPixels) << "vertex " << i;
        EXPECT_TRUE(win.z >= 0.0f && win.z <= 1.0f) << "vertex " << i << ": depth " << win.z;
    }
}
