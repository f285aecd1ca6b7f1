// The image does not depend on the thread count: every case is drawn on 1 thread, then on 2, 3, 5 and 8, and the
// colour and depth buffers must be byte-identical (depth compared bit for bit, so -0 / +0 or two NaNs would differ).
// The framebuffer is cut into bands (raster/draw.h): with one thread there is one band, with more there are
// min(8 threads, height / 16) of them, so each thread count puts band edges elsewhere and any rasterizer, depth or
// ordering state that leaks across a band edge shows up here. The matrix goes through the shared render loop
// (app::render_frame with RenderSettings::threads): every shading, every view, textures with every filter, both
// rasterizers, lines and points, culling off, near-plane clipping, both interpolations, depth ties inside one draw,
// an odd size (333 x 257: 16 bands on 2 to 8 threads) and a tall one (141 x 1031: 16, 24, 40 and 64 bands),
// multisampling at each count (per pixel and per sample, textured, with lines, overdraw) and reversed-Z; and a
// big sphere (160k triangles at 512 x 384: 16 or 24 bands) through raster::draw directly with DrawState::threads.
// Each case also checks that it drew something, so it cannot pass on an empty frame. The --aov buffers get the same
// matrix, smaller (AovDeterminism).
#include "app/render/aov.h"
#include "app/render/renderer.h"
#include "app/scene/camera.h"
#include "app/scene/default_scene.h"
#include "app/scene/model_textures.h"
#include "app/scene/procedural_meshes.h"
#include "raster/draw.h"
#include "shaders_cpu/phong.h"

#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using app::Filter;
using app::Interpolation;
using app::RasterizerKind;
using app::Shading;
using app::ViewMode;

constexpr int kOddWidth = 333, kOddHeight = 257;
constexpr int kTallWidth = 141, kTallHeight = 1031;
const int kThreadCounts[] = {2, 3, 5, 8};  // each compared with 1 thread

struct Frame {
    raster::Framebuffer fb;
    raster::Rgba8 background;  // what the frame was cleared to
};

// Draws the case's frame on `threads` threads. Built once per case (meshes, textures), then called per thread count.
using Renderer = std::function<Frame(int threads)>;

struct Case {
    std::string name;
    std::function<Renderer()> prepare;
    double min_color_fraction = 0.05;  // of the pixels, differing from the background on 1 thread
    double min_depth_fraction = 0.05;  // of the pixels, depth written (< 1) on 1 thread; 0 where nothing writes depth
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string rgba(const raster::Rgba8& c) {
    std::ostringstream s;
    s << "(" << int{c.r} << ", " << int{c.g} << ", " << int{c.b} << ", " << int{c.a} << ")";
    return s.str();
}

// Empty when both frames are byte-identical; otherwise the first differing pixel (row-major) of colour and of depth,
// with how many pixels differ in each.
std::string difference(const raster::Framebuffer& want, const raster::Framebuffer& got) {
    if (want.width() != got.width() || want.height() != got.height()) {
        std::ostringstream s;
        s << "size " << got.width() << " x " << got.height() << ", want " << want.width() << " x " << want.height();
        return s.str();
    }
    const int w = want.width();
    const std::size_t n = want.color.size();
    std::ostringstream s;
    std::size_t color_diffs = 0, first_color = n;
    for (std::size_t i = 0; i < n; ++i) {
        const raster::Rgba8& a = want.color.data()[i];
        const raster::Rgba8& b = got.color.data()[i];
        if (std::memcmp(&a, &b, sizeof a) != 0) {
            if (color_diffs++ == 0) first_color = i;
        }
    }
    if (color_diffs) {
        const int x = static_cast<int>(first_color % static_cast<std::size_t>(w)), y = static_cast<int>(first_color / static_cast<std::size_t>(w));
        s << "colour differs at " << color_diffs << " pixels, first at (" << x << ", " << y << "): " << rgba(got.color.data()[first_color])
          << ", on 1 thread " << rgba(want.color.data()[first_color]) << ". ";
    }
    std::size_t depth_diffs = 0, first_depth = n;
    for (std::size_t i = 0; i < n; ++i) {
        if (std::bit_cast<std::uint32_t>(want.depth.data()[i]) != std::bit_cast<std::uint32_t>(got.depth.data()[i])) {
            if (depth_diffs++ == 0) first_depth = i;
        }
    }
    if (depth_diffs) {
        const int x = static_cast<int>(first_depth % static_cast<std::size_t>(w)), y = static_cast<int>(first_depth / static_cast<std::size_t>(w));
        const float a = want.depth.data()[first_depth], b = got.depth.data()[first_depth];
        s.precision(9);
        s << "depth differs at " << depth_diffs << " pixels, first at (" << x << ", " << y << "): " << b << " (0x" << std::hex
          << std::bit_cast<std::uint32_t>(b) << "), on 1 thread " << std::dec << a << " (0x" << std::hex << std::bit_cast<std::uint32_t>(a)
          << std::dec << ").";
    }
    return s.str();
}

std::size_t pixels_not_background(const Frame& f) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < f.fb.color.size(); ++i)
        if (std::memcmp(&f.fb.color.data()[i], &f.background, sizeof f.background) != 0) ++count;
    return count;
}

std::size_t depth_written(const Frame& f) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < f.fb.depth.size(); ++i)
        if (f.fb.depth.data()[i] < 1.0f) ++count;
    return count;
}

// ---- Scenes, through the shared render loop ---------------------------------------------------------------------

struct SceneOptions {
    Shading shading = Shading::Phong;
    ViewMode view = ViewMode::Shaded;
    RasterizerKind rasterizer = RasterizerKind::Halfspace;
    app::DepthView depth_view = app::DepthView::Linear;
    bool cull_back = true;
    Interpolation interpolation = Interpolation::RasterizersOwn;
};

void apply(const SceneOptions& o, app::Scene& scene) {
    scene.settings.shading = o.shading;
    scene.settings.view = o.view;
    scene.settings.rasterizer = o.rasterizer;
    scene.settings.depth_view = o.depth_view;
    scene.settings.cull_back = o.cull_back;
    scene.settings.interpolation = o.interpolation;
}

// The built-in scene (sphere in a tilted torus, cube, floor; vertex colours) at the odd size.
app::Scene odd_default_scene() {
    app::Scene scene = app::default_scene();
    scene.width = kOddWidth;
    scene.height = kOddHeight;
    return scene;
}

// The built-in scene with a checker on every mesh; the cube and the floor lose their vertex colours, so that both
// the texture-only and the texture-times-vertex-colour shaders draw. The floor at a grazing angle spans many mip
// levels. `filter` replaces the material's own.
app::Scene textured_scene(Filter filter, bool srgb_texture = false) {
    app::Scene scene = odd_default_scene();
    scene.model.meshes[2].colors.clear();  // cube
    scene.model.meshes[3].colors.clear();  // floor
    app::TextureImage checker = app::make_checker_image(16, 256, {0.9f, 0.85f, 0.2f}, {0.15f, 0.3f, 0.8f});
    checker.srgb = srgb_texture;
    app::set_albedo_texture(scene.model, std::move(checker), "checker");
    scene.settings.filter = filter;
    scene.settings.override_filter = true;
    return scene;
}

// A coloured helix of lines around the sphere (partly behind it, so the depth test between lines and surfaces
// matters), points at its vertices and a few on their own, and a line that runs past the eye (clipped at w = 0).
app::Scene lines_points_scene() {
    app::Scene scene = odd_default_scene();
    app::Mesh helix;
    constexpr int kSteps = 160;
    for (int i = 0; i <= kSteps; ++i) {
        const float t = static_cast<float>(i) / kSteps;
        const float a = t * 6.0f * 6.2831853f;
        helix.positions.push_back({0.8f * std::cos(a), -0.9f + 1.8f * t, 0.8f * std::sin(a)});
        helix.colors.push_back({t, 1.0f - t, 0.5f + 0.5f * std::sin(a)});
        if (i > 0) helix.lines.push_back({static_cast<unsigned>(i - 1), static_cast<unsigned>(i)});
        if (i % 4 == 0) helix.points.push_back(static_cast<std::uint32_t>(i));
    }
    const auto add = [&](glm::vec3 p, glm::vec3 c) {
        helix.positions.push_back(p);
        helix.colors.push_back(c);
        return static_cast<unsigned>(helix.positions.size() - 1);
    };
    const glm::vec3 eye = app::eye_position(scene.camera);
    const unsigned a = add({-2.5f, 0.3f, -1.0f}, {1, 1, 1}), b = add(eye * 1.5f, {1, 0, 1});  // from behind the scene to past the eye
    helix.lines.push_back({a, b});
    for (float x = -2.0f; x <= 2.0f; x += 0.25f) helix.points.push_back(add({x, 1.1f, 0.0f}, {0, 1, 1}));
    scene.model.meshes.push_back(std::move(helix));
    return scene;
}

// The floor drawn twice in one mesh, the copy in another colour: every floor pixel is a depth tie that the first
// triangle wins (less-than), so the image shows whether each band kept the submission order.
app::Scene z_fight_scene() {
    app::Scene scene = odd_default_scene();
    app::Mesh& floor = scene.model.meshes[3];
    const auto n = static_cast<unsigned>(floor.positions.size());
    const std::size_t triangles = floor.triangles.size();
    for (unsigned i = 0; i < n; ++i) {
        floor.positions.push_back(floor.positions[i]);
        floor.normals.push_back(floor.normals[i]);
        floor.uvs.push_back(floor.uvs[i]);
        floor.colors.push_back({0.2f, 0.8f, 0.3f});
    }
    for (std::size_t t = 0; t < triangles; ++t) floor.triangles.push_back(floor.triangles[t] + glm::uvec3(n));
    return scene;
}

Case scene_case(std::string name, std::function<app::Scene()> build, double min_color = 0.05, double min_depth = 0.05) {
    Case c;
    c.name = std::move(name);
    c.prepare = [build = std::move(build)]() -> Renderer {
        auto scene = std::make_shared<const app::Scene>(build());
        // The background as the render loop leaves it (black for overdraw, sRGB-encoded with srgb): the same frame
        // without the model.
        app::Scene empty = *scene;
        empty.model = {};
        raster::Framebuffer blank;
        app::render_frame(empty, empty.camera, empty.settings, blank);
        const raster::Rgba8 background = blank.color(0, 0);
        return [scene, background](int threads) {
            app::RenderSettings settings = scene->settings;
            settings.threads = threads;
            Frame f;
            app::render_frame(*scene, scene->camera, settings, f.fb);
            f.background = background;
            return f;
        };
    };
    c.min_color_fraction = min_color;
    c.min_depth_fraction = min_depth;
    return c;
}

Case options_case(std::string name, std::function<app::Scene()> build, SceneOptions o, double min_color = 0.05, double min_depth = 0.05) {
    return scene_case(std::move(name), [build = std::move(build), o] {
        app::Scene scene = build();
        apply(o, scene);
        return scene;
    }, min_color, min_depth);
}

const char* name_of(Shading s) {
    switch (s) {
        case Shading::Unlit: return "Unlit";
        case Shading::Flat: return "Flat";
        case Shading::Gouraud: return "Gouraud";
        case Shading::Phong: return "Phong";
        case Shading::Blinn: return "Blinn";
    }
    return "?";
}
const char* name_of(RasterizerKind r) { return r == RasterizerKind::Halfspace ? "Halfspace" : "Scanline"; }
const char* name_of(Filter f) {
    switch (f) {
        case Filter::Nearest: return "Nearest";
        case Filter::Bilinear: return "Bilinear";
        case Filter::Trilinear: return "Trilinear";
    }
    return "?";
}

// ---- A big mesh through raster::draw directly ----------------------------------------------------------------------

struct BigSphereOptions {
    raster::Rasterizer rasterizer = raster::Rasterizer::Halfspace;
    raster::PolygonMode polygon_mode = raster::PolygonMode::Fill;
    bool depth_test = true;
    raster::Cull cull = raster::Cull::Back;
};

// make_uv_sphere(200, 400): 80k vertices (20 vertex chunks), 160k triangles, most of them a pixel or less, filling
// most of a 512 x 384 frame (16 or 24 bands); Phong per fragment with a light off to the side.
Case big_sphere_case(std::string name, BigSphereOptions o, double min_depth = 0.3) {
    Case c;
    c.name = std::move(name);
    c.prepare = [o]() -> Renderer {
        auto mesh = std::make_shared<const app::Mesh>(app::make_uv_sphere(200, 400, 1.0f));
        return [mesh, o](int threads) {
            constexpr int kW = 512, kH = 384;
            const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), glm::vec3(1.0f, 0.3f, 0.2f));
            const glm::mat4 view = glm::lookAt(glm::vec3(0.25f, 0.15f, 1.9f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
            app::CameraSettings camera;
            shaders::PhongShader<shaders::Albedo::Uniform> shader;
            shader.mesh = {mesh->positions, mesh->normals, mesh->colors, mesh->uvs, mesh->triangles};
            shader.transforms = shaders::Transforms::make(view * model, app::clip_from_view(camera, static_cast<float>(kW) / kH));
            shader.base_color = {0.8f, 0.5f, 0.3f};
            shader.lighting.light.position_view = {2.0f, 2.5f, 1.0f};
            raster::DrawState state;
            state.threads = threads;
            state.rasterizer = o.rasterizer;
            state.polygon_mode = o.polygon_mode;
            state.depth_test = o.depth_test;
            state.cull = o.cull;
            state.line_color = {0.1f, 1.0f, 0.4f};
            Frame f;
            f.background = raster::to_rgba8(raster::Color(0.05f, 0.05f, 0.1f));
            f.fb.resize(kW, kH);
            f.fb.clear(raster::Color(0.05f, 0.05f, 0.1f));
            raster::draw(shader, static_cast<std::uint32_t>(mesh->positions.size()), mesh->triangles, state, f.fb);
            return f;
        };
    };
    c.min_color_fraction = 0.3;
    c.min_depth_fraction = min_depth;
    return c;
}

// ---- The matrix --------------------------------------------------------------------------------------------------

std::vector<Case> all_cases() {
    std::vector<Case> cases;
    const RasterizerKind kRasterizers[] = {RasterizerKind::Halfspace, RasterizerKind::Scanline};

    for (RasterizerKind r : kRasterizers) {
        const std::string rn = name_of(r);
        // Every shading, shaded view.
        for (Shading s : {Shading::Unlit, Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Blinn})
            cases.push_back(options_case(std::string("Shading_") + name_of(s) + "_" + rn, odd_default_scene, {.shading = s, .rasterizer = r}));

        // Every other view (Phong where the view shades). Lines write no depth; overdraw neither tests nor writes it.
        cases.push_back(options_case("View_Wireframe_" + rn, odd_default_scene, {.view = ViewMode::Wireframe, .rasterizer = r}, 0.05, 0.0));
        cases.push_back(options_case("View_ShadedWireframe_" + rn, odd_default_scene, {.view = ViewMode::ShadedWireframe, .rasterizer = r}));
        cases.push_back(options_case("View_DepthLinear_" + rn, odd_default_scene,
                                     {.view = ViewMode::Depth, .rasterizer = r, .depth_view = app::DepthView::Linear}));
        cases.push_back(options_case("View_DepthHandout_" + rn, odd_default_scene,
                                     {.view = ViewMode::Depth, .rasterizer = r, .depth_view = app::DepthView::Handout}));
        cases.push_back(options_case("View_Normals_" + rn, odd_default_scene, {.view = ViewMode::Normals, .rasterizer = r}));
        cases.push_back(options_case("View_Overdraw_" + rn, odd_default_scene, {.view = ViewMode::Overdraw, .rasterizer = r}, 0.05, 0.0));

        // Textures, each filter.
        for (Filter f : {Filter::Nearest, Filter::Bilinear, Filter::Trilinear})
            cases.push_back(options_case(std::string("Texture_") + name_of(f) + "_" + rn, [f] { return textured_scene(f); }, {.rasterizer = r}));

        // Interpolation forced either way, on the textured scene where it shows most.
        cases.push_back(options_case("Interpolation_PerspectiveCorrect_" + rn, [] { return textured_scene(Filter::Bilinear); },
                                     {.rasterizer = r, .interpolation = Interpolation::PerspectiveCorrect}));
        cases.push_back(options_case("Interpolation_Affine_" + rn, [] { return textured_scene(Filter::Bilinear); },
                                     {.rasterizer = r, .interpolation = Interpolation::Affine}));

        // Culling off: back faces reach the rasterizer and the depth test, in submission order.
        cases.push_back(options_case("CullOff_" + rn, odd_default_scene, {.rasterizer = r, .cull_back = false}));

        // The eye close in: the floor crosses the near plane and the guard band, the clipper cuts it into fans.
        cases.push_back(options_case("NearClip_CullOff_" + rn, [] {
            app::Scene scene = odd_default_scene();
            scene.camera.distance = 1.1f;
            scene.camera.near_plane = 0.25f;
            return scene;
        }, {.rasterizer = r, .cull_back = false}));

        // Depth ties inside one draw: the order within each band must be the submission order.
        cases.push_back(options_case("ZFight_SameMesh_" + rn, z_fight_scene, {.rasterizer = r}));

        // Lines and points with the triangles, in each view that shows them.
        cases.push_back(options_case("LinesPoints_Shaded_" + rn, lines_points_scene, {.rasterizer = r}));
        cases.push_back(options_case("LinesPoints_Wireframe_" + rn, lines_points_scene, {.view = ViewMode::Wireframe, .rasterizer = r}, 0.05, 0.0));
        cases.push_back(options_case("LinesPoints_ShadedWireframe_" + rn, lines_points_scene, {.view = ViewMode::ShadedWireframe, .rasterizer = r}));

        // Tall and narrow: 64 bands on 8 threads, 40 on 5, 24 on 3, 16 on 2, each with its own band edges.
        cases.push_back(options_case("Tall_Textured_" + rn, [] {
            app::Scene scene = textured_scene(Filter::Trilinear);
            scene.width = kTallWidth;
            scene.height = kTallHeight;
            return scene;
        }, {.shading = Shading::Blinn, .rasterizer = r}));
    }

    // Textured with the other shadings (the textured shaders are their own types).
    for (Shading s : {Shading::Unlit, Shading::Flat, Shading::Gouraud, Shading::Blinn})
        cases.push_back(options_case(std::string("Texture_Trilinear_") + name_of(s) + "_Halfspace", [] { return textured_scene(Filter::Trilinear); },
                                     {.shading = s}));
    // More of the matrix on the tall frame, where every thread count has its own band edges.
    const auto tall = [](app::Scene (*build)()) {
        return [build] {
            app::Scene scene = build();
            scene.width = kTallWidth;
            scene.height = kTallHeight;
            return scene;
        };
    };
    cases.push_back(options_case("Tall_ShadedWireframe_Halfspace", tall(odd_default_scene), {.view = ViewMode::ShadedWireframe}));
    cases.push_back(options_case("Tall_Wireframe_Scanline", tall(odd_default_scene),
                                 {.view = ViewMode::Wireframe, .rasterizer = RasterizerKind::Scanline}, 0.05, 0.0));
    cases.push_back(options_case("Tall_DepthHandout_Halfspace", tall(odd_default_scene),
                                 {.view = ViewMode::Depth, .depth_view = app::DepthView::Handout}));
    cases.push_back(options_case("Tall_Overdraw_Scanline", tall(odd_default_scene),
                                 {.view = ViewMode::Overdraw, .rasterizer = RasterizerKind::Scanline}, 0.05, 0.0));
    cases.push_back(options_case("Tall_LinesPoints_ShadedWireframe_CullOff_Halfspace", tall(lines_points_scene),
                                 {.view = ViewMode::ShadedWireframe, .cull_back = false}));
    cases.push_back(scene_case("Orthographic_Shaded_Halfspace", [] {
        app::Scene scene = odd_default_scene();
        scene.camera.perspective = false;
        scene.camera.ortho_height = 3.5f;
        return scene;
    }));
    cases.push_back(scene_case("Orthographic_DepthLinear_Scanline", [] {
        app::Scene scene = odd_default_scene();
        scene.camera.perspective = false;
        scene.camera.ortho_height = 3.5f;
        scene.settings.view = ViewMode::Depth;
        scene.settings.rasterizer = RasterizerKind::Scanline;
        return scene;
    }));
    cases.push_back(scene_case("Srgb_Texture_Trilinear_Halfspace", [] {
        app::Scene scene = textured_scene(Filter::Trilinear, /*srgb_texture=*/true);
        scene.settings.srgb = true;
        return scene;
    }));

    // Multisampling (each count, per pixel and per sample) and reversed-Z.
    const auto with = [](app::Scene (*build)(), int msaa, bool per_sample, app::DepthMode depth = app::DepthMode::Standard) {
        return [build, msaa, per_sample, depth] {
            app::Scene scene = build();
            scene.settings.msaa = msaa;
            scene.settings.sample_shading = per_sample;
            scene.settings.depth = depth;
            return scene;
        };
    };
    cases.push_back(scene_case("Msaa2_ZFight_Halfspace", with(z_fight_scene, 2, false)));
    cases.push_back(scene_case("Msaa4_Shaded_Halfspace", with(odd_default_scene, 4, false)));
    cases.push_back(scene_case("Msaa4_SampleShading_Halfspace", with(odd_default_scene, 4, true)));
    cases.push_back(scene_case("Msaa8_Texture_Trilinear_Halfspace", [] {
        app::Scene scene = textured_scene(Filter::Trilinear);
        scene.settings.msaa = 8;
        return scene;
    }));
    cases.push_back(scene_case("Msaa16_LinesPoints_ShadedWireframe_Halfspace", [] {
        app::Scene scene = lines_points_scene();
        scene.settings.msaa = 16;
        scene.settings.view = ViewMode::ShadedWireframe;
        return scene;
    }));
    cases.push_back(scene_case("Msaa4_Overdraw_Halfspace", [] {
        app::Scene scene = odd_default_scene();
        scene.settings.msaa = 4;
        scene.settings.view = ViewMode::Overdraw;
        return scene;
    }, 0.05, 0.0));
    cases.push_back(scene_case("Tall_Msaa4_Texture_Blinn_Halfspace", [] {
        app::Scene scene = textured_scene(Filter::Bilinear);
        scene.width = kTallWidth;
        scene.height = kTallHeight;
        scene.settings.msaa = 4;
        scene.settings.shading = Shading::Blinn;
        return scene;
    }));
    cases.push_back(scene_case("ReversedDepth_Shaded_Halfspace", with(odd_default_scene, 1, false, app::DepthMode::Reversed)));
    cases.push_back(scene_case("ReversedDepth_InfiniteFar_NearClip_CullOff_Scanline", [] {
        app::Scene scene = odd_default_scene();
        scene.camera.distance = 1.1f;
        scene.camera.near_plane = 0.25f;
        scene.camera.infinite_far = true;
        scene.settings.depth = app::DepthMode::Reversed;
        scene.settings.rasterizer = RasterizerKind::Scanline;
        scene.settings.cull_back = false;
        return scene;
    }));
    cases.push_back(scene_case("ReversedDepth_Msaa4_LinesPoints_Halfspace", with(lines_points_scene, 4, false, app::DepthMode::Reversed)));

    // The big mesh, drawn by raster::draw itself.
    cases.push_back(big_sphere_case("BigSphere_Phong_Halfspace", {}));
    cases.push_back(big_sphere_case("BigSphere_Phong_Scanline", {.rasterizer = raster::Rasterizer::Scanline}));
    cases.push_back(big_sphere_case("BigSphere_FillAndLine_Halfspace", {.polygon_mode = raster::PolygonMode::FillAndLine}));
    // No depth test and no culling: the last triangle drawn wins each pixel, so the order within a band must be the
    // submission order whatever the bands are.
    cases.push_back(big_sphere_case("BigSphere_NoDepthCullOff_Halfspace", {.depth_test = false, .cull = raster::Cull::None}, 0.0));
    cases.push_back(big_sphere_case("BigSphere_NoDepthCullOff_Scanline",
                                    {.rasterizer = raster::Rasterizer::Scanline, .depth_test = false, .cull = raster::Cull::None}, 0.0));
    return cases;
}

class ThreadDeterminism : public testing::TestWithParam<Case> {};

TEST_P(ThreadDeterminism, SameBytesOnEveryThreadCount) {
    const Case& c = GetParam();
    const Renderer render = c.prepare();
    const Frame one = render(1);
    const double pixels = static_cast<double>(one.fb.color.size());
    ASSERT_GT(pixels, 0.0);
    // Not vacuous: the case drew something, and wrote depth where it should.
    const std::size_t drawn = pixels_not_background(one), depth = depth_written(one);
    ASSERT_GT(static_cast<double>(drawn), c.min_color_fraction * pixels)
        << c.name << ": only " << drawn << " of " << one.fb.color.size() << " pixels differ from the background on 1 thread";
    if (c.min_depth_fraction > 0.0) {
        ASSERT_GT(static_cast<double>(depth), c.min_depth_fraction * pixels)
            << c.name << ": only " << depth << " of " << one.fb.depth.size() << " pixels have depth written on 1 thread";
    }
    for (int threads : kThreadCounts) {
        const Frame many = render(threads);
        const std::string diff = difference(one.fb, many.fb);
        EXPECT_TRUE(diff.empty()) << c.name << " (" << one.fb.width() << " x " << one.fb.height() << ") on " << threads
                                  << " threads differs from 1 thread: " << diff;
    }
}

INSTANTIATE_TEST_SUITE_P(Matrix, ThreadDeterminism, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& param) { return param.param.name; });

// The --aov buffers too: every buffer bit for bit, at 1 and 4 samples, both rasterizers and both depth modes.
struct AovCase {
    std::string name;
    std::function<app::Scene()> scene;
};
void PrintTo(const AovCase& c, std::ostream* os) { *os << c.name; }

template <class T>
bool same_bits(const raster::Image<T>& a, const raster::Image<T>& b) {
    return a.width() == b.width() && a.height() == b.height() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

class AovDeterminism : public testing::TestWithParam<AovCase> {};

TEST_P(AovDeterminism, SameBuffersOnEveryThreadCount) {
    app::Scene scene = GetParam().scene();
    app::AovSet all;
    for (const auto& [name, aov] : app::kAovNames) all.add(aov);
    const auto render = [&](int threads) {
        scene.settings.threads = threads;
        raster::Framebuffer colour;
        app::render_frame(scene, scene.camera, scene.settings, colour);
        return app::render_aovs(scene, scene.camera, scene.settings, colour, all);
    };
    const app::AovBuffers one = render(1);
    std::size_t covered = 0;
    for (std::size_t i = 0; i < one.covered.size(); ++i) covered += one.covered.data()[i];
    ASSERT_GT(covered, one.covered.size() / 20) << "the case covers too little to test";
    for (int threads : kThreadCounts) {
        const app::AovBuffers many = render(threads);
        EXPECT_TRUE(same_bits(one.covered, many.covered)) << threads << " threads: coverage";
        EXPECT_TRUE(same_bits(one.depth, many.depth)) << threads << " threads: depth";
        EXPECT_TRUE(same_bits(one.normal, many.normal)) << threads << " threads: normal";
        EXPECT_TRUE(same_bits(one.position, many.position)) << threads << " threads: position";
        EXPECT_TRUE(same_bits(one.uv, many.uv)) << threads << " threads: uv";
        EXPECT_TRUE(same_bits(one.mesh_id, many.mesh_id)) << threads << " threads: mesh_id";
        EXPECT_TRUE(same_bits(one.triangle_id, many.triangle_id)) << threads << " threads: triangle_id";
    }
}

INSTANTIATE_TEST_SUITE_P(Matrix, AovDeterminism,
                         testing::Values(AovCase{"Odd_Halfspace", odd_default_scene},
                                         AovCase{"Odd_Msaa4_Halfspace", [] {
                                                     app::Scene scene = odd_default_scene();
                                                     scene.settings.msaa = 4;
                                                     return scene;
                                                 }},
                                         AovCase{"Odd_Msaa4_ReversedDepth", [] {
                                                     app::Scene scene = odd_default_scene();
                                                     scene.settings.msaa = 4;
                                                     scene.settings.depth = app::DepthMode::Reversed;
                                                     return scene;
                                                 }},
                                         AovCase{"Tall_Textured_Msaa8", [] {
                                                     app::Scene scene = textured_scene(Filter::Bilinear);
                                                     scene.width = kTallWidth;
                                                     scene.height = kTallHeight;
                                                     scene.settings.msaa = 8;
                                                     return scene;
                                                 }},
                                         AovCase{"Odd_Scanline_CullOff", [] {
                                                     app::Scene scene = odd_default_scene();
                                                     scene.settings.rasterizer = RasterizerKind::Scanline;
                                                     scene.settings.cull_back = false;
                                                     return scene;
                                                 }}),
                         [](const testing::TestParamInfo<AovCase>& param) { return param.param.name; });

}  // namespace
