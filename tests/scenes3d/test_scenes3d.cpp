// The handout's §6 as asset scenes (assets/scenes/handout_6_*.json, listed below, no glob), each drawn with both
// rasterizers against its goldens in tests/golden3d/ (RENDU_UPDATE_GOLDEN=1 rewrites them; look at them enlarged
// before committing), then checked against the handout's formulas; and every view mode on the built-in scene.
#include "app/io/image_io.h"
#include "app/io/scene_json.h"
#include "app/render/renderer.h"
#include "app/scene/camera.h"
#include "app/scene/default_scene.h"
#include "app/scene/error.h"
#include "app/scene/mesh_transform.h"
#include "app/scene/procedural_meshes.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>

namespace {
namespace fs = std::filesystem;
using app::RasterizerKind;

// A scene and a shading override (the sphere's figure 5 is drawn per fragment by its file, per vertex here too).
struct Case {
    std::string scene;
    std::optional<app::Shading> shading;
};

const std::vector<Case> kCases{
    {"handout_6_projected_triangle", {}},
    {"handout_6_lit_triangle_facing", {}},
    {"handout_6_lit_triangle_tilt45", {}},
    {"handout_6_lit_triangle_tilt80", {}},
    {"handout_6_lit_triangle_per_vertex", {}},
    {"handout_6_sphere_ambient", {}},
    {"handout_6_sphere_diffuse", {}},
    {"handout_6_sphere_specular", {}},
    {"handout_6_sphere_sum", {}},
    {"handout_6_sphere_ambient", app::Shading::Gouraud},
    {"handout_6_sphere_diffuse", app::Shading::Gouraud},
    {"handout_6_sphere_specular", app::Shading::Gouraud},
    {"handout_6_sphere_sum", app::Shading::Gouraud},
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene << (c.shading ? " (gouraud)" : ""); }

const std::array<RasterizerKind, 2> kRasterizers{RasterizerKind::Halfspace, RasterizerKind::Scanline};

const char* raster_name(RasterizerKind r) { return r == RasterizerKind::Halfspace ? "halfspace" : "scanline"; }

app::Scene load(const std::string& name) { return app::load_scene(fs::path(RENDU_ASSET_SCENE_DIR) / (name + ".json")); }

app::Rgb8Image render(app::Scene scene, RasterizerKind rasterizer, std::optional<app::Shading> shading = {}) {
    scene.settings.rasterizer = rasterizer;
    if (shading) scene.settings.shading = *shading;
    raster::Framebuffer frame;
    app::render_frame(scene, scene.camera, scene.settings, frame);
    return app::to_rgb8(frame.color);
}

app::Rgb8Image render(const std::string& name, RasterizerKind rasterizer, std::optional<app::Shading> shading = {}) {
    return render(load(name), rasterizer, shading);
}

std::array<int, 3> pixel(const app::Rgb8Image& image, int x, int y) {
    const std::size_t i = static_cast<std::size_t>(3 * (x + image.width * y));
    return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

bool updating_goldens() {
    const char* update = std::getenv("RENDU_UPDATE_GOLDEN");
    return update != nullptr && std::string(update) == "1";
}

std::string golden_name(const Case& c, RasterizerKind r) {
    return c.scene + (c.shading == app::Shading::Gouraud ? ".gouraud." : ".") + raster_name(r);
}

class Scene3dGolden : public ::testing::TestWithParam<std::tuple<Case, RasterizerKind>> {};

TEST_P(Scene3dGolden, MatchesItsGoldenImage) {
    const auto& [c, rasterizer] = GetParam();
    const app::Rgb8Image actual = render(c.scene, rasterizer, c.shading);
    const std::string name = golden_name(c, rasterizer);
    const fs::path golden = fs::path(RENDU_GOLDEN3D_DIR) / (name + ".png");
    if (updating_goldens()) {
        app::write_image(golden, actual);
        std::cout << "rewrote " << golden.string() << "\n";
        return;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; run the test with RENDU_UPDATE_GOLDEN=1 to create it";
    const app::Rgb8Image expected = app::read_image(golden);
    ASSERT_EQ(actual.width, expected.width);
    ASSERT_EQ(actual.height, expected.height);
    if (actual.rgb == expected.rgb) return;
    std::size_t differing = 0, first = actual.rgb.size();
    int worst = 0;
    for (std::size_t i = 0; i < actual.rgb.size(); i += 3) {
        int d = 0;
        for (std::size_t k = 0; k < 3; ++k) d = std::max(d, std::abs(int{actual.rgb[i + k]} - int{expected.rgb[i + k]}));
        if (d > 0) {
            ++differing;
            first = std::min(first, i / 3);
            worst = std::max(worst, d);
        }
    }
    const fs::path out = fs::path(RENDU_TEST_OUTPUT_DIR) / (name + ".png");
    fs::create_directories(out.parent_path());
    app::write_image(out, actual);
    FAIL() << name << ": " << differing << " pixels differ (by up to " << worst << ") from " << golden.string() << ", the first at ("
           << first % static_cast<std::size_t>(actual.width) << ", " << first / static_cast<std::size_t>(actual.width)
           << "); this render is in " << out.string();
}

std::string golden_test_name(const ::testing::TestParamInfo<std::tuple<Case, RasterizerKind>>& info) {
    std::string name = golden_name(std::get<0>(info.param), std::get<1>(info.param));
    std::replace(name.begin(), name.end(), '.', '_');
    return name;
}
INSTANTIATE_TEST_SUITE_P(Handout6, Scene3dGolden, ::testing::Combine(::testing::ValuesIn(kCases), ::testing::ValuesIn(kRasterizers)),
                         golden_test_name);

// --- The triangle scenes against the handout's formulas -----------------------------------------------------------

struct Projected {
    std::array<glm::vec2, 3> window;  // pixels, y down, as the pipeline places them
    std::array<float, 3> w;           // clip w (the view distance)
    std::array<glm::vec3, 3> view;    // view-space positions
};

// The scene's one triangle through its own camera: the handout's p' = projection * view * model p, then pixels.
Projected project(const app::Scene& scene) {
    const app::Mesh& mesh = scene.model.meshes.at(0);
    const glm::mat4 view = app::view_from_world(scene.camera);
    const glm::mat4 clip = app::clip_from_view(scene.camera, static_cast<float>(scene.width) / static_cast<float>(scene.height));
    Projected p;
    for (int i = 0; i < 3; ++i) {
        const glm::vec4 v = view * glm::vec4(mesh.positions[mesh.triangles[0][i]], 1.0f);
        const glm::vec4 c = clip * v;
        p.view[i] = glm::vec3(v);
        p.w[i] = c.w;
        p.window[i] = {(c.x / c.w + 1.0f) * 0.5f * static_cast<float>(scene.width), (1.0f - c.y / c.w) * 0.5f * static_cast<float>(scene.height)};
    }
    return p;
}

// Perspective-correct weights of the three vertices at pixel (x, y)'s centre: screen barycentrics divided by w.
// The pixel centre's barycentric weights: perspective-correct by default, in screen space with `affine`.
std::array<float, 3> weights_at(const Projected& p, int x, int y, bool affine = false) {
    const glm::vec2 q{static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f};
    auto cross = [](glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; };
    const float area = cross(p.window[1] - p.window[0], p.window[2] - p.window[0]);
    std::array<float, 3> l{cross(p.window[1] - q, p.window[2] - q) / area, cross(p.window[2] - q, p.window[0] - q) / area,
                           cross(p.window[0] - q, p.window[1] - q) / area};
    if (affine) return l;
    float sum = 0.0f;
    for (int i = 0; i < 3; ++i) sum += (l[i] /= p.w[i]);
    for (float& v : l) v /= sum;
    return l;
}

glm::ivec2 centroid_pixel(const Projected& p) {
    const glm::vec2 c = (p.window[0] + p.window[1] + p.window[2]) / 3.0f;
    return {static_cast<int>(std::floor(c.x)), static_cast<int>(std::floor(c.y))};
}

// Largest |byte - 255 expected| over the channels.
float byte_error(const std::array<int, 3>& actual, const glm::vec3& expected) {
    float e = 0.0f;
    for (int k = 0; k < 3; ++k) e = std::max(e, std::abs(static_cast<float>(actual[static_cast<std::size_t>(k)]) - 255.0f * std::clamp(expected[k], 0.0f, 1.0f)));
    return e;
}

TEST(ProjectedTriangle, IsTheUnlitQuestion30Triangle) {
    const app::Scene scene = load("handout_6_projected_triangle");
    EXPECT_EQ(app::view_from_world(scene.camera), glm::mat4(1.0f)) << "question 30 wants an identity view";
    ASSERT_EQ(scene.model.meshes.size(), 1u);
    const app::Mesh& mesh = scene.model.meshes[0];
    ASSERT_EQ(mesh.triangles.size(), 1u);
    for (const glm::vec3& p : mesh.positions) EXPECT_LT(p.z, 0.0f) << "visible only with negative z";
    EXPECT_EQ(scene.settings.shading, app::Shading::Unlit);
    EXPECT_FLOAT_EQ(scene.camera.fov_deg, 60.0f);
    EXPECT_FLOAT_EQ(scene.camera.near_plane, 0.1f);
    EXPECT_FLOAT_EQ(scene.camera.far_plane, 20.0f);
    EXPECT_EQ(scene.width, scene.height) << "aspect 1";
}

// At the pixel holding the projected centroid, the colour is the vertex colours blended by the perspective-correct
// weights at that pixel's centre. Halfspace: within 1/255 (sub-pixel snapping moves the weights by < 1e-3).
// Scanline: vertices truncated to pixels and the handout's line weights shift the weights further; bound measured.
TEST(ProjectedTriangle, CentroidPixelHasTheInterpolatedColour) {
    const app::Scene scene = load("handout_6_projected_triangle");
    const app::Mesh& mesh = scene.model.meshes[0];
    const Projected p = project(scene);
    const glm::ivec2 c = centroid_pixel(p);
    const std::array<float, 3> w = weights_at(p, c.x, c.y);
    const glm::vec3 expected = w[0] * mesh.colors[0] + w[1] * mesh.colors[1] + w[2] * mesh.colors[2];
    const float halfspace = byte_error(pixel(render(scene, RasterizerKind::Halfspace), c.x, c.y), expected);
    app::Scene perspective_scanline = scene;
    perspective_scanline.settings.interpolation = app::Interpolation::PerspectiveCorrect;
    const float scanline = byte_error(pixel(render(perspective_scanline, RasterizerKind::Scanline), c.x, c.y), expected);
    // The scanline rasterizer's own interpolation is the handout's, in screen space.
    const std::array<float, 3> a = weights_at(p, c.x, c.y, true);
    const glm::vec3 affine_expected = a[0] * mesh.colors[0] + a[1] * mesh.colors[1] + a[2] * mesh.colors[2];
    const float scanline_affine = byte_error(pixel(render(scene, RasterizerKind::Scanline), c.x, c.y), affine_expected);
    std::cout << "centroid pixel (" << c.x << ", " << c.y << ") expects " << 255.0f * expected.x << " " << 255.0f * expected.y << " "
              << 255.0f * expected.z << "; error halfspace " << halfspace << ", scanline " << scanline << " bytes; scanline "
              << "(affine, its default) against screen-space weights " << scanline_affine << " bytes\n";
    EXPECT_LE(halfspace, 1.0f);
    EXPECT_LE(scanline, 6.0f);
    EXPECT_LE(scanline_affine, 6.0f);
    EXPECT_GT(byte_error(pixel(render(scene, RasterizerKind::Scanline), c.x, c.y), expected), 6.0f);  // and not perspective
    // Perspective-correct weights differ from the plain (1/3, 1/3, 1/3): the vertices lie at different depths.
    EXPECT_GT(std::abs(w[1] - 1.0f / 3.0f), 0.01f);
}

// The handout's per-vertex Phong, written out again here: (Ka + Kd <n, uL>) c + Ks <s, t>^es, light at the eye.
glm::vec3 handout_phong(const glm::vec3& p, const glm::vec3& n, const glm::vec3& c, const glm::vec3& light) {
    const glm::vec3 ul = glm::normalize(light - p), t = glm::normalize(-p);
    const glm::vec3 s = 2.0f * glm::dot(n, ul) * n - ul;
    const float diffuse = std::clamp(glm::dot(n, ul), 0.0f, 1.0f);
    const float specular = std::pow(std::clamp(glm::dot(s, t), 0.0f, 1.0f), 128.0f);
    return (0.2f + 0.8f * diffuse) * c + 0.6f * specular * glm::vec3(1.0f);
}

// Gouraud at a pixel: the three vertex colours by the handout's formula, blended by the pixel's weights.
glm::vec3 gouraud_expected(const app::Scene& scene, const Projected& p, int x, int y) {
    const app::Mesh& mesh = scene.model.meshes[0];
    const std::array<float, 3> w = weights_at(p, x, y);
    glm::vec3 sum(0.0f);
    for (int i = 0; i < 3; ++i) {
        const std::uint32_t v = mesh.triangles[0][i];
        const glm::vec3 albedo = mesh.colors.empty() ? glm::vec3(1.0f) : mesh.colors[v];
        sum += w[i] * handout_phong(p.view[i], mesh.normals[v], albedo, glm::vec3(0.0f));
    }
    return sum;
}

TEST(LitTriangle, FollowsTheHandoutsPhongPerVertex) {
    for (const char* name : {"handout_6_lit_triangle_facing", "handout_6_lit_triangle_tilt45", "handout_6_lit_triangle_tilt80",
                             "handout_6_lit_triangle_per_vertex"}) {
        const app::Scene scene = load(name);
        EXPECT_EQ(scene.settings.shading, app::Shading::Gouraud) << name;
        EXPECT_TRUE(scene.settings.light.headlight) << name;
        const Projected p = project(scene);
        const app::Rgb8Image image = render(scene, RasterizerKind::Halfspace);
        // The centroid and a pixel near each vertex, pulled a quarter of the way to the centroid.
        const glm::vec2 centre = (p.window[0] + p.window[1] + p.window[2]) / 3.0f;
        std::vector<glm::ivec2> probes{centroid_pixel(p)};
        for (const glm::vec2& v : p.window) {
            const glm::vec2 q = v + 0.25f * (centre - v);
            probes.push_back({static_cast<int>(q.x), static_cast<int>(q.y)});
        }
        for (const glm::ivec2& q : probes) {
            const glm::vec3 expected = gouraud_expected(scene, p, q.x, q.y);
            EXPECT_LE(byte_error(pixel(image, q.x, q.y), expected), 1.0f)
                << name << " at (" << q.x << ", " << q.y << "): expected " << 255.0f * expected.x << " " << 255.0f * expected.y << " "
                << 255.0f * expected.z;
        }
    }
}

TEST(LitTriangle, FacingTheLightIsBrighterThanTilted) {
    const app::Scene facing = load("handout_6_lit_triangle_facing");
    const glm::ivec2 c = centroid_pixel(project(facing));
    int previous = 256;
    for (const char* name : {"handout_6_lit_triangle_facing", "handout_6_lit_triangle_tilt45", "handout_6_lit_triangle_tilt80"}) {
        for (RasterizerKind r : kRasterizers) {
            const std::array<int, 3> rgb = pixel(render(name, r), c.x, c.y);
            if (r == RasterizerKind::Halfspace) {
                EXPECT_LT(rgb[0], previous) << name;
                previous = rgb[0];
            }
            std::cout << name << " " << raster_name(r) << " centroid " << rgb[0] << " " << rgb[1] << " " << rgb[2] << "\n";
        }
    }
    // Facing: Gouraud blends the vertices' (0.2 + 0.8 cos) with cos = 2 / |p| = 0.894 at the lower corners and 0.928
    // at the top one: 0.92 at the centroid, 235 in red (the centroid itself, 1.0 per fragment, is never evaluated).
    const std::array<int, 3> rgb = pixel(render(facing, RasterizerKind::Halfspace), c.x, c.y);
    EXPECT_NEAR(rgb[0], 235, 1);
}

// --- Figure 5: each Phong term alone, and their sum ------------------------------------------------------------

struct Terms {
    app::Rgb8Image ambient, diffuse, specular, sum;
};
Terms render_terms(RasterizerKind r, app::Shading shading) {
    return {render("handout_6_sphere_ambient", r, shading), render("handout_6_sphere_diffuse", r, shading),
            render("handout_6_sphere_specular", r, shading), render("handout_6_sphere_sum", r, shading)};
}

TEST(SphereTerms, AmbientIsUniformInsideTheDisc) {
    const app::Scene scene = load("handout_6_sphere_ambient");
    const raster::Color albedo = scene.model.meshes.at(0).colors.at(0);
    const std::array<int, 3> expected{raster::to_byte(0.2f * albedo.r), raster::to_byte(0.2f * albedo.g), raster::to_byte(0.2f * albedo.b)};
    for (app::Shading shading : {app::Shading::Phong, app::Shading::Gouraud})
        for (RasterizerKind r : kRasterizers) {
            const app::Rgb8Image image = render(scene, r, shading);
            std::size_t disc = 0;
            for (int y = 0; y < image.height; ++y)
                for (int x = 0; x < image.width; ++x) {
                    const std::array<int, 3> rgb = pixel(image, x, y);
                    if (rgb == std::array<int, 3>{0, 0, 0}) continue;
                    ++disc;
                    ASSERT_EQ(rgb, expected) << raster_name(r) << " at " << x << "," << y;
                }
            // The sphere of radius 1 at distance 3 under 60 degrees: a disc of radius 64 / (tan 30 * sqrt(8)) = 39 px.
            const double radius = 64.0 / (std::tan(std::acos(-1.0) / 6.0) * std::sqrt(8.0));
            EXPECT_NEAR(static_cast<double>(disc), 3.14159 * radius * radius, 0.03 * 3.14159 * radius * radius) << raster_name(r);
        }
}

// Masking a term multiplies it by 0, so the sum image is exactly the three floats added; each 8-bit rounding is off
// by at most half a level, and round(a + d + s) - (round(a) + round(d) + round(s)) = round(ea + ed + es) with
// |ea + ed + es| < 1.5, i.e. within 1 byte (the clamp at 255 only brings the two closer).
TEST(SphereTerms, SumIsTheClampedSumOfTheTerms) {
    for (app::Shading shading : {app::Shading::Phong, app::Shading::Gouraud})
        for (RasterizerKind r : kRasterizers) {
            const Terms t = render_terms(r, shading);
            int worst = 0;
            for (std::size_t i = 0; i < t.sum.rgb.size(); ++i) {
                const int expected = std::min(255, t.ambient.rgb[i] + t.diffuse.rgb[i] + t.specular.rgb[i]);
                worst = std::max(worst, std::abs(int{t.sum.rgb[i]} - expected));
            }
            EXPECT_LE(worst, 1) << raster_name(r);
        }
}

TEST(SphereTerms, DiffuseAndSpecularFaceTheLight) {
    // The light is up and to the left of the camera: the lit side is the upper left, the highlight there too.
    for (app::Shading shading : {app::Shading::Phong, app::Shading::Gouraud}) {
        const Terms t = render_terms(RasterizerKind::Halfspace, shading);
        auto brightest = [](const app::Rgb8Image& image) {
            glm::ivec2 best{-1, -1};
            int value = -1;
            for (int y = 0; y < image.height; ++y)
                for (int x = 0; x < image.width; ++x)
                    if (const int v = pixel(image, x, y)[0]; v > value) { value = v; best = {x, y}; }
            return std::pair{best, value};
        };
        const auto [diffuse_at, diffuse_max] = brightest(t.diffuse);
        const auto [specular_at, specular_max] = brightest(t.specular);
        EXPECT_LT(diffuse_at.x, 64);
        EXPECT_LT(diffuse_at.y, 64);
        EXPECT_LT(specular_at.x, 64);
        EXPECT_LT(specular_at.y, 64);
        EXPECT_GE(diffuse_max, 200);
        EXPECT_GE(specular_max, shading == app::Shading::Phong ? 140 : 50) << "Ks = 0.6 at the highlight's centre; less where only vertices see it";
        // The specular term is white: equal channels everywhere.
        for (std::size_t i = 0; i < t.specular.rgb.size(); i += 3) {
            ASSERT_EQ(t.specular.rgb[i], t.specular.rgb[i + 1]);
            ASSERT_EQ(t.specular.rgb[i], t.specular.rgb[i + 2]);
        }
    }
}

// --- The two rasterizers -----------------------------------------------------------------------------------------

// Inside the shapes (pixels whose 3 x 3 neighbourhood both rasterizers cover) the two differ by where they put the
// vertices (scanline truncates them to whole pixels, halfspace keeps 1/256 of a pixel) and by their weights (the
// handout's line weights against exact barycentrics). That moves the picture by less than a pixel, so a scanline
// pixel lies within the range halfspace spans over the pixel's 3 x 3 neighbourhood, give or take the rounding and
// the weights. Measured: 0 bytes beyond it everywhere except the Gouraud sphere's highlight (2 alone, 3 in the sum),
// where the handout's weights, which are not barycentric, bend the steep vertex-colour plane of a few triangles. The
// raw difference reaches 14 on the per-fragment highlight, where the exponent 128 makes neighbours differ as much.
// The two rasterizers with the same interpolation (perspective-correct): the scanline one's own, affine, differs
// by design on anything not facing the eye.
TEST(Rasterizers, AgreeInTheInterior) {
    for (const Case& c : kCases) {
        app::Scene scene = load(c.scene);
        scene.settings.interpolation = app::Interpolation::PerspectiveCorrect;
        const app::Rgb8Image h = render(scene, RasterizerKind::Halfspace, c.shading), s = render(scene, RasterizerKind::Scanline, c.shading);
        const std::array<int, 3> background{raster::to_byte(scene.background.r), raster::to_byte(scene.background.g),
                                            raster::to_byte(scene.background.b)};
        auto covered = [&](const app::Rgb8Image& image, int x, int y) { return pixel(image, x, y) != background; };
        int worst = 0, beyond = 0;
        std::size_t interior = 0;
        for (int y = 1; y + 1 < h.height; ++y)
            for (int x = 1; x + 1 < h.width; ++x) {
                bool inside = true;
                for (int dy = -1; dy <= 1 && inside; ++dy)
                    for (int dx = -1; dx <= 1 && inside; ++dx) inside = covered(h, x + dx, y + dy) && covered(s, x + dx, y + dy);
                if (!inside) continue;
                ++interior;
                const std::array<int, 3> b = pixel(s, x, y);
                for (std::size_t k = 0; k < 3; ++k) {
                    int lo = 255, hi = 0;
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            const int v = pixel(h, x + dx, y + dy)[k];
                            lo = std::min(lo, v);
                            hi = std::max(hi, v);
                        }
                    worst = std::max(worst, std::abs(pixel(h, x, y)[k] - b[k]));
                    beyond = std::max(beyond, std::max(lo - b[k], b[k] - hi));
                }
            }
        std::cout << golden_name(c, RasterizerKind::Halfspace) << ": " << interior << " interior pixels, |halfspace - scanline| up to "
                  << worst << ", beyond the 3 x 3 range by " << beyond << "\n";
        EXPECT_GT(interior, c.scene == "handout_6_sphere_specular" ? 50u : 1000u) << c.scene;
        EXPECT_LE(beyond, 3) << golden_name(c, RasterizerKind::Halfspace);
        EXPECT_LE(worst, 16) << golden_name(c, RasterizerKind::Halfspace);
    }
}

// --- View modes ------------------------------------------------------------------------------------------------

app::Scene small_default() {
    app::Scene scene = app::default_scene();
    scene.width = 320;
    scene.height = 180;
    return scene;
}

std::size_t count_if_pixels(const app::Rgb8Image& image, auto&& predicate) {
    std::size_t n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += predicate(pixel(image, x, y)) ? 1 : 0;
    return n;
}

TEST(ViewModes, EveryModeDrawsTheDefaultScene) {
    const std::array<int, 3> background{raster::to_byte(0.08f), raster::to_byte(0.09f), raster::to_byte(0.11f)};
    const std::array<int, 3> white{255, 255, 255};
    for (RasterizerKind r : kRasterizers) {
        auto draw = [&](app::ViewMode view, app::DepthView depth = app::DepthView::Linear) {
            app::Scene scene = small_default();
            scene.settings.view = view;
            scene.settings.depth_view = depth;
            return render(scene, r);
        };
        const std::size_t total = 320u * 180u;
        const app::Rgb8Image shaded = draw(app::ViewMode::Shaded);
        const std::size_t covered = count_if_pixels(shaded, [&](auto c) { return c != background; });
        EXPECT_GT(covered, total / 4) << raster_name(r);
        EXPECT_LT(covered, total) << raster_name(r);

        const app::Rgb8Image wire = draw(app::ViewMode::Wireframe);
        const std::size_t wire_white = count_if_pixels(wire, [&](auto c) { return c == white; });
        const std::size_t wire_background = count_if_pixels(wire, [&](auto c) { return c == background; });
        EXPECT_GT(wire_white, total / 20) << raster_name(r);
        EXPECT_EQ(wire_white + wire_background, total) << "wireframe: only edges on the background";

        const app::Rgb8Image both = draw(app::ViewMode::ShadedWireframe);
        const std::size_t both_white = count_if_pixels(both, [&](auto c) { return c == white; });
        EXPECT_GT(both_white, total / 40) << raster_name(r);
        EXPECT_LT(both_white, wire_white) << "hidden edges stay hidden";
        EXPECT_GT(count_if_pixels(both, [&](auto c) { return c != white && c != background; }), total / 8);

        for (app::DepthView mapping : {app::DepthView::Linear, app::DepthView::Handout}) {
            const app::Rgb8Image depth = draw(app::ViewMode::Depth, mapping);
            int lo = 255, hi = 0;
            for (int y = 0; y < depth.height; ++y)
                for (int x = 0; x < depth.width; ++x) {
                    const std::array<int, 3> c = pixel(depth, x, y);
                    if (c == background) continue;
                    ASSERT_TRUE(c[0] == c[1] && c[1] == c[2]) << "depth is gray";
                    lo = std::min(lo, c[0]);
                    hi = std::max(hi, c[0]);
                }
            std::cout << raster_name(r) << " depth " << (mapping == app::DepthView::Linear ? "linear" : "handout") << ": gray " << lo
                      << ".." << hi << "\n";
            EXPECT_LT(lo, hi);
            if (mapping == app::DepthView::Linear) {
                EXPECT_GT(hi - lo, 150) << "linear stretches the covered range";
            }
        }

        const app::Rgb8Image normals = draw(app::ViewMode::Normals);
        // A surface facing the camera has a view-space normal with z > 0: blue above half.
        const std::size_t facing = count_if_pixels(normals, [&](auto c) { return c != background && c[2] >= 128; });
        EXPECT_GT(facing, total / 4) << raster_name(r);
        std::set<std::array<int, 3>> distinct;
        for (std::size_t i = 0; i < normals.rgb.size(); i += 3) distinct.insert({normals.rgb[i], normals.rgb[i + 1], normals.rgb[i + 2]});
        EXPECT_GT(distinct.size(), 1000u);

        const app::Rgb8Image overdraw = draw(app::ViewMode::Overdraw);
        // Red counts fragments, green and blue stay 0; the closed sphere, torus and cube are drawn twice or more.
        EXPECT_EQ(count_if_pixels(overdraw, [](auto c) { return c[1] != 0 || c[2] != 0; }), 0u);
        EXPECT_GT(count_if_pixels(overdraw, [](auto c) { return c[0] >= 1; }), total / 4) << raster_name(r);
        EXPECT_GT(count_if_pixels(overdraw, [](auto c) { return c[0] >= 2; }), total / 20) << raster_name(r);
    }
}

// Overdraw counts every fragment with culling and the depth test off: a closed convex surface is crossed twice by
// every ray through it, and halfspace draws each pixel centre on a shared edge exactly once.
TEST(ViewModes, OverdrawOfAClosedSphereIsZeroOrTwo) {
    app::Scene scene = load("handout_6_sphere_sum");
    scene.settings.view = app::ViewMode::Overdraw;
    for (RasterizerKind r : kRasterizers) {
        const app::Rgb8Image image = render(scene, r);
        std::map<int, std::size_t> histogram;
        for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
            ++histogram[image.rgb[i]];
            ASSERT_EQ(image.rgb[i + 1], 0);
            ASSERT_EQ(image.rgb[i + 2], 0);
        }
        std::cout << raster_name(r) << " overdraw:";
        for (const auto& [count, pixels] : histogram) std::cout << " " << count << "x" << pixels;
        std::cout << "\n";
        if (r == RasterizerKind::Halfspace) {
            for (const auto& [count, pixels] : histogram) EXPECT_TRUE(count == 0 || count == 2) << count << " fragments on " << pixels << " pixels";
            EXPECT_GT(histogram[2], 4000u);
        }
    }
}

// --- The "triangles" mesh kind ---------------------------------------------------------------------------------

std::string scene_error(const std::string& text) {
    try {
        app::parse_scene(text, "t.json");
    } catch (const app::InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(TrianglesKind, ErrorsNameTheKeyPath) {
    const std::string p = R"("positions": [[0, 0, -1], [1, 0, -1], [0, 1, -1]])";
    EXPECT_EQ(scene_error(R"({"meshes": [{"triangles": {)" + p + R"(, "indices": [[0, 1, 3]]}}]})"),
              "t.json: meshes[0].triangles.indices[0][2]: 3 outside 0..2");
    EXPECT_EQ(scene_error(R"({"meshes": [{"triangles": {)" + p + R"(, "colors": [[1, 0, 0]]}}]})"),
              "t.json: meshes[0].triangles.colors: expected 3 entries, one per position");
    EXPECT_EQ(scene_error(R"({"meshes": [{"triangles": {)" + p + R"(, "normals": [[0, 0, 1], [0, 0, 0], [0, 0, 1]]}}]})"),
              "t.json: meshes[0].triangles.normals[1]: expected a non-zero normal");
    EXPECT_EQ(scene_error(R"({"meshes": [{"triangles": {"positions": [[0, 0, -1], [1, 0, -1], [0, 1, -1], [1, 1, -1]]}}]})"),
              "t.json: meshes[0].triangles.positions: expected a multiple of 3 points without 'indices', got 4");
    EXPECT_EQ(scene_error(R"({"meshes": [{"builtin": "cube", "triangles": {)" + p + "}}]}"),
              "t.json: meshes[0]: give exactly one of 'builtin', 'file' or 'triangles'");
    EXPECT_EQ(scene_error(R"({"meshes": [{"triangles": {)" + p + R"(, "uv": []}}]})"), "t.json: meshes[0].triangles: unknown key 'uv'");
}

TEST(TrianglesKind, KeepsStreamsAndComputesMissingNormals) {
    const app::Scene scene = app::parse_scene(
        R"({"meshes": [{"triangles": {"positions": [[0, 0, -1], [1, 0, -1], [0, 1, -1]], "normals": [[0, 0, 2], [0, 0, 1], [0, 0, 1]]},
                        "translate": [0, 0, -1]},
                       {"triangles": {"positions": [[0, 0, 0], [0, 0, -1], [0, 1, 0], [5, 5, 5]], "indices": [[0, 1, 2]]}}]})",
        "t.json");
    ASSERT_EQ(scene.model.meshes.size(), 2u);
    const app::Mesh& a = scene.model.meshes[0];
    EXPECT_EQ(a.positions[1], glm::vec3(1, 0, -2));
    EXPECT_EQ(a.normals[0], glm::vec3(0, 0, 1)) << "renormalised";
    EXPECT_TRUE(a.colors.empty());
    const app::Mesh& b = scene.model.meshes[1];
    ASSERT_EQ(b.triangles.size(), 1u);
    EXPECT_NEAR(b.normals[0].x, 1.0f, 1e-6f) << "counter-clockwise (0,0,0), (0,0,-1), (0,1,0) faces +X";
}

}  // namespace

// [SECTION] Watertightness of the procedural meshes

namespace {

// The overdraw view of the app's own closed meshes from random outside views, both rasterizer thread counts: every
// pixel is crossed an even number of times (0 or 2 for the convex cube, up to 4 for the torus), so no pixel along a
// shared edge is missed or drawn twice, seams included (the cube's faces share positions, not indices).
void expect_even_overdraw(const app::Mesh& mesh, float min_distance, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), dist(min_distance, min_distance * 2.5f);
    app::Scene scene;
    scene.width = 83;
    scene.height = 59;
    scene.model.meshes.push_back(mesh);
    scene.settings.view = app::ViewMode::Overdraw;
    for (int trial = 0; trial < 30; ++trial) {
        scene.camera.azimuth_deg = glm::degrees(angle(rng));
        scene.camera.elevation_deg = glm::degrees(angle(rng)) / 4.5f - 40.0f;
        scene.camera.distance = dist(rng);
        scene.camera.target = glm::vec3(0.07f, -0.03f, 0.05f);
        scene.settings.threads = 1 + trial % 2;
        raster::Framebuffer frame;
        app::render_frame(scene, scene.camera, scene.settings, frame);
        int covered = 0;
        for (std::size_t i = 0; i < frame.color.size(); ++i) {
            const int c = frame.color.data()[i].r;
            ASSERT_EQ(c % 2, 0) << "overdraw " << c << " at pixel " << i << " in trial " << trial;
            covered += c > 0;
        }
        EXPECT_GT(covered, 100);
    }
}

}  // namespace

TEST(Watertight, RandomViewsOfTheCubeAndTorusGiveEvenOverdraw) {
    expect_even_overdraw(app::make_cube(2.0f), 3.0f, 5);
    app::Mesh torus = app::make_torus(1.0f, 0.25f, 48, 24);
    app::apply_rotation(torus, {1, 0, 0}, 0.7f);
    expect_even_overdraw(torus, 2.5f, 7);
}

// [SECTION] Extreme cameras

namespace {

struct Rendered {
    app::Rgb8Image image;
    app::FrameStats stats;
};

Rendered render_with(app::CameraSettings camera) {
    app::Scene scene = app::default_scene();
    scene.width = 320;
    scene.height = 180;
    raster::Framebuffer frame;
    Rendered r;
    r.stats = app::render_frame(scene, camera, scene.settings, frame);
    r.image = app::to_rgb8(frame.color);
    return r;
}

double fraction_off(const app::Rgb8Image& a, const app::Rgb8Image& b) {
    std::size_t off = 0;
    for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
        int d = 0;
        for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a.rgb[i + c]} - int{b.rgb[i + c]}));
        off += d > 1;
    }
    return static_cast<double>(off) / static_cast<double>(a.rgb.size() / 3);
}

}  // namespace

// Stiff depth ranges, extreme fields of view and distances, straight up and down: every triangle is still accounted
// for, nothing crashes, and a near plane 10^5 times closer with a far plane at 10^30 (a depth range of 10^36, where
// float window depth keeps only a few steps between the objects) still draws nearly the same picture.
TEST(ExtremeCameras, StiffDepthRangesAndExtremeAnglesStayConsistent) {
    const app::CameraSettings base = app::default_scene().camera;
    const Rendered reference = render_with(base);
    // Each triangle is drawn, culled or dropped by the clipper, and the dropped ones are among those clipped.
    auto consistent = [](const app::FrameStats& s) {
        ASSERT_LE(s.triangles_drawn + s.triangles_culled, s.triangles_in);
        EXPECT_LE(s.triangles_in - s.triangles_drawn - s.triangles_culled, s.triangles_clipped);
    };
    auto checked = [&](const app::CameraSettings& camera) {
        Rendered r = render_with(camera);
        consistent(r.stats);
        return r;
    };
    app::CameraSettings stiff = base;
    stiff.near_plane = 1e-6f;
    stiff.far_plane = 1e30f;
    const Rendered s = checked(stiff);
    EXPECT_LT(fraction_off(reference.image, s.image), 0.01);

    // A 0.01 degree view at the target sees the torus's tube fill the frame; at 179 degrees the scene is a speck in
    // the middle, still drawn.
    app::CameraSettings narrow = base, wide = base;
    narrow.fov_deg = 0.01f;
    wide.fov_deg = 179.0f;
    const Rendered n = checked(narrow), w = checked(wide);
    EXPECT_EQ(n.stats.fragments_shaded, 320u * 180u);
    EXPECT_GT(w.stats.fragments_shaded, 0u);
    EXPECT_LT(w.stats.fragments_shaded, 100u);
    app::CameraSettings far_away = base;
    far_away.distance = 1e6f;
    far_away.far_plane = 1e9f;
    EXPECT_EQ(render_with(far_away).stats.fragments_shaded, 0u);  // the scene is far below a pixel there
    for (float elevation : {-90.0f, 90.0f}) {
        app::CameraSettings pole = base;
        pole.elevation_deg = elevation;
        EXPECT_GT(render_with(pole).stats.fragments_shaded, 1000u);
    }
    // Orthographic, 10^-6 high: the frame is inside what covers the target; 10^6 high: the scene is below a pixel.
    app::CameraSettings tiny = base, huge = base;
    tiny.perspective = huge.perspective = false;
    tiny.ortho_height = 1e-6f;
    huge.ortho_height = 1e6f;
    const Rendered t = checked(tiny), h = checked(huge);
    EXPECT_EQ(t.stats.fragments_shaded, 320u * 180u);
    EXPECT_LE(h.stats.fragments_shaded, 4u);
}
