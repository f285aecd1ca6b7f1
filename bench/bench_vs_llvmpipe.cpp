// rendu's halfspace rasterizer against OpenGL on Mesa's llvmpipe (tests/glref) on the same scenes: same meshes,
// matrices, light, resolution and shading, two threads each (the 1024x1024 cases also run rendu on one thread, named
// rendu_threads:<n>). Each iteration draws one frame with each, so a change in the machine's load hits both alike;
// the counters give each one's ms per frame and their ratio.
#include "app/io/obj_loader.h"
#include "app/scene/camera.h"
#include "app/scene/default_scene.h"
#include "app/scene/mesh_bounds.h"
#include "app/scene/mesh_transform.h"
#include "app/scene/procedural_meshes.h"
#include "raster/draw.h"
#include "raster/isa.h"
#include "raster/multisample.h"
#include "raster/tile_clear.h"
#include "shaders_cpu/gouraud.h"
#include "shaders_cpu/phong.h"
#include "tests/glref/gl_reference.h"

#include <benchmark/benchmark.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kRenduThreads = 2;  // the 1280x720 and 640x480 cases; the 1024x1024 ones name theirs
constexpr const char* kLlvmpipeThreads = "2";  // LP_NUM_THREADS, unless the caller set it

struct Resolution {
    int width, height;
};

enum class Mode { Gouraud, Phong };

// [SECTION] Scenes: a mesh in world space and the camera and light that both renderers get.

struct BenchScene {
    std::string name;
    app::Mesh mesh;
    app::CameraSettings camera;
    glm::vec3 light_world{0.0f};
    bool headlight = true;
};

BenchScene sphere_scene(const std::string& name, int stacks, int slices) {
    BenchScene s;
    s.name = name;
    s.mesh = app::make_uv_sphere(stacks, slices, 1.0f);
    s.camera.azimuth_deg = 15.0f;
    s.camera.elevation_deg = 20.0f;
    s.camera.distance = 2.5f;
    return s;
}

// The built-in scene's four meshes as one (world space, vertex colours from their fills), its camera and its light.
BenchScene default_scene_flattened() {
    const app::Scene scene = app::default_scene();
    BenchScene s;
    s.name = "default_scene";
    s.mesh = app::flatten(scene.model);
    s.camera = scene.camera;
    s.headlight = scene.settings.light.headlight;
    s.light_world = scene.settings.light.position;
    return s;
}

const std::vector<BenchScene>& scenes() {
    // ~100k triangles and ~1k triangles covering the same pixels: per-triangle against per-pixel cost.
    static const std::vector<BenchScene> all = {sphere_scene("sphere100k", 160, 320), sphere_scene("sphere1k", 16, 32),
                                                default_scene_flattened()};
    return all;
}

constexpr const char* kBunnyPath = "/usr/share/glmark2/models/bunny.obj";  // Debian's glmark2-data

// The Stanford bunny (34,835 vertices, 69,666 triangles, no normals in the file) as the app loads it: app/io's OBJ
// loader, then area-weighted vertex normals (model_loader's rule for meshes without them), fitted to the unit sphere
// and framed to fill most of a square view. Nothing (and a line on stderr) if the file is missing or unreadable.
std::optional<BenchScene> bunny_scene() {
    if (!std::filesystem::exists(kBunnyPath)) {
        std::fprintf(stderr, "bench_vs_llvmpipe: no %s (Debian's glmark2-data), the bunny cases are skipped\n", kBunnyPath);
        return std::nullopt;
    }
    BenchScene s;
    s.name = "bunny";
    try {
        app::Model model = app::load_obj(kBunnyPath);
        for (app::Mesh& mesh : model.meshes) {
            if (mesh.normals.size() != mesh.positions.size() && !mesh.triangles.empty()) app::compute_normals(mesh);
            // One mesh, the streams every part has (the file has positions and faces only).
            const auto base = static_cast<std::uint32_t>(s.mesh.positions.size());
            s.mesh.positions.insert(s.mesh.positions.end(), mesh.positions.begin(), mesh.positions.end());
            s.mesh.normals.insert(s.mesh.normals.end(), mesh.normals.begin(), mesh.normals.end());
            for (const glm::uvec3& t : mesh.triangles) s.mesh.triangles.push_back(t + glm::uvec3(base));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_vs_llvmpipe: %s, the bunny cases are skipped\n", e.what());
        return std::nullopt;
    }
    app::auto_fit(s.mesh);  // bounding-box centre at the origin, farthest vertex at distance 1
    // Seen from the front left and a little above; the target is moved so that the bunny's image is centred: it
    // spans about 93% of the width and height (pixels 25..977 x 50..996) and covers 49% of the pixels.
    s.camera.azimuth_deg = 20.0f;
    s.camera.elevation_deg = 10.0f;
    s.camera.distance = 1.65f;
    s.camera.target = glm::vec3(-0.04f, -0.11f, 0.0f);
    return s;
}

// Eight quads, each covering the whole view, at the given distances, in that order. Built in view space (the view
// matrix is the identity: eye at the origin looking down -Z), 90 degree field of view, normals facing the eye.
BenchScene layers_scene(const std::string& name, const std::array<float, 8>& distances) {
    BenchScene s;
    s.name = name;
    s.camera.look_at_eye = glm::vec3(0.0f);
    s.camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
    s.camera.fov_deg = 90.0f;
    for (const float d : distances) {
        // At distance d a 90 degree square view spans [-d, d]^2; 2% more so that no pixel centre is on an edge.
        const float h = 1.02f * d;
        const auto base = static_cast<std::uint32_t>(s.mesh.positions.size());
        for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            s.mesh.positions.push_back(glm::vec3(h * c, -d));
            s.mesh.normals.push_back(glm::vec3(0.0f, 0.0f, 1.0f));
        }
        s.mesh.triangles.push_back({base, base + 1, base + 2});  // counter-clockwise seen from the eye
        s.mesh.triangles.push_back({base, base + 2, base + 3});
    }
    return s;
}

// Alternating depths: far, near, then farther than the nearest so far (hidden: the depth test fails everywhere), then
// nearer (overwrites everywhere), ...: 5 layers pass the test on every pixel, 3 fail on every pixel.
BenchScene fill_scene() { return layers_scene("fill", {10.0f, 2.0f, 8.0f, 1.8f, 6.0f, 1.6f, 4.0f, 1.4f}); }

// Front to back: the first layer is shaded on every pixel, the seven behind it fail the depth test everywhere.
BenchScene front_layer_scene() { return layers_scene("front_layer", {1.4f, 1.6f, 1.8f, 2.0f, 4.0f, 6.0f, 8.0f, 10.0f}); }

// The same mesh from another camera: a ratio must hold away from the view its case was framed for.
BenchScene seen_from(const BenchScene& base, const std::string& name, float azimuth_deg, float elevation_deg, float distance) {
    BenchScene s = base;
    s.name = name;
    s.camera.azimuth_deg = azimuth_deg;
    s.camera.elevation_deg = elevation_deg;
    s.camera.distance = distance;
    return s;
}

// The 1024x1024 cases, each with rendu on 1 and on 2 threads: a scanned mesh (bunny, also at 4 samples against
// llvmpipe at 4), pure fill and overdraw (fill), one layer shaded over hidden ones (front_layer) and far more
// triangles than pixels (sphere1310k: make_uv_sphere gives 2 * slices * (stacks - 1) triangles). The bunny seen from
// its right side and above (bunny_side), and from close up with its ears out of the view (bunny_close), and the
// sphere seen close enough to fill most of the view (sphere1310k_close), check that no ratio holds for one camera only.
struct SquareCase {
    BenchScene scene;
    std::vector<Mode> modes;
    std::vector<int> samples = {1};
};

const std::vector<SquareCase>& square_cases() {
    static const std::vector<SquareCase> all = [] {
        std::vector<SquareCase> v;
        if (std::optional<BenchScene> bunny = bunny_scene()) {
            v.push_back({seen_from(*bunny, "bunny_side", 110.0f, 35.0f, 1.65f), {Mode::Phong, Mode::Gouraud}});
            v.push_back({seen_from(*bunny, "bunny_close", -25.0f, 0.0f, 1.1f), {Mode::Phong, Mode::Gouraud}});
            v.insert(v.begin(), {std::move(*bunny), {Mode::Phong, Mode::Gouraud}, {1, 4}});
        }
        v.push_back({fill_scene(), {Mode::Phong}});
        v.push_back({front_layer_scene(), {Mode::Phong}});
        BenchScene sphere = sphere_scene("sphere1310k", 641, 1024);  // 2 * 1024 * 640 = 1,310,720
        v.push_back({seen_from(sphere, "sphere1310k_close", 15.0f, 20.0f, 1.6f), {Mode::Phong}});
        v.push_back({std::move(sphere), {Mode::Phong}});
        return v;
    }();
    return all;
}

struct Frame {
    glm::mat4 view, projection;
    glm::vec3 light_view;
};

Frame frame_of(const BenchScene& s, const Resolution& r) {
    Frame f;
    f.view = app::view_from_world(s.camera);
    f.projection = app::clip_from_view(s.camera, static_cast<float>(r.width) / static_cast<float>(r.height));
    f.light_view = s.headlight ? glm::vec3(0.0f) : glm::vec3(f.view * glm::vec4(s.light_world, 1.0f));
    return f;
}

glref::GlScene gl_scene_of(const BenchScene& s, const Resolution& r, Mode mode, int samples) {
    const Frame f = frame_of(s, r);
    glref::GlScene g;
    g.width = r.width;
    g.height = r.height;
    g.samples = samples;
    g.positions = s.mesh.positions;
    g.normals = s.mesh.normals;
    g.colors = s.mesh.colors;
    for (const glm::uvec3& t : s.mesh.triangles) g.indices.insert(g.indices.end(), {t.x, t.y, t.z});
    g.clip_from_view = f.projection;
    g.view_from_model = f.view;
    g.cull_back = true;
    g.shading = mode == Mode::Phong ? glref::Shading::Phong : glref::Shading::Gouraud;
    g.lighting.light_position_view = f.light_view;
    return g;
}

template <class S>
S rendu_shader_of(const BenchScene& s, const Resolution& r) {
    const Frame f = frame_of(s, r);
    S shader;
    shader.mesh = raster::MeshView{s.mesh.positions, s.mesh.normals, s.mesh.colors, s.mesh.uvs, s.mesh.triangles};
    shader.transforms = shaders::Transforms::make(f.view, f.projection);
    shader.lighting.light.position_view = f.light_view;  // glref's defaults otherwise: Ka, Kd, Ks, es, white light
    return shader;
}

std::size_t covered_pixels(const float* depth, std::size_t count) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < count; ++i) n += depth[i] != 1.0f;
    return n;
}

// Pixels covered by one and not the other (both depth images have their top row first).
std::size_t coverage_differences(const float* a, const float* b, std::size_t count) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < count; ++i) n += (a[i] != 1.0f) != (b[i] != 1.0f);
    return n;
}

// [SECTION] The benchmark.

// Manual time is rendu's frame (clear + draw, as glref's last_draw_ms is glClear + glDrawElements + glFinish, and with
// multisampling the samples' load and their resolve, as glref's then holds glBlitFramebuffer); llvmpipe's comes from
// last_draw_ms. GlReference::render also uploads the mesh and reads the image back on every call, outside its
// timing, so wall time per iteration is well above the two frames.
template <class S>
void bm_vs(benchmark::State& state, glref::GlReference& gl, const BenchScene& scene, Resolution r, Mode mode, int threads, int samples) {
    const S shader = rendu_shader_of<S>(scene, r);
    raster::DrawState draw_state;
    draw_state.threads = threads;
    draw_state.rasterizer = raster::Rasterizer::Halfspace;
    draw_state.cull = raster::Cull::Back;
    raster::Framebuffer fb(r.width, r.height);
    raster::MultisampleFramebuffer multisampled;
    raster::TileClear tile_clear;
    const glref::GlScene gl_scene = gl_scene_of(scene, r, mode, samples);
    const auto vertex_count = static_cast<std::uint32_t>(scene.mesh.positions.size());
    auto rendu_frame = [&] {
        if (samples == 1) {
            // As render_3d draws a frame of filled triangles: cleared tile by tile, as the draw reaches the tiles.
            tile_clear.begin(fb, raster::ClearedFrame{raster::to_rgba8(raster::Color(0.0f)), 1.0f});
            const raster::DrawStats stats = raster::draw(shader, vertex_count, scene.mesh.triangles, draw_state, tile_clear.target());
            tile_clear.finish(threads);
            return stats;
        }
        // One draw, no lines: as render_3d draws such a frame, its samples live tile by tile and start cleared.
        multisampled.begin_tiles(fb, samples, raster::ClearedFrame{raster::to_rgba8(raster::Color(0.0f)), 1.0f});
        const raster::DrawStats stats = raster::draw(shader, vertex_count, scene.mesh.triangles, draw_state, multisampled.target(false));
        multisampled.resolve(fb, threads);
        return stats;
    };

    // Once, untimed: both draw the same pixels (tests/glref checks it exactly; here it guards the set-up). The depth of
    // a multisampled frame is not read back: its coverage is checked in tests/glref.
    const raster::DrawStats stats = rendu_frame();
    gl.render(gl_scene);
    if (samples == 1) {
        const std::vector<float> gl_depth = gl.read_depth().depth;
        const std::size_t px_rendu = covered_pixels(fb.depth.data(), fb.depth.size());
        const std::size_t px_gl = covered_pixels(gl_depth.data(), gl_depth.size());
        const std::size_t px_differ = gl_depth.size() == fb.depth.size()
                                          ? coverage_differences(fb.depth.data(), gl_depth.data(), gl_depth.size())
                                          : gl_depth.size() + fb.depth.size();
        state.counters["px_rendu"] = static_cast<double>(px_rendu);
        state.counters["px_llvmpipe"] = static_cast<double>(px_gl);
        state.counters["px_differ"] = static_cast<double>(px_differ);  // covered by one only: equal counts can hide some
        if (px_rendu != px_gl || px_differ != 0) {
            std::string label = "coverage differs";
            for (std::size_t i = 0; i < gl_depth.size() && gl_depth.size() == fb.depth.size(); ++i)
                if ((fb.depth.data()[i] != 1.0f) != (gl_depth[i] != 1.0f)) {
                    const std::size_t w = static_cast<std::size_t>(fb.width());
                    label += ", first at (" + std::to_string(i % w) + ", " + std::to_string(i / w) + ") from the top left, covered by " +
                             (fb.depth.data()[i] != 1.0f ? "rendu" : "llvmpipe");
                    break;
                }
            state.SetLabel(label);
        }
    }

    double rendu_s = 0.0, gl_s = 0.0;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        rendu_frame();
        const auto t1 = Clock::now();
        benchmark::DoNotOptimize(fb.color.data());
        gl.render(gl_scene);
        const double s = std::chrono::duration<double>(t1 - t0).count();
        state.SetIterationTime(s);
        rendu_s += s;
        gl_s += gl.last_draw_ms() * 1e-3;
    }
    const double iterations = static_cast<double>(state.iterations());
    state.counters["rendu_ms"] = rendu_s * 1e3 / iterations;
    state.counters["llvmpipe_ms"] = gl_s * 1e3 / iterations;
    state.counters["ratio"] = rendu_s / gl_s;  // rendu's time over llvmpipe's: below 1, rendu is faster
    state.counters["triangles"] = static_cast<double>(scene.mesh.triangles.size());
    state.counters["triangles_drawn"] = static_cast<double>(stats.triangles_drawn);  // rendu's, after culling
    state.counters["fragments"] = static_cast<double>(stats.fragments_shaded);       // rendu's, per frame
    state.counters["rendu_threads"] = threads;
    state.counters["samples"] = samples;
}

// The uniform-albedo or vertex-colour shader, whichever the mesh needs: the one render_3d would pick.
template <template <shaders::Albedo> class Shader>
void register_mode(glref::GlReference& gl, const BenchScene& scene, Resolution r, Mode mode, int threads, int samples, const std::string& name) {
    const bool colored = scene.mesh.colors.size() == scene.mesh.positions.size();
    auto* b = colored ? benchmark::RegisterBenchmark(name.c_str(),
                                                     [&gl, &scene, r, mode, threads, samples](benchmark::State& st) {
                                                         bm_vs<Shader<shaders::Albedo::VertexColor>>(st, gl, scene, r, mode, threads, samples);
                                                     })
                      : benchmark::RegisterBenchmark(name.c_str(), [&gl, &scene, r, mode, threads, samples](benchmark::State& st) {
                            bm_vs<Shader<shaders::Albedo::Uniform>>(st, gl, scene, r, mode, threads, samples);
                        });
    b->UseManualTime()->Unit(benchmark::kMillisecond);
}

template <shaders::Albedo A>
using PhongOnly = shaders::PhongShader<A>;

void register_case(glref::GlReference& gl, const BenchScene& scene, Resolution r, Mode mode, int threads, const std::string& name,
                   int samples = 1) {
    if (mode == Mode::Phong) register_mode<PhongOnly>(gl, scene, r, mode, threads, samples, name);
    else register_mode<shaders::GouraudShader>(gl, scene, r, mode, threads, samples, name);
}

std::string case_name(const BenchScene& scene, Resolution r, Mode mode) {
    return "rendu_vs_llvmpipe/" + scene.name + "/" + std::to_string(r.width) + "x" + std::to_string(r.height) + "/" +
           (mode == Mode::Phong ? "phong" : "gouraud");
}

}  // namespace

int main(int argc, char** argv) {
    // Before the first EGL call: llvmpipe reads it when its context is made.
    setenv("LP_NUM_THREADS", kLlvmpipeThreads, 0);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    auto created = glref::GlReference::create();
    if (!created.reference) {
        std::fprintf(stderr, "bench_vs_llvmpipe: skipped, no OpenGL reference: %s\n", created.error.c_str());
        return 0;
    }
    glref::GlReference& gl = *created.reference;
    benchmark::AddCustomContext("gl_renderer", gl.renderer());
    benchmark::AddCustomContext("rendu_isa", raster::isa_name(raster::active_isa()));
    benchmark::AddCustomContext("LP_NUM_THREADS", std::getenv("LP_NUM_THREADS"));
    benchmark::AddCustomContext("rendu_threads", std::to_string(kRenduThreads) + " unless the name says rendu_threads:<n>");

    for (const BenchScene& scene : scenes())
        for (const Resolution r : {Resolution{1280, 720}, Resolution{640, 480}})
            for (const Mode mode : {Mode::Gouraud, Mode::Phong}) register_case(gl, scene, r, mode, kRenduThreads, case_name(scene, r, mode));
    for (const SquareCase& c : square_cases())
        for (const int samples : c.samples)
            for (const Mode mode : c.modes)
                for (const int threads : {1, 2}) {
                    const Resolution r{1024, 1024};
                    const std::string msaa = samples > 1 ? "/msaa:" + std::to_string(samples) : "";
                    register_case(gl, c.scene, r, mode, threads, case_name(c.scene, r, mode) + msaa + "/rendu_threads:" + std::to_string(threads),
                                  samples);
                }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
